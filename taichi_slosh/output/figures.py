"""Figures like the paper's, from a results file (HDF5), drawn with matplotlib (Agg).

    paths = plot_results("out/pitch.h5")                 # -> out/figures/*.png

Written, each only where the file has the data:
    wave_height.png     wave-gauge histories, with linear theory where it applies
    pressure.png        pressure-probe histories
    velocity.png        velocity vectors at chosen times (Fig. 6)
    pressure_field.png  particles coloured by pressure at chosen times (Fig. 10)
    particles.png       particle snapshots (Figs. 3 and 9)

Snapshots are drawn in the tank frame, as stored. Nothing here imports Taichi or pyplot
(each figure has its own Agg canvas, so no global backend is switched).
"""
from __future__ import annotations

import math
import warnings
from pathlib import Path
from typing import Optional, Sequence

import numpy as np

from ..probe_kinds import KINDS
from ..theory import wave_elevation
from .results import case_from_json, open_results, read_snapshots

FLUID_COLOUR = "#2868cd"
WALL_COLOUR = "#969696"


# --------------------------------------------------------------------------------------
# reading

class _Snapshot:
    __slots__ = ("t", "position", "velocity", "pressure")

    def __init__(self, t, position, velocity, pressure):
        self.t, self.position, self.velocity, self.pressure = t, position, velocity, pressure


def _read(path):
    out = {"probes": [], "snapshots": [], "walls": None, "wall_kind": None, "case": None}
    with open_results(path) as f:
        if "case" in f.attrs:
            try:
                out["case"] = case_from_json(f.attrs["case"])
            except Exception as err:
                warnings.warn(f"{path}: could not rebuild the case ({err}); plotting without it")
        if "probes" in f:
            for name, g in f["probes"].items():
                kind = g.attrs.get("kind", "")
                kind = kind.decode() if isinstance(kind, bytes) else str(kind)
                out["probes"].append(dict(name=name, kind=kind,
                                          x=float(g.attrs.get("x", np.nan)), y=float(g.attrs.get("y", np.nan)),
                                          t=np.asarray(g["t"][()], float), value=np.asarray(g["value"][()], float)))
        for s in read_snapshots(f):
            def get(name):
                return np.asarray(s[name], float) if name in s else None
            out["snapshots"].append(_Snapshot(s["t"], get("position"), get("velocity"), get("pressure")))
        if "walls" in f and "position" in f["walls"]:
            out["walls"] = np.asarray(f["walls"]["position"][()], float)
            if "kind" in f["walls"]:
                out["wall_kind"] = np.asarray(f["walls"]["kind"][()])
    out["snapshots"].sort(key=lambda s: s.t)
    return out


def _theory(case, x, t):
    """Linear-theory elevation at gauge x, or None where theory does not apply."""
    if case is None:
        return None
    try:
        eta = wave_elevation(case, x, t)
    except Exception as err:  # a reference curve must not stop the figures
        warnings.warn(f"theory.wave_elevation failed for x = {x}: {err}")
        return None
    if eta is None:
        return None
    eta = np.asarray(eta, float)
    return eta if eta.shape == np.shape(t) else None


def _pick(snapshots, times: Optional[Sequence[float]], default_count: int):
    """Snapshots nearest to `times` (each once), or `default_count` spread over the run,
    leaving out t = 0 when there are later ones."""
    if not snapshots:
        return []
    ts = np.array([s.t for s in snapshots])
    if times is None:
        first = 1 if len(snapshots) > 1 else 0
        k = min(default_count, len(snapshots) - first)
        idx = np.unique(np.round(np.linspace(first, len(snapshots) - 1, k)).astype(int))
    else:
        idx = []
        for t in times:
            i = int(np.argmin(np.abs(ts - float(t))))
            if i not in idx:
                idx.append(i)
    return [snapshots[i] for i in idx]


# --------------------------------------------------------------------------------------
# drawing

