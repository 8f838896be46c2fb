"""Run time against error on problems with a known answer (VALIDATION.md), per preset and
resolution. Writes a JSON and CSV table and one log-log plot per problem (error against wall
time, one curve per preset, points labelled by particles across the depth).

    python tools/accuracy_bench.py --quick            # minutes
    python tools/accuracy_bench.py                    # the full sweep, about an hour
    python tools/accuracy_bench.py --problems surge_t13 --presets traditional improved delta
    python tools/accuracy_bench.py --problems free_mode --presets consistent --seeds 4   # 4 jittered starts:
                                      # an undamped candidate's period scatters by tenths of a percent

Problems:
  hydrostatic   still 0.3 m fill in a 0.6 x 0.4 m tank: |mean bottom pressure / rho g h - 1|
  free_mode     first mode of a 0.3 m tank, 0.12 m fill, 6 mm at the walls (k a = 0.06), four
                periods: |period / linear theory - 1|
  surge_offres  1.73 m tank, 0.6 m fill, A = 20 mm at 0.7 omega_1: a 40 mm linear response
                (k a = 0.07) against the linear transient plus its second-order part
                (theory.surge_elevation_second_order): RMS gauge error over the linear peak;
                error_linear: against the linear transient alone
  surge_t13     the paper's 1.73 m tank at T = 1.3 s, A = 32 mm, 10 s: RMS gauge difference
                from linear theory relative to its peak (not a linear regime: a comparison)
  free_mode_long  the free mode for 50 periods (33.6 s): the wave energy kept (wave_energy_kept)
  wave_decay    from the free_mode runs: the effective viscosity nu_num = decay / (2 k^2) of
                the first mode (VALIDATION.md 3), in m^2/s; lower is better
  still_water   the hydrostatic tank for 10 s: |mean bottom pressure over 5-10 s / rho g h - 1|,
                with its noise (std / rho g h) and the largest speed at the end / sqrt(g h)
  still_water_long  the same for 30 s, with max_speed_after_10s: the largest speed over 10-30 s
                (every 0.05 s) / sqrt(g h), which issue 10 bounds by 1e-3
  pitch_4deg    pitch_pressure_4deg (0.92 m tank, 75% fill, 4 deg at 2 rad/s, 10 s): the worst
                of P1 and P2's |amplitude / linear theory - 1| (VALIDATION.md 2: 327 and 323 Pa),
                with their means against rho g depth and the residual after the fit / amplitude:
                in all, below and above half the fill's acoustic mode c / (4 depth), as noise,
                once the first mode's free oscillation (excited by the start) is fitted too, and
                from rest: against the steady swing plus the free modes that linear theory
                gives for a start from rest (theory.pitch_start_pressure), nothing else fitted
  pitch_8deg    pitch_pressure_8deg, the same against twice the 4-degree linear swing (VALIDATION.md 2)

Every row also carries the end state's density consistency (p99 of |sum_j m_j W_ij / rho_i
- 1| over complete supports), the drift of the centre-of-mass height (the last forcing
period's mean, or the last second's, less the start, in dx; and the same less the waves' own
raise of it, mean(eta^2) / 2h for a single-valued surface eta(x) read from the top particle of
each column, the net drift) and of the total energy
(kinetic, potential and elastic, over m g H); free_mode rows the share of the initial wave
energy rho g a^2 L / 4 left at the end and the largest kinetic energy over it.

Rows are merged into OUT/accuracy.json as they finish (a run of the same problem, preset and
resolution replaces the old row), so sweeps can be split over several invocations and an
interrupted sweep keeps what it measured. OUT/accuracy.md is the table for the results page.
"""
from __future__ import annotations

import argparse
import csv
import dataclasses
import json
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

import taichi_slosh as ts  # noqa: E402
from taichi_slosh.settings import (Case, FluidBlock, Harmonic, Motion, Numerics, Probe, Tank,  # noqa: E402
                                   apply_overrides)
from taichi_slosh.theory import (acoustic_frequency, fitted_wave, natural_frequency, numerical_viscosity,  # noqa: E402
                                 pitch_start_pressure, split_bands, surge_elevation_second_order, wave_elevation)

RHO, G = 1000.0, 9.81


