"""results.h5: written as the run goes, readable while it runs and after Ctrl-C or a crash.

Layout (SI units):
    /probes/<name>/t, /probes/<name>/value    attrs kind, x, y, unit
    /snapshots/t                              (S,) snapshot times
    /snapshots/position, velocity             (S, N, 2) fluid particles in initial order
    /snapshots/pressure, density              (S, N); eddy_viscosity too with turbulence
    /walls/position, /walls/kind              virtual particles (0 repulsive, 1 ghost)
    root attrs: case (JSON), version, frame ("tank": positions and velocities are in the
                tank frame, velocities relative to the tank), status, stats (JSON)

The file is in single-writer / multiple-reader (SWMR) mode while the run writes it: every
dataset exists from the start and only grows, and each write is flushed. Probe samples are
written at most every PROBE_WRITE_INTERVAL_S of wall time (and at every snapshot, checkpoint
and the close): one write and flush per sample cost 0.29 s per simulated second of
`surge_t13`, 5% of its run. Read it with
`open_results(path)` (h5py.File(path, "r", swmr=True)); a reader that keeps the file open
calls `dataset.refresh()` to see new samples. A plain h5py.File(path, "r") only opens a
run that has closed it (finished, stopped or unstable), not a running or killed one.

A killed run leaves everything up to its last flush.
HDF5 records the file's new end before its data lands, so a write that runs out of space
leaves a file that no longer opens ("truncated file"). The writer therefore reserves the
disk space of each write (posix_fallocate) before making it; when the reservation fails
(disk full, a file-size limit) it marks the status and closes the file within the headroom
already reserved, and raises OutputFailed: the file keeps everything up to its last flush.
"""
from __future__ import annotations

import dataclasses
import errno
import json
import os
import time
import warnings

import h5py
import numpy as np

from .. import __version__
from ..probe_kinds import KINDS
from ..settings import Case, case_from_dict, motion_from_record
from .safety import BYTES_PER_SNAPSHOT_PARTICLE, OutputFailed


def case_to_json(case: Case) -> str:
    return json.dumps(dataclasses.asdict(case))


def case_from_json(text: str) -> Case:
    """Rebuild a Case from its JSON record (the inverse of case_to_json)."""
    d = json.loads(text)
    data = {
        "name": d["name"], "description": d["description"], "tank": d["tank"],
        "fluid_block": d["fluid_blocks"], "baffle": d["baffles"], "probe": d["probes"],
        "fluid": d["fluid"], "numerics": d["numerics"],
        # a record from before features.kernel existed ran the cubic spline
        "features": {"kernel": "cubic_spline", **d["features"]},
    }
    case = case_from_dict(data, name=d["name"])
    case.motion = motion_from_record(d["motion"])
    return case


def open_results(path) -> h5py.File:
    """Open a results file for reading, also while a run writes it (SWMR) or after it was
    killed; files written before SWMR open the plain way."""
    try:
        return h5py.File(path, "r", libver="latest", swmr=True)
    except OSError:
        return h5py.File(path, "r")


def read_snapshots(f: h5py.File) -> list[dict]:
    """Every snapshot as a dict of numpy arrays with its time "t", in time order. Reads the
    stacked layout above and the older one group per snapshot (/snapshots/00000/...)."""
    if "snapshots" not in f:
        return []
    g = f["snapshots"]
    if "t" in g and isinstance(g["t"], h5py.Dataset):
        if f.swmr_mode:
            for ds in g.values():
                ds.refresh()
        count = len(g["t"])
        names = [k for k in g if k != "t"]
        out = [dict(t=float(g["t"][k]), **{n: np.asarray(g[n][k]) for n in names if len(g[n]) > k})
               for k in range(count)]
    else:
        out = [dict(t=float(s.attrs["t"]), **{n: np.asarray(s[n][()]) for n in s}) for s in g.values()]
    return sorted(out, key=lambda s: s["t"])


