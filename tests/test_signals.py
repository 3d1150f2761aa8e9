"""A stop that comes while the solver is being started is not lost and does
not orphan it: it is held back until the runner knows the child."""

from __future__ import annotations

import os
import signal
import subprocess
import threading

import pytest

from foamgran.signals import STOP_SIGNALS, signals_deferred, stop_on_signals, unblock_stop_signals


def _blocked(pid: int) -> int:
    """The SigBlk mask of a process (Linux /proc)."""
    for line in open(f"/proc/{pid}/status"):
        if line.startswith("SigBlk:"):
            return int(line.split()[1], 16)
    raise AssertionError("no SigBlk line")


@pytest.mark.parametrize("other_thread", [False, True])
def test_a_stop_while_starting_arrives_after_the_child_is_known(other_thread):
    # other_thread: a second thread that does not block the signals (as
    # numpy's BLAS threads do not), to which the kernel can hand a signal
    # sent to the process; without it the hold is in the mask alone
    done = threading.Event()
    if other_thread:
        threading.Thread(target=done.wait, daemon=True).start()
    try:
        _stop_while_starting()
    finally:
        done.set()


def _stop_while_starting() -> None:
    proc = None
    with pytest.raises(KeyboardInterrupt), stop_on_signals():
        with signals_deferred():
            os.kill(os.getpid(), signal.SIGTERM)  # held back here
            proc = subprocess.Popen(["sleep", "30"], preexec_fn=unblock_stop_signals)
        raise AssertionError("the held-back stop was not delivered")
    assert proc is not None
    try:
        # the child does not inherit the held-back mask: it can be stopped
        mask = _blocked(proc.pid)
        assert not any(mask & (1 << (s - 1)) for s in STOP_SIGNALS)
    finally:
        proc.kill()
        proc.wait()
    # and the runner's own mask is back as it was
    assert not any(_blocked(os.getpid()) & (1 << (s - 1)) for s in STOP_SIGNALS)