# ---------------------------------------------------------------------------- problems
def hydrostatic(n_depth):
    h = 0.3
    case = Case(name="hydrostatic", tank=Tank(0.6, 0.4), fluid_blocks=[FluidBlock(height=h)],
                probes=[Probe("bottom", "pressure", 0.3, 0.0)],
                numerics=Numerics(dx=h / n_depth, t_end=1.0, snapshot_interval=0.0))

    def error(sim):
        t, p = sim.probe("bottom")
        return {"error": abs(np.mean(p[t >= 0.5]) / (RHO * G * h) - 1)}
    return case, error


def free_mode(n_depth):
    L, h = 0.3, 0.12
    case = Case(name="free_mode", tank=Tank(L, 0.25), fluid_blocks=[FluidBlock(height=h, wave_amplitude=0.006)],
                probes=[Probe("gauge", "wave_gauge", L / 4)],
                numerics=Numerics(dx=h / n_depth, t_end=2.7, probe_interval=0.005, snapshot_interval=0.0))
    expected = 2 * math.pi / natural_frequency(L, h)

    def error(sim):
        t, eta = sim.probe("gauge")
        period, decay = fitted_wave(t, eta, expected)
        return {"error": abs(period / expected - 1), "period_error": period / expected - 1,
                "nu_num": numerical_viscosity(decay, L)}
    return case, error


def free_mode_long(n_depth):
    """The free mode for 50 periods: the wave energy a scheme keeps over a long run."""
    case, error = free_mode(n_depth)
    case.name = "free_mode_long"
    case.numerics.t_end = 50 * 2 * math.pi / natural_frequency(case.tank.length, case.fluid_blocks[0].height)
    case.numerics.probe_interval = 0.01
    return case, error


def _surge(name, n_depth, amplitude, period, t_end, second_order=False):
    """second_order: the error against linear + second-order theory (error_linear: against
    linear theory alone)."""
    h = 0.6
    case = Case(name=name, tank=Tank(1.73, 1.15), fluid_blocks=[FluidBlock(height=h)],
                motion=Motion(surge=Harmonic(amplitude, period, math.pi / 2)),
                probes=[Probe("gauge", "wave_gauge", 0.05)],
                numerics=Numerics(dx=h / n_depth, t_end=t_end, snapshot_interval=0.0))

    def error(sim):
        t, eta = sim.probe("gauge")
        ref = wave_elevation(case, 0.05, t)
        peak = np.abs(ref).max()
        linear = float(np.sqrt(np.mean((eta - ref) ** 2)) / peak)
        if not second_order:
            return {"error": linear}
        ref = ref + surge_elevation_second_order(1.73, h, amplitude, period, math.pi / 2, 0.05, t)
        return {"error": float(np.sqrt(np.mean((eta - ref) ** 2)) / peak), "error_linear": linear}
    return case, error


def surge_offres(n_depth):
    w1 = natural_frequency(1.73, 0.6)
    # a linear wave must be both small (k a << 1) and resolved (a of a few dx): with
    # k h = 1.1, a / dx = (k a) n / 1.1, so 40 mm is 0.7 dx at n = 10 and 2 dx at n = 30. The
    # second-order part is 4% of the peak at the gauge: linear theory alone is a floor that
    # every converged run stands on (benchmarks.md, "Twenty-fourth round")
    return _surge("surge_offres", n_depth, 0.02, 2 * math.pi / (0.7 * w1), 2 * 2 * math.pi / (0.7 * w1),
                  second_order=True)


def surge_t13(n_depth):
    return _surge("surge_t13", n_depth, 0.032, 1.3, 10.0)


def still_water(n_depth):
    case, _ = hydrostatic(n_depth)
    case.numerics.t_end = 10.0
    h = case.fluid_blocks[0].height

    def error(sim):
        t, p = sim.probe("bottom")
        late = t >= 5.0
        return {"error": abs(np.mean(p[late]) / (RHO * G * h) - 1), "noise": float(np.std(p[late]) / (RHO * G * h)),
                "max_speed": float(np.abs(sim.velocities()).max() / math.sqrt(G * h))}
    return case, error


def still_water_long(n_depth):
    """The still tank for 30 s: issue 10 bounds its largest speed after 10 s, and its
    stick-slip bursts come between 10 and 30 s (max_speed_after_10s, from the trace)."""
    case, error = still_water(n_depth)
    case.name = "still_water_long"
    case.numerics.t_end = 30.0
    return case, error


