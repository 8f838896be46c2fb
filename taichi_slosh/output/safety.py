"""Output-folder safety and signal handling for a run (no Taichi, no h5py at import).

Before anything compiles, `claim_output` checks that the folder can be written, that it has
room for the results, that no other run is writing it (a `.lock` file holding the writer's
pid) and that it holds no earlier results unless --overwrite was given.

`StopSignals` turns SIGINT, SIGTERM and SIGHUP into a clean stop: during set-up a signal
stops at once; while stepping it is noted and the run stops after the current step, so no
write is cut in half; during the final flush further signals are only noted.
"""
from __future__ import annotations

import errno
import os
import shutil
import signal
import sys
import tempfile
from typing import Optional

from ..settings import Case

RESULTS_NAME = "results.h5"
LOCK_NAME = ".lock"
STOP_SIGNALS = tuple(getattr(signal, name) for name in ("SIGINT", "SIGTERM", "SIGHUP") if hasattr(signal, name))
BYTES_PER_SNAPSHOT_PARTICLE = 6 * 8   # position (2), velocity (2), pressure, density as f8
BYTES_PER_PROBE_SAMPLE = 2 * 8        # t and value as f8
SPACE_MARGIN = 1.2                    # HDF5 metadata and chunk slack


class OutputRefused(Exception):
    """The output folder cannot take this run; the message names the option to change."""


class OutputFailed(Exception):
    """Writing the results failed mid-run (disk full, file-size limit, I/O error)."""


def exit_code_for(signum: int) -> int:
    """The shell's convention: 128 + the signal's number (130 Ctrl-C, 143 SIGTERM, 129 SIGHUP)."""
    return 128 + int(signum)


# ---------------------------------------------------------------------------------------
# The output folder