def _grow(group, name, tail=(), dtype="f8", data=None):
    """An extendible dataset of rows of shape `tail`, optionally holding `data` already."""
    rows = max(1, (1 << 16) // max(1, int(np.prod(tail, dtype=np.int64)) * 8))   # about 64 KiB chunks
    ds = group.create_dataset(name, shape=(0, *tail), maxshape=(None, *tail), dtype=dtype,
                              chunks=(rows, *tail))
    if data is not None and len(data):
        ds.resize(len(data), axis=0)
        ds[:] = data
    return ds


HEADROOM_BYTES = 256 << 10             # reserved beyond each write: metadata, chunks, the close
NO_FALLOCATE = (errno.EOPNOTSUPP, errno.EINVAL, errno.ENOSYS)


class SpaceReserve:
    """Disk blocks allocated ahead of HDF5's writes, so that a full disk shows up as a failed
    reservation before a write, never as a write cut short."""

    def __init__(self, path: str):
        self.fd = os.open(path, os.O_WRONLY)
        self.reserved = 0
        self.supported = True

    def ensure(self, size: int) -> None:
        """Make the file's first `size` bytes allocated; raise OSError if the disk cannot."""
        if not self.supported or size <= self.reserved:
            return
        try:
            os.posix_fallocate(self.fd, 0, size)
        except OSError as err:
            if err.errno not in NO_FALLOCATE:
                raise
            self.supported = False   # this file system cannot reserve: write unprotected
            return
        self.reserved = size

    def close(self) -> None:
        if self.fd is not None:
            os.close(self.fd)
            self.fd = None


PROBE_WRITE_INTERVAL_S = 0.5   # wall seconds a probe sample may wait for its write


class ResultsWriter:
    """A Simulation listener: sim.listeners.append(writer).

    append=True continues a file that `truncated_copy` prepared for a resumed run: its
    probe and snapshot datasets hold what the checkpoint had, and new samples follow."""
    reads_state_on_probe = False   # it reads sim.series only: a launch may sample the probes itself

    def __init__(self, path, sim, solver_settings: dict | None = None, append: bool = False):
        self.path = path
        self.file = None
        self.reserve = None
        self._probes_written_at = -float("inf")   # time.monotonic() of the last probe write
        self._sim = None                            # the run it listens to: close() writes its last samples
        try:
            if append:
                self.file = h5py.File(path, "r+", libver="latest")
            else:
                self.file = h5py.File(path, "w", libver="latest")
            self.reserve = SpaceReserve(path)
            self._reserve(len(sim.wall_positions()[0]) * 3 * 8)
            if not append:
                self._create(sim, solver_settings)
            f = self.file
            f.attrs["status"] = "running"
            self.written = {p.name: len(f["probes"][p.name]["t"]) for p in sim.case.probes}
            self.snapshots = f["snapshots"]
            f.swmr_mode = True          # from here on, no new objects or attributes
            f.flush()
        except (OSError, RuntimeError) as err:
            self._fail(err)

    def _reserve(self, nbytes: int) -> None:
        """Allocate room for a write of about `nbytes` plus the headroom (which a finished
        file keeps at its end: at most HEADROOM_BYTES and one snapshot)."""
        self.reserve.ensure(self.file.id.get_filesize() + nbytes + HEADROOM_BYTES)

    def _create(self, sim, solver_settings):
        f = self.file
        f.attrs["case"] = case_to_json(sim.case)
        f.attrs["version"] = __version__
        f.attrs["frame"] = "tank"
        f.attrs["solver"] = json.dumps(solver_settings or {})
        walls, kind = sim.wall_positions()
        g = f.create_group("walls")
        g["position"] = walls
        g["kind"] = kind
        probes = f.create_group("probes")
        for p in sim.case.probes:
            grp = probes.create_group(p.name)
            kind = KINDS[p.kind]
            grp.attrs.update(kind=p.kind, x=p.x, y=p.y, unit=kind.unit, quantity=kind.quantity)
            for name in ("t", "value"):
                _grow(grp, name)
        snaps = f.create_group("snapshots")
        _grow(snaps, "t")
        for name, a in sim.snapshot_arrays().items():
            _grow(snaps, name, a.shape, a.dtype)

    def __call__(self, sim, event: str):
        self._sim = sim
        if event == "probe" and time.monotonic() - self._probes_written_at < PROBE_WRITE_INTERVAL_S:
            return   # kept in sim.series; the next write takes every sample since the last
        self._save(sim, event)

    def flush(self, sim) -> None:
        """Write the probe samples not yet written, now (a checkpoint counts them)."""
        self._save(sim, "probe")

    def _save(self, sim, event: str):
        if self.file is None:
            return
        try:
            self._reserve(sim.solver.fluid.n * BYTES_PER_SNAPSHOT_PARTICLE if event == "snapshot" else 0)
        except OSError as err:
            self._fail(err, status=f"interrupted: results could not grow ({err.strerror}) at t = {sim.t:.6g} s")
        try:
            self._write(sim, event)
        except (OSError, RuntimeError) as err:   # h5py raises RuntimeError for a failed flush
            self._fail(err)

    def _fail(self, err: Exception, status: str | None = None):
        """Stop writing: record `status` if given (it fits in the reserved headroom), close the
        file (which may fail too after a write cut short) and raise OutputFailed."""
        if self.file is not None:
            try:
                self.file.close()
            except Exception:
                pass
            self.file = None
            if status is not None:
                try:
                    _record_attributes(self.path, {"status": status})
                except Exception:   # a file cut short may not reopen at all
                    pass
        if self.reserve is not None:
            self.reserve.close()
        reason = getattr(err, "strerror", None) or err
        raise OutputFailed(f"writing {self.path} failed ({reason}); it keeps what its last flush wrote")

    def _write(self, sim, event: str):
        if event in ("probe", "snapshot"):
            self._probes_written_at = time.monotonic()
            for name, (t, v) in sim.series.items():
                grp = self.file["probes"][name]
                k = self.written[name]
                n = min(len(t), len(v))   # a stop between the two appends leaves t one longer
                if n > k:
                    for key, data in (("t", t), ("value", v)):
                        grp[key].resize((n,))
                        grp[key][k:n] = np.asarray(data[k:n])
                    self.written[name] = n
        if event == "snapshot":
            k = len(self.snapshots["t"])
            for name, a in (("t", sim.t), *sim.snapshot_arrays().items()):
                ds = self.snapshots[name]
                ds.resize(k + 1, axis=0)
                ds[k] = a
        self.file.flush()

    @property
    def snapshot_count(self) -> int:
        return len(self.snapshots["t"])

    def close(self, status: str, stats: dict | None = None):
        """Write the probe samples still waiting, close the SWMR file, then reopen it to record
        the status (SWMR writes no attributes)."""
        if self.file is None:
            return
        if self._sim is not None:
            self.flush(self._sim)
        try:
            self.file.close()
        except (OSError, RuntimeError) as err:
            self.file = None
            self._fail(err)
        self.file = None
        self.reserve.close()
        attrs = {"status": status} if stats is None else {"status": status, "stats": json.dumps(stats, default=float)}
        error = _record_attributes(self.path, attrs)
        if error is not None:
            warnings.warn(f"{self.path}: could not record the status {status!r} ({error})")


def _record_attributes(path, attrs: dict):
    """Write root attributes into a closed results file (SWMR writes none while open); the
    OSError if it cannot. A live reader (SWMR) holds a lock that a plain reopen waits on; the
    attributes are a small write readers do not depend on, so go past the lock then."""
    error = None
    for locking in (None, False):
        try:
            with h5py.File(path, "r+", libver="latest", locking=locking) as f:
                f.attrs.update(attrs)
            return None
        except OSError as err:
            error = err
    return error


def truncated_copy(src, dst, probe_counts: dict, snapshot_count: int) -> None:
    """Copy results file `src` into `dst` keeping the first probe_counts[name] samples of each
    probe and the first `snapshot_count` snapshots: what a checkpoint had written. Copying
    (not truncating in place) also opens a file whose writer was killed, which h5py can only
    read."""
    with open_results(src) as f, h5py.File(dst, "w", libver="latest") as out:
        out.attrs.update(dict(f.attrs))
        f.copy(f["walls"], out, "walls")
        probes = out.create_group("probes")
        for name, n in probe_counts.items():
            g = f["probes"][name]
            grp = probes.create_group(name)
            grp.attrs.update(dict(g.attrs))
            for key in ("t", "value"):
                if f.swmr_mode:
                    g[key].refresh()
                if len(g[key]) < n:
                    raise ValueError(f"{src}: probe {name} has {len(g[key])} samples, the checkpoint {n}")
                _grow(grp, key, data=g[key][:n])
        snaps = out.create_group("snapshots")
        for name, ds in f["snapshots"].items():
            if f.swmr_mode:
                ds.refresh()
            new = _grow(snaps, name, ds.shape[1:], ds.dtype)
            new.resize(snapshot_count, axis=0)
            for k in range(snapshot_count):   # one snapshot at a time: they can be large
                new[k] = ds[k]