# VALIDATION.md 2: linear pressure swing and hydrostatic mean at P1 (0.06 m) and P2 (0.17 m),
# at 4 degrees; the swing is linear in the angle (8 degrees: twice), the mean is not changed
PITCH_4DEG = {"P1": (327.0, 3973.0), "P2": (323.0, 2894.0)}


def _pitch(case_name, n_depth, scale):
    case = ts.load_case(case_name)
    case.numerics.dx = case.fluid_blocks[0].height / n_depth
    case.numerics.snapshot_interval = 0.0
    omega = 2 * math.pi / case.motion.pitch.period
    depth = case.still_level
    omega_1 = natural_frequency(case.tank.length, depth)

    def error(sim):
        out = {}
        for name, (amplitude_4deg, mean) in PITCH_4DEG.items():
            amplitude = scale * amplitude_4deg
            t, p = sim.probe(name)
            k = t >= 2.0   # past the start
            A = np.column_stack([np.ones(k.sum()), np.sin(omega * t[k]), np.cos(omega * t[k])])
            c, *_ = np.linalg.lstsq(A, p[k], rcond=None)
            fit_amplitude = math.hypot(c[1], c[2])
            out[f"{name}_amplitude_error"] = fit_amplitude / amplitude - 1
            out[f"{name}_mean_error"] = c[0] / mean - 1
            residual = p[k] - A @ c
            out[f"{name}_residual"] = float(np.std(residual) / amplitude)
            # the residual's two parts: below half the fill's first acoustic mode (the
            # hydrodynamic transients and harmonics) and above it (the model's acoustic ringing)
            low, high = split_bands(t[k], residual, 0.5 * acoustic_frequency(depth, sim.solver.sound_speed))
            out[f"{name}_residual_hydrodynamic"] = float(np.std(low) / amplitude)
            out[f"{name}_residual_acoustic"] = float(np.std(high) / amplitude)
            # and what is left once the first mode's free oscillation is fitted too: linear
            # theory from rest is the steady response plus free modes, and the start excites
            # the first (0.88 Hz), which decays at the scheme's damping, not water's
            with_mode = np.column_stack([A] + [f(omega_1 * t[k]) * t[k] ** e for e in (0, 1) for f in (np.sin, np.cos)])
            c_mode, *_ = np.linalg.lstsq(with_mode, p[k], rcond=None)
            out[f"{name}_noise"] = float(np.std(p[k] - with_mode @ c_mode) / amplitude)
            # against linear theory from rest, nothing fitted but the steady swing: the start's
            # free modes are theory.pitch_start_pressure (38 / 44 Pa at P1 / P2, 4 degrees)
            probe = next(pr for pr in case.probes if pr.name == name)
            motion = case.motion.pitch
            free = pitch_start_pressure(case.tank.length, depth, motion.amplitude, motion.period, motion.phase,
                                        case.motion.centre[1] - depth, probe.x, probe.y, t[k], case.fluid.gravity, RHO)
            c_rest, *_ = np.linalg.lstsq(A, p[k] - free, rcond=None)
            out[f"{name}_residual_from_rest"] = float(np.std(p[k] - free - A @ c_rest) / amplitude)
        out["error"] = max(abs(out["P1_amplitude_error"]), abs(out["P2_amplitude_error"]))
        return out
    return case, error


def pitch_4deg(n_depth):
    return _pitch("pitch_pressure_4deg", n_depth, 1.0)


def pitch_8deg(n_depth):
    return _pitch("pitch_pressure_8deg", n_depth, 2.0)


PROBLEMS = {"hydrostatic": hydrostatic, "free_mode": free_mode, "free_mode_long": free_mode_long, "surge_offres": surge_offres, "surge_t13": surge_t13,
            "still_water": still_water, "still_water_long": still_water_long, "pitch_4deg": pitch_4deg, "pitch_8deg": pitch_8deg}
FULL = {"hydrostatic": [10, 20, 40, 80], "free_mode": [10, 16, 24, 40], "free_mode_long": [20],
        "surge_offres": [10, 15, 20, 30], "surge_t13": [10, 15, 20, 30],
        "still_water": [10, 20, 40], "still_water_long": [10, 20], "pitch_4deg": [15, 31], "pitch_8deg": [15, 31]}
QUICK = {"hydrostatic": [10, 15, 20, 30], "free_mode": [10, 13, 16, 20], "free_mode_long": [],
         "surge_offres": [8, 10, 12, 15], "surge_t13": [10], "still_water": [10, 20], "still_water_long": [],
         "pitch_4deg": [15], "pitch_8deg": []}


