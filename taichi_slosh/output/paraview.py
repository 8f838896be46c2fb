"""particles.vtkhdf: the particle snapshots as a temporal VTKHDF file (VTK's HDF5 format,
version 2.0, PolyData of vertex cells), which ParaView 5.12+ opens directly:

    paraview out/pitch/particles.vtkhdf

Each time step holds the fluid particles, then the wall particles, in the tank frame
(z = 0). Point arrays: velocity (relative to the tank; 0 on walls), pressure (Pa; a wall
particle's is the value it was given from the fluid), density, eddy_viscosity (with
turbulence), kind (0 fluid, 1 repulsive wall, 2 ghost wall) and particle_id (the fluid's
initial order, -1 on walls). Floats are stored in single precision: this file is for
looking at; results.h5 keeps the full precision.

The file is opened, appended to and closed at each snapshot, so ParaView can read it
between snapshots while the run goes (File > Reload Files).
"""
from __future__ import annotations

import h5py
import numpy as np

TOPOLOGIES = ("Vertices", "Lines", "Polygons", "Strips")
FLUID, REPULSIVE, GHOST = 0, 1, 2


def _grow(group, name, tail=(), dtype="f4", rows=64):
    """An extendible dataset; `rows` per chunk (small for the per-step bookkeeping)."""
    return group.create_dataset(name, shape=(0, *tail), maxshape=(None, *tail), dtype=dtype, chunks=(rows, *tail))


def _append(ds, data):
    data = np.asarray(data)
    n = ds.shape[0]
    ds.resize(n + len(data), axis=0)
    ds[n:] = data
    return n


class ParaviewWriter:
    """A Simulation listener writing every snapshot to `path`. keep=k continues a file
    (a resumed run) after its first k steps, dropping any later ones."""
    reads_state_on_probe = False   # it takes snapshots only: a launch may sample the probes itself

    def __init__(self, path, sim, keep: int | None = None):
        self.path = str(path)
        if keep is None:
            self._create(sim)
        else:
            self._truncate(keep)

    def _create(self, sim):
        arrays = self._point_arrays(sim)
        arrays.pop("Points")
        with h5py.File(self.path, "w") as f:
            root = f.create_group("VTKHDF")
            root.attrs["Version"] = np.array([2, 0], dtype="i8")
            root.attrs.create("Type", np.bytes_("PolyData"), dtype=h5py.string_dtype("ascii", len("PolyData")))
            _grow(root, "NumberOfPoints", dtype="i8")
            big = len(arrays["pressure"])   # rows per chunk of the per-particle arrays: one snapshot
            _grow(root, "Points", (3,), rows=big)
            for topo in TOPOLOGIES:
                g = root.create_group(topo)
                for name in ("NumberOfCells", "NumberOfConnectivityIds", "Offsets", "Connectivity"):
                    _grow(g, name, dtype="i8", rows=big if topo == "Vertices" and name in ("Offsets", "Connectivity") else 64)
            point_data = root.create_group("PointData")
            for name, a in arrays.items():
                _grow(point_data, name, a.shape[1:], a.dtype, rows=big)
            steps = root.create_group("Steps")
            steps.attrs["NSteps"] = 0
            for name in ("Values",):
                _grow(steps, name, dtype="f8")
            for name in ("PartOffsets", "NumberOfParts", "PointOffsets"):
                _grow(steps, name, dtype="i8")
            for name in ("CellOffsets", "ConnectivityIdOffsets"):
                _grow(steps, name, (len(TOPOLOGIES),), dtype="i8")
            offsets = steps.create_group("PointDataOffsets")
            for name in arrays:
                _grow(offsets, name, dtype="i8")
            steps.create_group("CellDataOffsets")
            steps.create_group("FieldDataOffsets")

    @staticmethod
    def _point_arrays(sim) -> dict:
        """Point arrays of the current state: fluid first, then walls."""
        snap = sim.snapshot_arrays()
        walls, kind = sim.wall_positions()
        wall_p, wall_rho = sim.wall_values()
        n, m = len(snap["position"]), len(walls)
        out = {"Points": np.column_stack([np.concatenate([snap["position"], walls]), np.zeros(n + m)]),
               "velocity": np.column_stack([np.concatenate([snap["velocity"], np.zeros((m, 2))]), np.zeros(n + m)]),
               "pressure": np.concatenate([snap["pressure"], wall_p]),
               "density": np.concatenate([snap["density"], wall_rho])}
        if "eddy_viscosity" in snap:
            out["eddy_viscosity"] = np.concatenate([snap["eddy_viscosity"], np.zeros(m)])
        out = {k: v.astype(np.float32) for k, v in out.items()}
        out["kind"] = np.concatenate([np.full(n, FLUID), np.where(kind == 0, REPULSIVE, GHOST)]).astype(np.int8)
        out["particle_id"] = np.concatenate([np.arange(n), np.full(m, -1)]).astype(np.int32)
        return out

    def __call__(self, sim, event: str):
        if event != "snapshot":
            return
        arrays = self._point_arrays(sim)
        points = arrays.pop("Points")
        count = len(points)
        with h5py.File(self.path, "a") as f:
            root = f["VTKHDF"]
            steps = root["Steps"]
            k = int(steps.attrs["NSteps"])
            _append(steps["Values"], [sim.t])
            _append(steps["PartOffsets"], [k])          # one part per step
            _append(steps["NumberOfParts"], [1])
            _append(root["NumberOfPoints"], [count])
            _append(steps["PointOffsets"], [_append(root["Points"], points)])
            cell_offsets, connectivity_offsets = [], []
            for topo in TOPOLOGIES:
                g = root[topo]
                cells = count if topo == "Vertices" else 0
                cell_offsets.append(g["NumberOfCells"].shape[0] and int(np.sum(g["NumberOfCells"][()])))
                connectivity_offsets.append(g["Connectivity"].shape[0])
                _append(g["NumberOfCells"], [cells])
                _append(g["NumberOfConnectivityIds"], [cells])
                _append(g["Offsets"], np.arange(cells + 1))
                _append(g["Connectivity"], np.arange(cells))
            _append(steps["CellOffsets"], [cell_offsets])
            _append(steps["ConnectivityIdOffsets"], [connectivity_offsets])
            for name, a in arrays.items():
                _append(steps["PointDataOffsets"][name], [_append(root["PointData"][name], a)])
            steps.attrs["NSteps"] = k + 1

    def _truncate(self, keep: int):
        """Drop the steps after the first `keep` (written after the checkpoint)."""
        with h5py.File(self.path, "a") as f:
            root = f["VTKHDF"]
            steps = root["Steps"]
            if int(steps.attrs["NSteps"]) <= keep:
                return
            def cut(ds, n):
                ds.resize(n, axis=0)
            points = int(steps["PointOffsets"][keep])
            cut(root["Points"], points)
            cut(root["NumberOfPoints"], keep)
            for topo, cells, ids in zip(TOPOLOGIES, steps["CellOffsets"][keep], steps["ConnectivityIdOffsets"][keep]):
                g = root[topo]
                cut(g["NumberOfCells"], keep)
                cut(g["NumberOfConnectivityIds"], keep)
                cut(g["Offsets"], int(cells) + keep)    # cells + 1 offsets per step
                cut(g["Connectivity"], int(ids))
            for name, ds in steps["PointDataOffsets"].items():
                cut(root["PointData"][name], int(ds[keep]))
                cut(ds, keep)
            for name in ("Values", "PartOffsets", "NumberOfParts", "PointOffsets", "CellOffsets",
                         "ConnectivityIdOffsets"):
                cut(steps[name], keep)
            steps.attrs["NSteps"] = keep