def _figure(figsize):
    """A Figure on its own Agg canvas: no pyplot, no global backend switch."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    fig = Figure(figsize=figsize, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _grid(n, aspect):
    if aspect >= 2.5:                      # long, shallow tanks: wide panels
        cols = 1 if n <= 4 else 2
    else:
        cols = 1 if n == 1 else 2 if n <= 4 else 3
    return math.ceil(n / cols), cols


def _panels(n, case, aspect_hint):
    rows, cols = _grid(n, aspect_hint)
    w = (9.0 if cols == 1 and aspect_hint >= 2.5 else 5.0) * cols
    h = max(1.6, min(4.5, w / cols / aspect_hint)) * rows + 0.6
    fig = _figure((w, h))
    axes = fig.subplots(rows, cols, squeeze=False, sharex=True, sharey=True)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, list(axes.flat[:n])


def _outer(axes):
    for ax in axes:
        ax.label_outer()


def _tank(ax, case, walls):
    if walls is not None and len(walls):
        ax.plot(walls[:, 0], walls[:, 1], ".", ms=1.0, color=WALL_COLOUR, zorder=1)
    if case is not None:
        L, H = case.tank.length, case.tank.height
        ax.plot([0, L, L, 0, 0], [0, 0, H, H, 0], "-", color="k", lw=0.8, zorder=3)
        for b in case.baffles:
            if b.thickness > 0:
                ax.add_patch(_rect(b.x - b.thickness / 2, 0.0, b.thickness, b.height))
            else:
                ax.plot([b.x, b.x], [0, b.height], "-", color="k", lw=1.5, zorder=3)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")


def _rect(x, y, w, h):
    from matplotlib.patches import Rectangle
    return Rectangle((x, y), w, h, color="0.3", zorder=3)


def _limits(ax, case, data):
    if case is not None:
        L, H = case.tank.length, case.tank.height
        pad = 0.03 * max(L, H)
        ax.set_xlim(-pad, L + pad)
        ax.set_ylim(-pad, H + pad)
    elif data is not None and len(data):
        lo, hi = data.min(axis=0), data.max(axis=0)
        pad = 0.03 * float(max(hi - lo))
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)


def _marker_size(fig, ax, case, points):
    """Scatter marker area (pt^2) of about one particle spacing."""
    dx = case.numerics.dx if case is not None else None
    if dx is None:
        return 2.0
    fig.canvas.draw()
    x0, x1 = ax.get_xlim()
    width_pt = ax.get_window_extent().width * 72.0 / fig.dpi
    d = dx / (x1 - x0) * width_pt
    return float(np.clip(d * d, 0.05, 40.0))


def probe_histories(probes, case, path, kinds: Optional[Sequence[str]] = None):
    """One panel per probe (rows of name, kind, x, y, t, value), wave gauges with linear
    theory where it applies; only the given probe kinds, all by default. None if no rows."""
    rows = [p for p in probes if kinds is None or p["kind"] in kinds]
    if not rows:
        return None
    fig = _figure((8, 2.4 * len(rows) + 0.6))
    axes = fig.subplots(len(rows), 1, squeeze=False, sharex=True)
    for ax, p in zip(axes[:, 0], rows):
        kind = KINDS[p["kind"]]
        big = np.nanmax(np.abs(p["value"]), initial=0)
        if kind.unit == "m":
            scale, unit = (1000.0, "mm") if big < 0.1 else (1.0, "m")
        elif kind.unit == "Pa":
            scale, unit = (1e-3, "kPa") if big >= 1e4 else (1.0, "Pa")
        else:
            scale, unit = 1.0, kind.unit
        ax.plot(p["t"], p["value"] * scale, "-", color=FLUID_COLOUR if kind.unit == "m" else "C3", lw=1.1,
                label="SPH")
        if p["kind"] == "wave_gauge":
            eta = _theory(case, p["x"], p["t"])
            if eta is not None:
                ax.plot(p["t"], eta * scale, "--", color="k", lw=1.0, label="linear theory")
        where = f"x = {p['x']:.4g} m" if not kind.uses_y else f"({p['x']:.4g}, {p['y']:.4g}) m"
        ax.set_ylabel(f"{kind.symbol} [{unit}]")
        ax.set_title(f"{p['name']}: {kind.quantity} at {where}", fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    axes[-1, 0].set_xlabel("t [s]")
    if case is not None:
        fig.suptitle(f"{case.name}: {case.features.label}, dx = {case.numerics.dx:g} m")
    fig.savefig(path, dpi=120)
    return path


def _aspect(case, snaps):
    if case is not None:
        return case.tank.length / case.tank.height
    p = snaps[0].position
    span = p.max(axis=0) - p.min(axis=0)
    return float(span[0] / max(span[1], 1e-12))


def _thin(points, case, target):
    """Indices of about `target` points, one per cell of a square grid, and the cell size."""
    n = len(points)
    dx = case.numerics.dx if case is not None else None
    lo, hi = points.min(axis=0), points.max(axis=0)
    if dx is None:
        dx = math.sqrt(max(float(np.prod(hi - lo)), 1e-12) / max(n, 1))
    cell = dx * max(1.0, math.sqrt(n / target))
    ij = np.floor((points - lo) / cell).astype(np.int64)
    _, keep = np.unique(ij[:, 0] * (int(ij[:, 1].max(initial=0)) + 1) + ij[:, 1], return_index=True)
    return np.sort(keep), cell


def _velocity(snaps, case, walls, path):
    snaps = [s for s in snaps if s.velocity is not None and s.position is not None]
    if not snaps:
        return None
    fig, axes = _panels(len(snaps), case, _aspect(case, snaps))
    vmax = max(float(np.nanmax(np.linalg.norm(s.velocity, axis=1), initial=0.0)) for s in snaps) or 1.0
    q = None
    for ax, s in zip(axes, snaps):
        _tank(ax, case, walls)
        keep, spacing = _thin(s.position, case, 900)
        p, v = s.position[keep], s.velocity[keep]
        speed = np.linalg.norm(v, axis=1)
        # arrows in data units: the fastest spans two arrow spacings
        q = ax.quiver(p[:, 0], p[:, 1], v[:, 0], v[:, 1], speed, cmap="viridis", clim=(0, vmax),
                      angles="xy", scale_units="xy", scale=vmax / (2.0 * spacing), width=0.002,
                      headwidth=3.5, headlength=4, headaxislength=3.5, zorder=2)
        ax.set_title(f"t = {s.t:.3f} s", fontsize=10)
        _limits(ax, case, s.position)
    _outer(axes)
    fig.colorbar(q, ax=axes, shrink=0.8, label="|v| relative to the tank [m/s]")
    fig.suptitle(f"{case.name + ': ' if case is not None else ''}velocity (tank frame)")
    fig.savefig(path, dpi=130)
    return path


def _pressure_field(snaps, case, walls, path):
    snaps = [s for s in snaps if s.pressure is not None and s.position is not None]
    if not snaps:
        return None
    fig, axes = _panels(len(snaps), case, _aspect(case, snaps))
    hi = max(float(np.nanpercentile(s.pressure, 99.5)) for s in snaps)
    lo = min(0.0, min(float(np.nanpercentile(s.pressure, 0.5)) for s in snaps))
    factor, unit = (1e-3, "kPa") if max(abs(hi), abs(lo)) >= 1e4 else (1.0, "Pa")
    sc = ms = None
    for ax, s in zip(axes, snaps):
        _tank(ax, case, walls)
        _limits(ax, case, s.position)
        if ms is None:
            ms = _marker_size(fig, ax, case, s.position)
        sc = ax.scatter(s.position[:, 0], s.position[:, 1], c=s.pressure * factor, s=ms, marker="s",
                        linewidths=0, cmap="jet", vmin=lo * factor, vmax=hi * factor, zorder=2)
        ax.set_title(f"t = {s.t:.3f} s", fontsize=10)
    _outer(axes)
    fig.colorbar(sc, ax=axes, shrink=0.8, label=f"p [{unit}]")
    fig.suptitle(f"{case.name + ': ' if case is not None else ''}pressure field (tank frame)")
    fig.savefig(path, dpi=130)
    return path


def _particles(snaps, case, walls, path):
    snaps = [s for s in snaps if s.position is not None]
    if not snaps:
        return None
    fig, axes = _panels(len(snaps), case, _aspect(case, snaps))
    ms = None
    for ax, s in zip(axes, snaps):
        _tank(ax, case, walls)
        _limits(ax, case, s.position)
        if ms is None:
            ms = _marker_size(fig, ax, case, s.position)
        ax.scatter(s.position[:, 0], s.position[:, 1], s=ms, color=FLUID_COLOUR, marker="o",
                   linewidths=0, zorder=2)
        ax.set_title(f"t = {s.t:.3f} s", fontsize=10)
    _outer(axes)
    fig.suptitle(f"{case.name + ': ' if case is not None else ''}particles (tank frame)")
    fig.savefig(path, dpi=130)
    return path


def plot_results(results_path, out_dir=None, times: Optional[Sequence[float]] = None) -> list[Path]:
    """Write the figures of a results file; return their paths.

    out_dir: default `<results file's folder>/figures`.
    times:   snapshot times for the field figures (the nearest stored snapshot is used);
             default: four (six for particles) spread over the run.
    """
    results_path = Path(results_path)
    if not results_path.is_file():
        raise FileNotFoundError(f"no results file {results_path}")
    out = Path(out_dir) if out_dir is not None else results_path.parent / "figures"
    out.mkdir(parents=True, exist_ok=True)
    data = _read(results_path)
    case, walls = data["case"], data["walls"]
    written = []
    for kind, name in (("wave_gauge", "wave_height.png"), ("pressure", "pressure.png")):
        p = probe_histories(data["probes"], case, out / name, kinds=[kind])
        if p:
            written.append(p)
    snaps4 = _pick(data["snapshots"], times, 4)
    snaps6 = _pick(data["snapshots"], times, 6)
    for fn, snaps, name in ((_velocity, snaps4, "velocity.png"),
                            (_pressure_field, snaps4, "pressure_field.png"),
                            (_particles, snaps6, "particles.png")):
        if snaps:
            p = fn(snaps, case, walls, out / name)
            if p:
                written.append(p)
    return written