class Trace:
    """A Simulation listener: energy and centre-of-mass height every `every`-th probe sample."""

    def __init__(self, every=5):
        self.every, self.count = every, 0
        self.t, self.energy, self.kinetic, self.height, self.wave_raise = [], [], [], [], []
        self.max_speed = []   # the step's largest particle speed, m/s

    def __call__(self, sim, event):
        if event != "probe":
            return
        if self.count % self.every == 0:
            e = sim.energy()
            self.t.append(sim.t)
            self.energy.append(e["total"])
            self.kinetic.append(e["kinetic"])
            self.height.append(float(sim.centre_of_mass()[1]))
            self.wave_raise.append(wave_raise(sim))
            self.max_speed.append(sim.status.max_speed)
        self.count += 1


def wave_raise(sim):
    """How much the waves alone raise the centre of mass: with a single-valued surface
    h + eta(x) and its volume kept (mean eta = 0), y_c = h / 2 + mean(eta^2) / 2h. eta is read
    from the highest particle of each dx-wide column, half a spacing above its centre (exact on
    the still lattice), less its mean."""
    case, dx = sim.case, sim.case.numerics.dx
    x = sim.solver.fluid.x.to_numpy()
    column = np.clip((x[:, 0] / dx).astype(int), 0, int(case.tank.length / dx) - 1)
    top = np.full(column.max() + 1, -np.inf)
    np.maximum.at(top, column, x[:, 1])
    eta = top[np.isfinite(top)] + 0.5 * dx
    eta -= eta.mean()
    return float(np.mean(eta**2) / (2 * case.fluid_blocks[0].height))


def wave_energy_kept(t, eta, case, periods=1):
    """(A_end / A_start)^2 of the first mode at the gauge: the amplitudes of least-squares
    sinusoids at the linear period (with a mean) over the first and the last `periods` periods."""
    period = 2 * math.pi / natural_frequency(case.tank.length, case.fluid_blocks[0].height)
    t, eta = np.asarray(t, float), np.asarray(eta, float)

    def amplitude(window):
        w = 2 * math.pi / period
        A = np.column_stack([np.cos(w * t[window]), np.sin(w * t[window]), np.ones(window.sum())])
        a, b, _ = np.linalg.lstsq(A, eta[window], rcond=None)[0]
        return math.hypot(a, b)
    first = t <= t[0] + periods * period
    last = t >= t[-1] - periods * period
    return float((amplitude(last) / amplitude(first)) ** 2)


def state_metrics(sim, trace, problem):
    """The drifts every row carries (see the module docstring)."""
    case = sim.case
    t, height, raised = np.array(trace.t), np.array(trace.height), np.array(trace.wave_raise)
    window = case.motion.surge.period if case.motion.surge else (
        case.motion.pitch.period if case.motion.pitch else 1.0)
    late = t >= t[-1] - window
    m = sim.masses()
    out = {"consistency_p99": sim.density_consistency()["p99"],
           "centre_drift_dx": float((height[late].mean() - height[0]) / case.numerics.dx),
           "centre_drift_net_dx": float(((height - raised)[late].mean() - (height - raised)[0]) / case.numerics.dx),
           "energy_drift": float((trace.energy[-1] - trace.energy[0]) / (m.sum() * G * case.tank.height))}
    if problem in ("still_water", "still_water_long"):
        after = t >= 10.0 - 1e-9
        if after.any():
            speed = np.array(trace.max_speed)[after].max()
            out["max_speed_after_10s"] = float(speed / math.sqrt(G * case.fluid_blocks[0].height))
    if problem in ("free_mode", "free_mode_long"):
        # the wave's energy is what the run holds above the same tank's still run: the
        # lattice settles and the acoustic start decays in both
        still = dataclasses.replace(case, fluid_blocks=[dataclasses.replace(case.fluid_blocks[0], wave_amplitude=0.0)])
        rest = ts.Simulation(still)
        rest_trace = Trace(every=1)
        rest.listeners.append(rest_trace)
        rest.run()
        block = case.fluid_blocks[0]
        wave = RHO * G * block.wave_amplitude**2 * case.tank.length / 4
        lost = (trace.energy[-1] - trace.energy[0]) - (rest_trace.energy[-1] - rest_trace.energy[0])
        # the energy balance is a small difference of large numbers: the lattice settling
        # releases about six wave energies in both runs, so it is kept for reference only
        out["energy_kept_above_still"] = float(1 + lost / wave)
        out["wave_energy_kept"] = wave_energy_kept(*sim.probe("gauge"), case)
        out["kinetic_over_wave"] = float((max(trace.kinetic) - max(rest_trace.kinetic)) / wave)
    return out