class OutputLock:
    """DIR/.lock holding "pid start-time" of the run writing DIR; removed when it ends."""

    def __init__(self, folder: str):
        self.path = os.path.join(folder, LOCK_NAME)
        self.held = False

    def acquire(self) -> None:
        for _ in range(2):  # a second try after clearing a stale lock
            try:
                fd = os.open(self.path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
            except FileExistsError:
                owner = _lock_owner(self.path)
                if owner is not None:
                    raise OutputRefused(f"--out {os.path.dirname(self.path)}: another run (pid {owner}) is writing "
                                        f"this folder; wait for it to end, stop it, or choose another --out")
                _remove(self.path)   # its writer is gone (killed): the lock is stale
                continue
            with os.fdopen(fd, "w") as f:
                f.write(f"{os.getpid()} {_start_time(os.getpid())}\n")
            self.held = True
            return
        raise OutputRefused(f"--out {os.path.dirname(self.path)}: could not take its lock file {self.path}")

    def release(self) -> None:
        if self.held and _lock_owner(self.path) == os.getpid():
            _remove(self.path)
        self.held = False


def _start_time(pid: int) -> str:
    """The process's start time in clock ticks (/proc), so a reused pid is not taken for the
    writer; "-" where /proc is missing."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[19]
    except (OSError, IndexError):
        return "-"


def _lock_owner(path: str) -> Optional[int]:
    """The pid in a lock file if that process still runs, else None."""
    try:
        with open(path) as f:
            pid_text, started = (f.read().split() + ["-", "-"])[:2]
        pid = int(pid_text)
    except (OSError, ValueError):
        return None
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return None
    except PermissionError:
        pass  # alive, owned by another user
    if started != "-" and _start_time(pid) not in ("-", started):
        return None   # the pid was reused by an unrelated process
    return pid


def _remove(path: str) -> None:
    try:
        os.remove(path)
    except FileNotFoundError:
        pass


def estimated_results_bytes(case: Case) -> float:
    """About how large results.h5 grows: snapshots of every fluid particle plus the probes."""
    n = case.numerics
    fluid = case.fluid_area / n.dx**2
    snapshots = n.t_end / n.snapshot_interval + 1 if n.snapshot_interval > 0 else 0
    samples = n.t_end / n.probe_interval + 1
    size = snapshots * fluid * BYTES_PER_SNAPSHOT_PARTICLE + samples * len(case.probes) * BYTES_PER_PROBE_SAMPLE
    return SPACE_MARGIN * size   # a float: a tiny interval makes it inf, which no disk holds


def _check_writable(folder: str) -> None:
    """Create the folder and write a byte in it: catches missing permissions, read-only
    file systems and a full disk before the run."""
    try:
        os.makedirs(folder, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=folder, prefix=".write_test_") as f:
            f.write(b"x")
            f.flush()
            os.fsync(f.fileno())
    except (OSError, ValueError) as err:   # ValueError: a NUL in the path (from a case name)
        reason = getattr(err, "strerror", None) or err
        shown = folder if folder.isprintable() else repr(folder)
        raise OutputRefused(f"--out {shown}: cannot write there ({reason}); choose another --out")


def _check_space(folder: str, case: Case) -> None:
    need = estimated_results_bytes(case)
    free = shutil.disk_usage(folder).free
    if need > free:
        raise OutputRefused(f"--out {folder}: the results need about {need / 1e6:.3g} MB but its disk has "
                            f"{free / 1e6:.3g} MB free; free space, choose another --out or raise "
                            f"numerics.snapshot_interval")


def _check_not_open_elsewhere(results: str) -> None:
    """An HDF5 writer outside this package's lock (an older version, a script) holds the
    file's own lock: opening it fails at once."""
    import h5py
    try:
        h5py.File(results, "r").close()
    except BlockingIOError:
        raise OutputRefused(f"--out {os.path.dirname(results)}: {RESULTS_NAME} is open for writing by another "
                            f"process; wait for it to end or choose another --out")
    except OSError:
        pass  # unreadable (a broken earlier run): --overwrite replaces it


def claim_output(folder: str, case: Case, overwrite: bool = False) -> OutputLock:
    """Check the folder and take its lock; raise OutputRefused with one line otherwise."""
    if "\0" not in folder and os.path.exists(folder) and not os.path.isdir(folder):
        raise OutputRefused(f"--out {folder}: is a file, not a folder; choose another --out")
    _check_writable(folder)
    lock = OutputLock(folder)
    lock.acquire()
    try:
        results = os.path.join(folder, RESULTS_NAME)
        if os.path.exists(results):
            if not overwrite:
                raise OutputRefused(f"--out {folder}: already holds results ({RESULTS_NAME}); pass --overwrite "
                                    f"to replace them, run `python -m taichi_slosh resume {folder}` to continue "
                                    f"them (a run with --checkpoint-interval), or choose another --out")
            _check_not_open_elsewhere(results)
        _check_space(folder, case)
    except BaseException:
        lock.release()
        raise
    return lock


def is_disk_full(err: OSError) -> bool:
    return getattr(err, "errno", None) in (errno.ENOSPC, errno.EFBIG, errno.EDQUOT)


# ---------------------------------------------------------------------------------------
# Signals

class RunStopped(KeyboardInterrupt):
    """A stop signal arrived; a KeyboardInterrupt so that code catching Ctrl-C catches it."""

    def __init__(self, signum: int):
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


class StopSignals:
    """Handlers for SIGINT, SIGTERM and SIGHUP for the length of a run (main thread only).

    immediate (set-up): a signal raises RunStopped at once. deferred (stepping, flushing):
    it is only noted; `check()` raises it between steps, and the final flush never does."""

    def __init__(self):
        self.received: Optional[int] = None
        self.deferred = False
        self._previous = {}

    def __enter__(self):
        for s in STOP_SIGNALS:
            if signal.getsignal(s) is signal.SIG_IGN:
                continue   # ignored on purpose (nohup ignores SIGHUP): leave it so
            self._previous[s] = signal.signal(s, self._on_signal)
        return self

    def __exit__(self, *exc):
        for s, handler in self._previous.items():
            signal.signal(s, handler)
        self._previous.clear()
        return False

    def _on_signal(self, signum, frame):
        first = self.received is None
        if first:
            self.received = signum
        if not self.deferred:
            raise RunStopped(signum)
        if not first:
            print(f"{signal.Signals(signum).name}: already stopping, writing the results; please wait",
                  file=sys.stderr, flush=True)

    def check(self) -> None:
        """Raise RunStopped if a signal arrived (call it between steps)."""
        if self.received is not None:
            raise RunStopped(self.received)
