"""Soak runs: the paper's long cases at their default resolutions with the default preset, to
40 s (`pitch` to 20 s), and what each kept; writes docs/reliability.md and a JSON beside it.
With --registry: every registry case to its own t_end instead.

    python tools/soak.py                      # the full soak: over an hour on 2 CPU cores
    python tools/soak.py --t-end 0.5 --out /tmp/soak.md   # a smoke run, labelled as such
    python tools/soak.py --registry --set numerics.cfl=0.4 --out /tmp/cfl.md
                                              # every registry case to its own t_end: what a
                                              # change to a default is checked on

Per case: particles lost (must be 0), the drift of the volume sum(m / rho) and of the centre
of mass, the density consistency |sum_j m_j W_ij / rho_i - 1| at the end, the extreme wall
pressures (pressure probes) and particle pressures, and the wall time.
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import os
import platform
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

import taichi_slosh as ts  # noqa: E402
from taichi_slosh.settings import DEFAULT_PRESET, PRESETS, apply_overrides, parse_value  # noqa: E402
from taichi_slosh.stability import Soak, soak  # noqa: E402

SOAK_CASES = {"surge": 40.0, "surge_t13": 40.0, "baffle_d40": 40.0, "pitch_pressure_8deg": 40.0, "pitch": 20.0}
PAGE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs", "reliability.md")


def soak_case(name: str, t_end, check_every: float, settings: dict, preset: str = DEFAULT_PRESET) -> Soak:
    """The registered case at its own dx with `preset` and `settings`, no snapshots, to
    t_end (None: the case's own)."""
    settings = {"numerics.snapshot_interval": 0.0, **settings}
    if t_end is not None:
        settings["numerics.t_end"] = t_end
    case = apply_overrides(ts.load_case(name), preset=preset, settings=settings)
    t_end = case.numerics.t_end
    last = [time.perf_counter()]

    def progress(sim):
        if time.perf_counter() - last[0] > 60:
            last[0] = time.perf_counter()
            print(f"  {name}: t = {sim.t:.2f} / {t_end:g} s, {sim.wall_time:.0f} s", flush=True)
    return soak(case, check_every=min(check_every, t_end), progress=progress)


def git(*args) -> str:
    try:
        return subprocess.run(["git", *args], capture_output=True, text=True,
                              cwd=os.path.dirname(os.path.abspath(__file__))).stdout.strip()
    except OSError:
        return ""


def git_commit() -> str:
    dirty = " with uncommitted changes" if git("status", "--porcelain", "--untracked-files=no") else ""
    return (git("rev-parse", "--short", "HEAD") or "?") + dirty


def pressure_text(s: Soak) -> str:
    probes = ", ".join(f"{k} {lo:.0f}..{hi:.0f}" for k, (lo, hi) in s.pressure_probes.items())
    return probes or "-"


def page(soaks: list[Soak], args, smoke: bool) -> str:
    head = ("Every registry case to its own t_end" if args.registry else
            "Smoke run (NOT the soak)" if smoke else "Soak runs")
    lines = [f"# Reliability: {head.lower()}", "",
             "Written by `tools/soak.py`; every number below comes from the run it names.", "",
             f"- command: `python tools/soak.py{' --registry' if args.registry else ''}"
             f"{' --t-end ' + format(args.t_end, 'g') if args.t_end else ''}"
             f"{' --preset ' + args.preset if args.preset != DEFAULT_PRESET else ''}"
             f"{''.join(' --set ' + a for a in args.set)}"
             f"{' --cases ' + ' '.join(args.cases) if args.cases != default_cases(args) else ''}`",
             f"- commit {args.commit}, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, "
             f"{platform.machine()} with {os.cpu_count()} CPU cores, preset `{args.preset}`, "
             "each case at the dx of its case file", ""]
    if smoke:
        lines += [f"**This is a smoke run to t_end = {args.t_end:g} s, not the 40 s soak**: it shows that the tool "
                  "works, not that long runs keep their particles. Run `python tools/soak.py` for the soak.", ""]
    lines += ["| case | t_end (s) | reached (s) | particles | lost | volume drift | centre of mass drift x, y (mm) "
              "| density consistency mean / p99 (signed mean) | wall pressure probes min..max (Pa) | particle pressure min..max (Pa) "
              "| steps | wall time (s) |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for s in soaks:
        c = s.consistency or {}
        consistency = (f"{c['mean']:.2%} / {c['p99']:.2%} ({c['signed_mean']:+.2%})" if c.get("particles")
                       else "-")
        lines.append(f"| {s.case} | {s.t_end:g} | {s.reached:.4g} | {s.particles} | {s.particles_lost} "
                     f"| {s.volume_drift:+.2e} | {1000 * s.centre_drift[0]:+.2f}, {1000 * s.centre_drift[1]:+.2f} "
                     f"| {consistency} | {pressure_text(s)} | {s.particle_pressure[0]:.0f}..{s.particle_pressure[1]:.0f} "
                     f"| {s.steps} | {s.wall_time:.0f} |")
    failed = [s for s in soaks if s.particles_lost or s.status != "finished"]
    lines += ["", "Lost: particles outside the tank or with a non-finite state at the end (a run that "
              "turned unstable counts all). Volume: sum(m / rho) against its start. Density consistency: "
              "`Simulation.density_consistency()` at the end, over particles with a complete support "
              "(signed mean below 0: the particles stand farther apart than their densities say). "
              "Particle pressures: extremes over checks every "
              f"{min([args.check_every] + [s.t_end for s in soaks]):g} s.", ""]
    lines.append("All cases kept every particle." if not failed else
                 "Runs that lost particles or stopped: " + "; ".join(f"{s.case}: {s.status}" for s in failed))
    return "\n".join(lines) + "\n"


def default_cases(args) -> list[str]:
    return [name for name, _ in ts.list_cases()] if args.registry else list(SOAK_CASES)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--registry", action="store_true",
                   help="every registry case (or --cases) to its own t_end, instead of the soak's long runs")
    p.add_argument("--t-end", type=float, help="end time for every case (a smoke run); default: the soak's")
    p.add_argument("--cases", nargs="+", help=f"default: {', '.join(SOAK_CASES)}, or every registry case")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="a setting for every case")
    p.add_argument("--preset", choices=tuple(PRESETS), default=DEFAULT_PRESET, help="solver preset of every case")
    p.add_argument("--check-every", type=float, default=0.5, help="s between particle checks")
    p.add_argument("--out", help="the page to write (a .json lands beside it); default docs/reliability.md, "
                   "which --registry never overwrites unless named")
    args = p.parse_args(argv)
    args.cases = args.cases or default_cases(args)
    unknown = [c for c in args.cases if c not in default_cases(args)]
    if unknown:
        p.error(f"--cases: unknown {', '.join(unknown)}")
    if args.registry and args.out is None:
        p.error("--registry needs --out (the soak's page is docs/reliability.md)")
    args.out = args.out or PAGE
    if any("=" not in a for a in args.set):
        p.error("--set: expected KEY=VALUE")
    settings = {k.strip(): parse_value(v) for k, v in (a.split("=", 1) for a in args.set)}
    smoke = not args.registry and args.t_end is not None and any(args.t_end < SOAK_CASES[c] for c in args.cases)
    # before the first page: the page itself is tracked, and writing it made every later case's
    # page read 'with uncommitted changes'
    args.commit = git_commit()
    soaks = []
    for name in args.cases:
        t_end = args.t_end or (None if args.registry else SOAK_CASES[name])
        print(f"{name}: to {'its own t_end' if t_end is None else format(t_end, 'g') + ' s'}", flush=True)
        soaks.append(soak_case(name, t_end, args.check_every, settings, args.preset))
        s = soaks[-1]
        print(f"  {s.status}, {s.particles_lost} of {s.particles} lost, volume {s.volume_drift:+.2e}, "
              f"{s.wall_time:.0f} s", flush=True)
        write(args.out, soaks, args, smoke)   # after each case: a long soak keeps what it did
    return 1 if any(s.particles_lost or s.status != "finished" for s in soaks) else 0


def write(path: str, soaks: list[Soak], args, smoke: bool) -> None:
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        f.write(page(soaks, args, smoke))
    with open(os.path.splitext(path)[0] + ".json", "w") as f:
        json.dump({"smoke": smoke, "runs": [dataclasses.asdict(s) for s in soaks]}, f, indent=1, default=float)


if __name__ == "__main__":
    sys.exit(main())