def variant_key(preset, overrides):
    """A candidate's row label without a name: the preset and its switches, "delta,alpha=0"."""
    return preset + "".join(f",{k}={v}" for k, v in overrides.items())


def run_one(problem, n_depth, preset, overrides, series_dir=None, name=None):
    case, error = PROBLEMS[problem](n_depth)
    case = apply_overrides(case, preset=preset, settings=overrides)
    t0 = time.perf_counter()
    sim = ts.Simulation(case)
    compile_time = time.perf_counter() - t0
    trace = Trace()
    sim.listeners.append(trace)
    status = "ok"
    try:
        sim.run()
        metrics = error(sim)
        metrics.update(state_metrics(sim, trace, problem))
    except ts.SimulationUnstable as e:
        status, metrics = f"unstable: {e}", {"error": float("nan")}
    st = sim.stats()
    label = name or variant_key(preset, overrides)
    if series_dir and sim.probes is not None:
        os.makedirs(series_dir, exist_ok=True)
        np.savez_compressed(series_path(series_dir, problem, label, n_depth),
                            **{f"{k}_{q}": v for k in sim.series for q, v in zip(("t", "value"), sim.probe(k))})
    return {
        "problem": problem, "preset": label,
        "n_depth": n_depth, "dx": case.numerics.dx, "particles": st["fluid_particles"],
        "virtual_particles": st["virtual_particles"], "steps": st["steps"],
        "wall_time_s": st["wall_time_s"], "compile_time_s": compile_time,
        "particle_steps_per_s": st["particle_steps_per_s"], "error": metrics["error"], "status": status,
        "compiled_terms": " ".join(st["compiled_terms"]), **{k: v for k, v in metrics.items() if k != "error"},
    }


def series_path(series_dir, problem, preset, n_depth):
    return os.path.join(series_dir, f"{problem}_{preset.replace(',', '_')}_n{n_depth}.npz")


def gauge_history(out, problem, preset, n_depth):
    """(t, elevation) of a run's first probe from OUT/series, or None when not saved."""
    path = series_path(os.path.join(out, "series"), problem, preset, n_depth)
    if not os.path.exists(path):
        return None
    d = np.load(path)
    name = PROBLEMS[problem](n_depth)[0].probes[0].name
    return d[f"{name}_t"], d[f"{name}_value"]


def self_convergence(rows, problem, out):
    """{preset: {n: RMS difference from the preset's finest run / linear peak}}: whether a
    preset converges at all, where the reference answer (surge_t13) is not linear theory."""
    result = {}
    for preset in sorted({r["preset"] for r in rows if r["problem"] == problem}):
        ns = sorted(r["n_depth"] for r in rows
                    if r["problem"] == problem and r["preset"] == preset and r["status"] == "ok")
        finest = gauge_history(out, problem, preset, ns[-1]) if len(ns) >= 2 else None
        if finest is None:
            continue
        t, ref = finest
        case = PROBLEMS[problem](ns[-1])[0]
        peak = np.abs(wave_elevation(case, case.probes[0].x, t)).max()
        diffs = {}
        for n in ns[:-1]:
            run = gauge_history(out, problem, preset, n)
            if run is not None:
                diffs[n] = float(np.sqrt(np.mean((np.interp(t, *run) - ref) ** 2)) / peak)
        if diffs:
            result[preset] = (ns[-1], diffs)
    return result


def refit(row, out):
    """A free-mode row with its period error and nu_num fitted again from its saved gauge
    history (the fit was refined after some rows were measured)."""
    history = gauge_history(out, row["problem"], row["preset"], row["n_depth"])
    if row["problem"] != "free_mode" or history is None or row["status"] != "ok":
        return row
    case = PROBLEMS["free_mode"](row["n_depth"])[0]
    expected = 2 * math.pi / natural_frequency(case.tank.length, case.fluid_blocks[0].height)
    period, decay = fitted_wave(*history, expected)
    return dict(row, error=abs(period / expected - 1), nu_num=numerical_viscosity(decay, case.tank.length))


