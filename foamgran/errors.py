"""User-facing errors: one line naming the parameter and the fix, exit code 2."""

from __future__ import annotations


class UserError(Exception):
    """Bad input or a missing prerequisite; the CLI prints it and exits 2.

    The message should name the parameter and say how to fix it, e.g.
    ``--phi: 95 is outside [0, 90) degrees; give an angle below 90``.
    """

    exit_code = 2


class RunError(Exception):
    """A solver run that failed or diverged (exit code 3 from the CLI)."""

    exit_code = 3
