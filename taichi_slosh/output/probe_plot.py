"""probes.png: every probe's history, one panel per probe kind, with linear theory where
it applies (wave gauges of a still fill under surge, pitch or a free standing wave)."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def plot_probes(case, series: dict, path) -> None:
    from ..theory import wave_elevation
    kinds = {p.name: p for p in case.probes}
    gauges = [n for n in series if kinds[n].kind == "wave_gauge"]
    pressures = [n for n in series if kinds[n].kind == "pressure"]
    panels = [(gauges, "elevation above still level (m)"), (pressures, "pressure (Pa)")]
    panels = [p for p in panels if p[0]]
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 3.2 * len(panels)), squeeze=False, sharex=True)
    for ax, (names, label) in zip(axes[:, 0], panels):
        for name in names:
            t, v = (np.asarray(a) for a in series[name])
            line, = ax.plot(t, v, lw=1.2, label=f"{name} (x = {kinds[name].x:g} m)")
            if kinds[name].kind == "wave_gauge" and len(t):
                ref = wave_elevation(case, kinds[name].x, t)
                if ref is not None:
                    ax.plot(t, ref, "--", lw=0.9, color=line.get_color(), alpha=0.7,
                            label=f"{name}, linear theory")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    axes[-1, 0].set_xlabel("t (s)")
    fig.suptitle(f"{case.name}: probes ({case.features.preset}, dx = {case.numerics.dx:g} m)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
