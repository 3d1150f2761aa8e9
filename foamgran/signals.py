"""How a run is stopped: Ctrl-C, `kill`, a closed terminal or a batch system's
stop all end in KeyboardInterrupt, whose handlers stop the solver and keep its
log and last written time (runner.py, study/execute.py)."""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)


def _stop(signum, frame) -> None:
    # one-shot, so that a second signal cannot cut the stop path short
    for sig in STOP_SIGNALS:
        signal.signal(sig, signal.SIG_IGN)
    raise KeyboardInterrupt


@contextlib.contextmanager
def stop_on_signals() -> Iterator[None]:
    """Inside, every stop signal raises KeyboardInterrupt once (main thread
    only); a signal already ignored (nohup, a background job) stays ignored.
    The handlers before are restored on the way out."""
    previous = {}
    if threading.current_thread() is threading.main_thread():
        previous = {sig: signal.signal(sig, _stop) for sig in STOP_SIGNALS
                    if signal.getsignal(sig) is not signal.SIG_IGN}
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


@contextlib.contextmanager
def signals_held() -> Iterator[None]:
    """Ignore every stop signal inside (main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {sig: signal.signal(sig, signal.SIG_IGN) for sig in STOP_SIGNALS}
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


@contextlib.contextmanager
def signals_deferred() -> Iterator[None]:
    """Hold back every stop signal inside and deliver it on the way out (main
    thread only): a stop that comes while a child is being started reaches
    the handler only once the caller knows the child. Children started
    inside must unblock them (`unblock_stop_signals` as preexec_fn)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    # The mask holds a signal only on this thread: one sent to the process
    # goes to any other thread that does not block it (numpy's BLAS threads,
    # for one), and Python then runs its handler here at once. So the
    # handlers inside only note the signal, and it is raised again after.
    noted: list[int] = []
    handlers = {sig: signal.signal(sig, lambda signum, frame: noted.append(signum))
                for sig in STOP_SIGNALS if signal.getsignal(sig) is not signal.SIG_IGN}
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, STOP_SIGNALS)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)
        for sig, handler in handlers.items():
            signal.signal(sig, handler)
        if noted:
            signal.raise_signal(noted[0])


def unblock_stop_signals() -> None:
    """For a child started inside `signals_deferred`: the mask is inherited."""
    signal.pthread_sigmask(signal.SIG_UNBLOCK, STOP_SIGNALS)
