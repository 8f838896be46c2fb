"""Checkpoints: the whole state of a run in DIR/checkpoint.h5, so that `resume DIR`
continues it bit for bit.

A checkpoint is written after a whole step (its probe samples and snapshot included) every
`interval` simulated seconds, to a temporary file renamed over the last one, so a crash
while writing keeps the previous checkpoint. It holds
    attrs   case (JSON), version, run (JSON: the options to resume with), numbers (JSON:
            t, steps, dt, the probe and snapshot schedules, ...), probe_counts (JSON),
            snapshot_count, next_checkpoint
    /fields/<path>   every Taichi field of the solver (Simulation.state), as stored
The results written after the last checkpoint are dropped on resume and computed again.
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass

import h5py
import numpy as np

from . import __version__

CHECKPOINT = "checkpoint.h5"


def motion_file_digests(case) -> dict:
    """sha256 of each measured-motion file, by field: a resume refuses a changed record."""
    import hashlib
    from .settings import MotionTable
    out = {}
    for key in ("surge", "pitch"):
        m = getattr(case.motion, key)
        if isinstance(m, MotionTable):
            with open(m.file, "rb") as f:
                out[f"motion.{key}.file"] = hashlib.sha256(f.read()).hexdigest()
    return out


@dataclass
class Checkpoint:
    case_json: str
    run: dict                 # the run's options: arch, checkpoint_interval, paraview, motion_files
    numbers: dict
    arrays: dict
    probe_counts: dict
    snapshot_count: int
    next_checkpoint: float


class Checkpointer:
    """A progress hook: writes a checkpoint whenever sim.t passes the next multiple of
    `interval`."""

    def __init__(self, out_dir: str, interval: float, run: dict, writer, next_checkpoint: float | None = None):
        self.path = os.path.join(out_dir, CHECKPOINT)
        self.interval = interval
        self.run = run
        self.writer = writer
        self.next = interval if next_checkpoint is None else next_checkpoint
        self.count = 0
        self.seconds = 0.0   # wall time spent writing
        self.last_t = None

    def __call__(self, sim) -> None:
        if sim.t >= self.next - 1e-12:
            while self.next <= sim.t + 1e-12:
                self.next += self.interval
            self.write(sim)

    def write(self, sim) -> None:
        import time
        t0 = time.perf_counter()
        self.writer.flush(sim)   # results.h5 holds every probe sample the checkpoint counts
        numbers, arrays = sim.state()
        from .output.results import case_to_json
        tmp = self.path + ".tmp"
        with h5py.File(tmp, "w") as f:
            f.attrs["version"] = __version__
            f.attrs["case"] = case_to_json(sim.case)
            f.attrs["run"] = json.dumps(self.run)
            f.attrs["numbers"] = json.dumps(numbers)      # floats as repr: they read back exactly
            f.attrs["probe_counts"] = json.dumps({name: len(t) for name, (t, _) in sim.series.items()})
            f.attrs["snapshot_count"] = self.writer.snapshot_count
            f.attrs["next_checkpoint"] = self.next
            g = f.create_group("fields")
            for name, a in arrays.items():
                g[name] = a
        os.replace(tmp, self.path)
        self.count += 1
        self.last_t = sim.t
        self.seconds += time.perf_counter() - t0


def read_checkpoint(out_dir: str) -> Checkpoint:
    path = os.path.join(out_dir, CHECKPOINT)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"resume: no checkpoint at {path} (run with --checkpoint-interval SECONDS)")
    with h5py.File(path, "r") as f:
        a = f.attrs
        return Checkpoint(case_json=a["case"], run=json.loads(a["run"]), numbers=json.loads(a["numbers"]),
                          arrays={k: np.asarray(v[()]) for k, v in f["fields"].items()},
                          probe_counts=json.loads(a["probe_counts"]), snapshot_count=int(a["snapshot_count"]),
                          next_checkpoint=float(a["next_checkpoint"]))
