"""The response-curve figure of a sweep: peak and RMS elevation at each wave gauge, and
peak wall pressure at each pressure probe, against the excitation period, with the linear
natural periods of the tank marked."""
from __future__ import annotations

import math

import numpy as np

from ..theory import natural_frequency

MODES = 6  # natural periods 1..MODES are marked where they fall in the plotted range


def _abscissa(axes):
    """(key, transform, label, whether it is a period) of the axis to plot against: an excitation period if one is
    swept, else its frequency as a period, else the first axis as it is."""
    keys = [k for k, _ in axes]
    for k in keys:
        if k.endswith(".period"):
            return k, float, "excitation period T [s]", True
    for k in keys:
        if k.endswith(".omega"):
            return k, lambda w: 2 * math.pi / float(w), "excitation period T = 2 pi / omega [s]", True
    return keys[0], float, keys[0], False


def _natural_periods(case, groups, lo, hi):
    """{(mode, period)} within [lo, hi] for every tank length and gravity among the points."""
    marks = set()
    depth = case.still_level
    for values in groups:
        L = float(values.get("tank.length", case.tank.length))
        g = float(values.get("fluid.gravity", case.fluid.gravity))
        for n in range(1, MODES + 1):
            T = 2 * math.pi / natural_frequency(L, depth, n, g)
            if lo <= T <= hi:
                marks.add((n, round(T, 4)))
    return sorted(marks)


def response_curves(rows, case, axes, path):
    """Write the figure to `path` and return it; None if there is nothing to plot (no
    probes, or a swept setting that is not a number)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    key, to_x, xlabel, is_period = _abscissa(axes)
    others = [k for k, _ in axes if k != key]
    try:
        xs = np.array([to_x(r[key]) for r in rows])
    except (TypeError, ValueError):
        return None
    cols = [c for r in rows for c in r]
    gauges = sorted({c[:-7] for c in cols if c.endswith("_peak_m")})
    pressures = sorted({c[:-8] for c in cols if c.endswith("_peak_Pa")})
    panels = [("elevation", gauges), ("pressure", pressures)]
    panels = [(kind, names) for kind, names in panels if names]
    if not panels:
        return None

    def value(r, col):
        v = r.get(col, math.nan)
        return float(v) if r["status"] == "finished" and isinstance(v, (int, float)) else math.nan

    # one line per combination of the other axes
    groups = {}
    for i, r in enumerate(rows):
        groups.setdefault(tuple(r[k] for k in others), []).append(i)
    fig, axs = plt.subplots(len(panels), 1, figsize=(8, 3.2 * len(panels) + 0.6), sharex=True, squeeze=False)
    for ax, (kind, names) in zip(axs[:, 0], panels):
        for gi, (combo, idx) in enumerate(groups.items()):
            idx = sorted(idx, key=lambda i: xs[i])
            tag = ", ".join(f"{k.rsplit('.', 1)[-1]}={v}" for k, v in zip(others, combo))
            for pi, name in enumerate(names):
                colour = f"C{(gi * len(names) + pi) % 10}"
                label = name + (f" ({tag})" if tag else "")
                if kind == "elevation":
                    ax.plot(xs[idx], [1000 * value(rows[i], f"{name}_peak_m") for i in idx], "o-",
                            color=colour, label=f"{label}: peak |eta|")
                    ax.plot(xs[idx], [1000 * value(rows[i], f"{name}_rms_m") for i in idx], "s--",
                            color=colour, ms=4, label=f"{label}: RMS")
                else:
                    ax.plot(xs[idx], [1e-3 * value(rows[i], f"{name}_peak_Pa") for i in idx], "o-",
                            color=colour, label=f"{label}: peak p")
        ax.set_ylabel("elevation [mm]" if kind == "elevation" else "wall pressure [kPa]")
        ax.grid(alpha=0.3)
    if is_period and len(xs):
        span = max(xs.max() - xs.min(), 1e-9)
        lo, hi = xs.min() - 0.05 * span, xs.max() + 0.05 * span
        groups_values = [dict(zip(others, combo)) for combo in groups]
        for n, T in _natural_periods(case, groups_values, lo, hi):
            # linear surge or pitch about mid-length excites the odd (antisymmetric) modes
            style = dict(color="k", ls=":", lw=1.2) if n % 2 else dict(color="0.6", ls=":", lw=1.0)
            for ax in axs[:, 0]:
                ax.axvline(T, **style)
            axs[-1, 0].annotate(f"T{n} = {T:.3g} s", (T, 0.0), xycoords=("data", "axes fraction"),
                                xytext=(3, 4), textcoords="offset points", fontsize=8)
        axs[0, 0].set_xlim(lo, hi)
    for ax in axs[:, 0]:
        ax.legend(fontsize=7, loc="best")
    axs[-1, 0].set_xlabel(xlabel)
    fig.suptitle(f"{case.name}: response over {len(rows)} points (dotted: linear natural periods)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