def derived_rows(row):
    """Rows of the problems measured from another problem's runs (wave_decay from free_mode)."""
    if row["problem"] == "free_mode":
        # a negative nu_num is a growing wave (noise feeding it): as wrong as its size says
        return [dict(row, problem="wave_decay", error=abs(row.get("nu_num", float("nan"))))]
    return []


GAUGE_PROBLEMS = ("free_mode", "surge_offres", "surge_t13")   # judged on a wave-gauge history
METRIC = {"hydrostatic": "|p_bottom / rho g h - 1|", "free_mode": "|T / T_linear - 1|",
          "surge_offres": "RMS gauge error / peak (against linear + second order)", "surge_t13": "RMS difference from linear / peak",
          "wave_decay": "|nu_num| (m^2/s)", "still_water": "|p_bottom / rho g h - 1| over 5-10 s",
          "still_water_long": "|p_bottom / rho g h - 1| over 5-30 s",
          "pitch_4deg": "max |P amplitude / linear - 1|", "pitch_8deg": "max |P amplitude / linear (twice 4 deg) - 1|",
          "free_mode_long": "|T / T_linear - 1| over 50 periods"}


def convergence_order(rows):
    """p in error ~ dx^p, a least-squares fit over the stable runs (nan below three)."""
    ok = [r for r in rows if r["status"] == "ok" and r["error"] > 0]
    if len(ok) < 3:
        return float("nan")
    slope = np.polyfit(np.log([r["dx"] for r in ok]), np.log([r["error"] for r in ok]), 1)[0]
    return float(slope)


def pareto_front(rows):
    """The runs no other run beats on both wall time and error, cheapest first."""
    front, best = [], float("inf")
    for r in sorted((r for r in rows if r["status"] == "ok" and np.isfinite(r["error"])),
                    key=lambda r: (r["wall_time_s"], r["error"])):
        if r["error"] < best:
            front.append(r)
            best = r["error"]
    return front


