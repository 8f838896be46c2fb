"""results.h5: written as the run goes, readable after Ctrl-C or a crash.

Layout (SI units):
    /probes/<name>/t, /probes/<name>/value    attrs kind, x, y, unit
    /snapshots/<00000>/position, velocity, pressure, density, particle_id   attr t
    /walls/position, /walls/kind              virtual particles (0 repulsive, 1 ghost)
    root attrs: case (JSON), version, frame ("tank": positions and velocities are in the
                tank frame, velocities relative to the tank), status, stats (JSON)
Every write is followed by a flush, so a killed run leaves everything up to its last output.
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

import h5py
import numpy as np

from .. import __version__
from ..probe_kinds import KINDS
from ..settings import Case, case_from_dict
from .safety import OutputFailed


def case_to_json(case: Case) -> str:
    return json.dumps(dataclasses.asdict(case))


def case_from_json(text: str) -> Case:
    """Rebuild a Case from its JSON record (the inverse of case_to_json)."""
    d = json.loads(text)
    data = {
        "name": d["name"], "description": d["description"], "tank": d["tank"],
        "fluid_block": d["fluid_blocks"], "baffle": d["baffles"], "probe": d["probes"],
        "fluid": d["fluid"], "numerics": d["numerics"],
        "features": {k: v for k, v in d["features"].items()},
    }
    motion = {"centre": d["motion"]["centre"]}
    for key in ("surge", "pitch"):
        h = d["motion"].get(key)
        if h is not None:
            h = dict(h)
            if key == "pitch":
                h["amplitude_deg"] = np.degrees(h.pop("amplitude"))
            h["phase_deg"] = np.degrees(h.pop("phase"))
            motion[key] = h
    data["motion"] = motion
    return case_from_dict(data, name=d["name"])


HEADROOM_BYTES = 256 << 10             # reserved beyond each write: metadata, chunks, the close
BYTES_PER_SNAPSHOT_PARTICLE = 6 * 8   # position (2), velocity (2), pressure, density as f8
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


class ResultsWriter:
    """A Simulation listener: sim.listeners.append(writer)."""

    def __init__(self, path, sim, solver_settings: dict | None = None):
        self.path = path
        self.file = None
        self.reserve = None
        try:
            self.file = h5py.File(path, "w")
            self.reserve = SpaceReserve(path)
            self._reserve(len(sim.wall_positions()[0]) * 3 * 8)
            self._write_header(sim, solver_settings)
        except (OSError, RuntimeError) as err:
            self._fail(err)

    def _reserve(self, nbytes: int) -> None:
        """Allocate room for a write of about `nbytes` plus the headroom (which a finished
        file keeps at its end: at most HEADROOM_BYTES and one snapshot)."""
        self.reserve.ensure(self.file.id.get_filesize() + nbytes + HEADROOM_BYTES)

    def _write_header(self, sim, solver_settings):
        f = self.file
        f.attrs["case"] = case_to_json(sim.case)
        f.attrs["version"] = __version__
        f.attrs["frame"] = "tank"
        f.attrs["solver"] = json.dumps(solver_settings or {})
        f.attrs["status"] = "running"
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
                grp.create_dataset(name, shape=(0,), maxshape=(None,), dtype="f8", chunks=(1024,))
        self.snapshots = f.create_group("snapshots")
        self.written = {p.name: 0 for p in sim.case.probes}
        f.flush()

    def __call__(self, sim, event: str):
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
                if status is not None:
                    self.file.attrs["status"] = status
                self.file.close()
            except Exception:
                pass
            self.file = None
        if self.reserve is not None:
            self.reserve.close()
        reason = getattr(err, "strerror", None) or err
        raise OutputFailed(f"writing {self.path} failed ({reason}); it keeps what its last flush wrote")

    def _write(self, sim, event: str):
        if event == "probe":
            for name, (t, v) in sim.series.items():
                grp = self.file["probes"][name]
                k = self.written[name]
                n = min(len(t), len(v))   # a stop between the two appends leaves t one longer
                if n > k:
                    for key, data in (("t", t), ("value", v)):
                        grp[key].resize((n,))
                        grp[key][k:n] = np.asarray(data[k:n])
                    self.written[name] = n
        elif event == "snapshot":
            g = self.snapshots.create_group(f"{len(self.snapshots):05d}")
            g.attrs["t"] = sim.t
            g["position"] = sim.positions()
            g["velocity"] = sim.velocities()
            g["pressure"] = sim.pressures()
            g["density"] = sim.densities()
        self.file.flush()

    def close(self, status: str, stats: dict | None = None):
        if self.file is None:
            return
        try:
            self.file.attrs["status"] = status
            if stats is not None:
                self.file.attrs["stats"] = json.dumps(stats, default=float)
            self.file.close()
        except (OSError, RuntimeError) as err:
            self._fail(err)
        self.file = None
        self.reserve.close()