def plot(rows, problem, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for preset in sorted({r["preset"] for r in rows}):
        pr = sorted((r for r in rows if r["preset"] == preset and r["status"] == "ok"), key=lambda r: r["wall_time_s"])
        if not pr:
            continue
        ax.loglog([r["wall_time_s"] for r in pr], [max(r["error"], 1e-9) for r in pr], "o-", label=preset)
        for r in pr:
            ax.annotate(str(r["n_depth"]), (r["wall_time_s"], max(r["error"], 1e-9)), fontsize=7,
                        textcoords="offset points", xytext=(3, 3))
    front = pareto_front(rows)
    if front:
        ax.step([r["wall_time_s"] for r in front], [max(r["error"], 1e-9) for r in front], "k:", where="post",
                lw=0.8, label="Pareto front")
    ax.set_xlabel("wall time (s, excluding compilation)")
    ax.set_ylabel(METRIC.get(problem, "error"))
    ax.set_title(f"{problem}: error against run time (labels: particles across the depth)", fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_histories(rows, problem, out):
    """Gauge histories of each preset at the finest resolution run, with linear theory."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    pr = [r for r in rows if r["problem"] == problem and r["status"] == "ok"]
    if not pr:
        return
    n = max(r["n_depth"] for r in pr)
    case = PROBLEMS[problem](n)[0]
    gauge = case.probes[0]
    fig, ax = plt.subplots(figsize=(9, 3.6))
    t_ref = None
    for r in sorted((r for r in pr if r["n_depth"] == n), key=lambda r: r["preset"]):
        run = gauge_history(out, problem, r["preset"], n)
        if run is None:
            continue
        t_ref, eta = run
        ax.plot(t_ref, 1000 * eta, lw=0.9, label=f"{r['preset']} ({r['error']:.3g})")
    if t_ref is None:
        plt.close(fig)
        return
    ax.plot(t_ref, 1000 * wave_elevation(case, gauge.x, t_ref), "k--", lw=0.9, label="linear theory")
    ax.set_xlabel("t (s)")
    ax.set_ylabel(f"elevation at x = {gauge.x:.3g} m (mm)")
    ax.set_title(f"{problem}, {n} particles across the depth (legend: {METRIC[problem]})", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"{problem}_history.png"), dpi=110)
    plt.close(fig)


def summary(rows, out):
    """Markdown: per problem, a table of error and wall time per preset and resolution, the
    convergence order per preset, the Pareto front and, for the gauge problems, each
    preset's self-convergence."""
    lines = []
    for problem in [p for p in list(PROBLEMS) + ["wave_decay"] if any(r["problem"] == p for r in rows)]:
        pr = [r for r in rows if r["problem"] == problem]
        ns = sorted({r["n_depth"] for r in pr})
        presets = sorted({r["preset"] for r in pr})
        lines += [f"### {problem}: {METRIC.get(problem, 'error')}", "",
                  "| preset | " + " | ".join(f"n = {n}" for n in ns) + " | order p (error ~ dx^p) |",
                  "|---" * (len(ns) + 2) + "|"]
        for preset in presets:
            cells = []
            for n in ns:
                r = next((r for r in pr if r["preset"] == preset and r["n_depth"] == n), None)
                if r is None:
                    cells.append("")
                elif r["status"] != "ok":
                    cells.append("unstable")
                else:
                    value = r["nu_num"] if problem == "wave_decay" else r["error"]  # signed: < 0 grows
                    cells.append(f"{value:.3g} ({r['wall_time_s']:.0f} s)")
            order = convergence_order([r for r in pr if r["preset"] == preset])
            lines.append(f"| {preset} | " + " | ".join(cells) + f" | {order:.2f} |")
        front = pareto_front(pr)
        lines += ["", "Pareto front (cheapest first): " + ", ".join(
            f"{r['preset']} n = {r['n_depth']} ({r['error']:.3g} in {r['wall_time_s']:.0f} s)" for r in front), ""]
        if problem in GAUGE_PROBLEMS:
            conv = self_convergence(rows, problem, out)
            if conv:
                lines += ["Self-convergence (RMS difference from the same preset's finest run, over the linear peak):", ""]
                lines += [f"- {preset} (against n = {finest}): " + ", ".join(f"n = {n}: {d:.3g}" for n, d in diffs.items())
                          for preset, (finest, diffs) in conv.items()]
                lines.append("")
        lines += ensembles(pr, problem)
    return "\n".join(lines)


def ensembles(rows, problem):
    """Markdown lines: for the candidates run from several jittered starts (NAME~sK), the mean,
    the standard deviation and the range of the error (the signed period error for free_mode)
    at each resolution."""
    key = {"free_mode": "period_error", "wave_decay": "nu_num"}.get(problem, "error")
    groups = {}
    for r in rows:
        if "~s" in r["preset"] and r["status"] == "ok" and r.get(key) is not None:
            groups.setdefault((r["preset"].rsplit("~s", 1)[0], r["n_depth"]), []).append(r[key])
    if not groups:
        return []
    lines = [f"Ensembles ({key} over jittered starts): mean, standard deviation, range", "",
             "| candidate | n | starts | mean | std | min .. max |", "|---|---|---|---|---|---|"]
    for (name, n), v in sorted(groups.items()):
        v = np.array(v)
        lines.append(f"| {name} | {n} | {len(v)} | {v.mean():.3g} | {v.std(ddof=1) if len(v) > 1 else 0:.2g} | "
                     f"{v.min():.3g} .. {v.max():.3g} |")
    return lines + [""]


def load_rows(path):
    if os.path.exists(path):
        with open(path) as f:
            return json.load(f)["rows"]
    return []


def save(rows, out, plot_problems=None):
    """Write the JSON, CSV and markdown of all rows; redraw the plots of `plot_problems`
    (default: every problem in rows)."""
    keys = ["problem", "preset"]
    rows.sort(key=lambda r: (list(PROBLEMS).index(r["problem"]) if r["problem"] in PROBLEMS else 99,
                             r["preset"], r["n_depth"]))
    orders = {f"{pb}/{pr}": convergence_order([r for r in rows if r["problem"] == pb and r["preset"] == pr])
              for pb, pr in sorted({tuple(r[k] for k in keys) for r in rows})}
    with open(os.path.join(out, "accuracy.json"), "w") as f:
        json.dump({"rows": rows, "convergence_order": orders}, f, indent=1)
    fields = sorted({k for r in rows for k in r}, key=lambda k: list(rows[0]).index(k) if k in rows[0] else 99)
    with open(os.path.join(out, "accuracy.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(out, "accuracy.md"), "w") as f:
        f.write(summary(rows, out) + "\n")
    for problem in plot_problems or {r["problem"] for r in rows}:
        plot([r for r in rows if r["problem"] == problem], problem, os.path.join(out, f"{problem}.png"))
        if problem in GAUGE_PROBLEMS:
            plot_histories(rows, problem, out)
    return orders


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true")
    p.add_argument("--problems", nargs="*", default=list(PROBLEMS), choices=list(PROBLEMS))
    p.add_argument("--presets", nargs="*", default=["traditional", "improved", "delta"])
    p.add_argument("--label", action="append", default=[], metavar="NAME=PRESET,KEY=VALUE,...",
                   help="a named candidate: a preset with switches, shown under NAME")
    p.add_argument("--switch", action="append", default=[], metavar="PRESET,KEY=VALUE",
                   help="an extra curve: a preset with single-feature switches, e.g. improved,kgc=off")
    p.add_argument("--resolutions", type=int, nargs="*", help="particles across the depth (overrides the sweep)")
    p.add_argument("--seeds", type=int, default=0, metavar="K",
                   help="run every candidate from K starts, each fluid particle moved by up to --jitter dx "
                        "(numerics.position_jitter, seeds 1..K), shown as NAME~sK, with their spread in the table")
    p.add_argument("--jitter", type=float, default=1e-6, help="the starts' position_jitter, in dx (default 1e-6)")
    p.add_argument("--out", default="docs/bench")
    p.add_argument("--replot", action="store_true", help="only redo the tables and plots from OUT/accuracy.json")
    p.add_argument("--refit", action="store_true",
                   help="with --replot: fit the free-mode period and decay again from OUT/series")
    args = p.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    if args.replot:
        rows = [r for r in load_rows(os.path.join(args.out, "accuracy.json")) if r["problem"] in PROBLEMS]
        if args.refit:
            rows = [refit(r, args.out) for r in rows]
        save(rows + [d for r in rows for d in derived_rows(r)], args.out)
        return
    variants = [(preset, {}) for preset in args.presets]
    for spec in args.switch:
        preset, *kv = spec.split(",")
        variants.append((preset, {k: ts.settings.parse_value(v) for k, v in (x.split("=") for x in kv)}))
    names = {}
    for spec in args.label:
        name, rest = spec.split("=", 1)
        preset, *kv = rest.split(",")
        overrides = {k: ts.settings.parse_value(v) for k, v in (x.split("=") for x in kv)}
        variants.append((preset, overrides))
        names[variant_key(preset, overrides)] = name
    if args.seeds:
        # an undamped scheme is chaotic: a 1e-9 change moves its free-mode period by tenths of
        # a percent, so one run cannot tell two such candidates apart (benchmarks.md, fifth round)
        ensemble = []
        for preset, overrides in variants:
            key = variant_key(preset, overrides)
            for seed in range(1, args.seeds + 1):
                o = dict(overrides, position_jitter=args.jitter, jitter_seed=seed)
                names[variant_key(preset, o)] = f"{names.get(key, key)}~s{seed}"
                ensemble.append((preset, o))
        variants = ensemble
    sweep = QUICK if args.quick else FULL
    rows = load_rows(os.path.join(args.out, "accuracy.json"))
    for problem in args.problems:
        for preset, overrides in variants:
            for n in args.resolutions or sweep[problem]:
                key = variant_key(preset, overrides)
                r = run_one(problem, n, preset, overrides, os.path.join(args.out, "series"), names.get(key))
                new = [r] + derived_rows(r)
                rows = [o for o in rows if (o["problem"], o["preset"], o["n_depth"]) not in
                        {(x["problem"], x["preset"], x["n_depth"]) for x in new}] + new
                save(rows, args.out, plot_problems={x["problem"] for x in new})
                extra = f" nu_num={r['nu_num']:.3g}" if "nu_num" in r else ""
                print(f"{problem:13s} {r['preset']:28s} n={n:3d} N={r['particles']:6d} steps={r['steps']:6d} "
                      f"wall={r['wall_time_s']:7.1f}s compile={r['compile_time_s']:5.1f}s "
                      f"{r['particle_steps_per_s']:.3g} p-steps/s error={r['error']:.4g}{extra} {r['status'][:60]}",
                      flush=True)
    for k, v in save(rows, args.out).items():
        print(f"convergence order (error ~ dx^p) {k}: p = {v:.2f}")


if __name__ == "__main__":
    main()
