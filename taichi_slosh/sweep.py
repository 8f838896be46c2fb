"""python -m taichi_slosh sweep CASE --vary KEY=SPEC [--vary ...]: a parameter sweep on Dask.

Every point of the grid (the product of the --vary axes) runs as its own case, in its own
process (`python -m taichi_slosh CASE --out POINT --set KEY=VALUE ...`, Taichi initialises
once per process), on a Dask distributed cluster: a local one by default, or the scheduler
at --scheduler. Each point writes OUT/point_NNN_<name=value>/; the sweep then writes
OUT/summary.csv, OUT/summary.h5 and OUT/response.png.

A point is done when its results.h5 says "finished" and its point.json holds the same
command: a sweep run again (after Ctrl-C, a crash, a lost worker) runs only the others.

A SPEC is a range START:STOP:COUNT (COUNT evenly spaced values, both ends included) or a
comma list A,B,C of numbers or words.
"""
from __future__ import annotations

import argparse
import csv
import itertools
import json
import math
import os
import subprocess
import sys
import time

import numpy as np

from .settings import PRESETS, CaseError, parse_value

EXIT_POINTS_FAILED = 1  # the sweep ran, but some points did not finish
EXIT_BAD_INPUT = 2
POINT_FILE = "point.json"


# ---------------------------------------------------------------------------------------
# the grid

def parse_axis(text: str) -> tuple[str, list]:
    """'KEY=START:STOP:COUNT' or 'KEY=A,B,C' -> (KEY, values)."""
    if "=" not in text:
        raise CaseError(f"--vary {text}: expected KEY=START:STOP:COUNT or KEY=A,B,C")
    key, spec = (s.strip() for s in text.split("=", 1))
    if not key or not spec:
        raise CaseError(f"--vary {text}: expected KEY=START:STOP:COUNT or KEY=A,B,C")
    if ":" in spec:
        parts = spec.split(":")
        try:
            start, stop, count = float(parts[0]), float(parts[1]), int(parts[2])
            assert len(parts) == 3
        except (ValueError, IndexError, AssertionError):
            raise CaseError(f"--vary {key}: range {spec!r} is not START:STOP:COUNT (numbers, COUNT a whole number)")
        if not (math.isfinite(start) and math.isfinite(stop)) or count < 1 or (count == 1 and start != stop):
            raise CaseError(f"--vary {key}: range {spec!r} needs finite ends and COUNT >= 2 (1 only if START = STOP)")
        # rounded so that 1.1:2.0:10 gives 1.2, not 1.2000000000000002, in names and --set
        values = [round(float(v), 12) for v in np.linspace(start, stop, count)]
    else:
        values = [parse_value(v) for v in spec.split(",")]
        if any(v == "" for v in values):
            raise CaseError(f"--vary {key}: empty value in list {spec!r}")
    if len(set(map(str, values))) != len(values):
        raise CaseError(f"--vary {key}: repeated values in {spec!r}")
    return key, values


def grid(axes: list[tuple[str, list]]) -> list[dict]:
    """Every combination of the axes' values, the last axis varying fastest."""
    keys = [k for k, _ in axes]
    return [dict(zip(keys, combo)) for combo in itertools.product(*(v for _, v in axes))]


def _text(value) -> str:
    """A value as --set reads it back."""
    if isinstance(value, bool):
        return "on" if value else "off"
    return repr(value) if isinstance(value, float) else str(value)


def point_name(index: int, values: dict) -> str:
    """point_003_period=1.4: the index keeps the order, the values say what it is."""
    tags = [f"{k.rsplit('.', 1)[-1]}={_text(v)}" for k, v in values.items()]
    safe = "_".join(tags).replace("/", "-").replace(" ", "")
    return f"point_{index:03d}_{safe}"


def point_args(args, values: dict) -> list[str]:
    """The run command's options for one point, less --out (the same for every worker)."""
    out = []
    for flag, v in (("--dx", args.dx), ("--t-end", args.t_end), ("--preset", args.preset)):
        if v is not None:
            out += [flag, _text(v)]
    for item in args.set:
        out += ["--set", item]
    for k, v in values.items():
        out += ["--set", f"{k}={_text(v)}"]
    return out


def check_points(case_arg: str, axes, args, points) -> None:
    """Build and validate every point's case as its run will, before anything starts:
    a bad key or a value out of range is a CaseError naming it."""
    from .cli import build_case, run_parser
    keys = [k for k, _ in axes]
    if len(set(keys)) != len(keys):
        raise CaseError(f"--vary {next(k for k in keys if keys.count(k) > 1)}: given twice")
    # a fixed option would silently win over (or lose to) the axis: refuse both at once
    fixed = {"numerics.dx": args.dx, "numerics.t_end": args.t_end, "features.preset": args.preset}
    fixed.update({item.split("=", 1)[0].strip(): True for item in args.set})
    for k in keys:
        if fixed.get(k) is not None or fixed.get(k.rsplit(".", 1)[-1]) is not None:
            raise CaseError(f"--vary {k}: also fixed by an option (--dx, --t-end, --preset or --set)")
    for values in points:
        try:
            build_case(run_parser().parse_args([case_arg, *point_args(args, values)]))
        except CaseError as err:
            where = ", ".join(f"{k}={_text(v)}" for k, v in values.items())
            raise CaseError(f"--vary {where}: {err}") from None


# ---------------------------------------------------------------------------------------
# one point (runs on a Dask worker)

def run_point(case_arg: str, options: list[str], out_dir: str, threads: int | None = None) -> dict:
    """Run one point as its own process; return its exit code and wall time. Its output
    (progress and summary) goes to out_dir/run.log, and the record to out_dir/point.json."""
    os.makedirs(out_dir, exist_ok=True)
    env = dict(os.environ)
    # the worker's own import path, so that a source checkout runs the same code
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    if threads:
        env["TI_CPU_MAX_NUM_THREADS"] = str(threads)  # points side by side share the cores
    # a point runs only when it is not done: what its folder holds is a killed or older run
    command = [sys.executable, "-m", "taichi_slosh", case_arg, "--out", out_dir, "--overwrite", *options]
    started = time.perf_counter()
    with open(os.path.join(out_dir, "run.log"), "w") as log:
        code = subprocess.call(command, stdout=log, stderr=subprocess.STDOUT, env=env)
    record = dict(case=case_arg, options=options, returncode=code,
                  wall_time_s=time.perf_counter() - started, host=os.uname().nodename)
    with open(os.path.join(out_dir, POINT_FILE), "w") as f:
        json.dump(record, f, indent=1)
    return record


def point_status(out_dir: str) -> str:
    """results.h5's status ("finished", "running", "unstable: ...") or "missing"."""
    path = os.path.join(out_dir, "results.h5")
    if not os.path.isfile(path):
        return "missing"
    from .output.results import open_results
    try:
        with open_results(path) as f:   # SWMR: a running or killed point reads too
            return str(f.attrs.get("status", "missing"))
    except OSError:  # a run killed before its first flush
        return "missing"


def point_done(out_dir: str, case_arg: str, options: list[str]) -> bool:
    """Finished, and by the same command (a changed --t-end or --dx re-runs it)."""
    try:
        with open(os.path.join(out_dir, POINT_FILE)) as f:
            record = json.load(f)
    except (OSError, ValueError):
        return False
    return (record.get("case") == case_arg and record.get("options") == options
            and point_status(out_dir) == "finished")


# ---------------------------------------------------------------------------------------
# the cluster

def run_on_dask(jobs: list[tuple], scheduler: str | None, workers: int, say) -> None:
    """Run run_point(*job) for every job on a Dask cluster, reporting each as it ends."""
    from dask.distributed import Client, LocalCluster, as_completed
    cluster = None
    if scheduler is None:
        # processes, one thread each: every point is a subprocess anyway, and a worker
        # that dies takes only its own point with it
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
    try:
        client = Client(scheduler or cluster, timeout="20s")
    except OSError as err:
        if cluster is not None:
            cluster.close()
        raise CaseError(f"--scheduler {scheduler}: cannot connect ({err})") from None
    try:
        threads = max(1, (os.cpu_count() or 1) // workers) if cluster is not None else None
        futures = {client.submit(run_point, *job, threads, pure=False, key=f"point-{os.path.basename(job[2])}"): job
                   for job in jobs}
        for n, future in enumerate(as_completed(futures), 1):
            job = futures[future]
            name = os.path.basename(job[2])
            try:
                record = future.result()
                say(f"  [{n}/{len(jobs)}] {name}: {point_status(job[2])}, {record['wall_time_s']:.1f} s")
            except Exception as err:  # a lost worker: the point stays unfinished, the others go on
                say(f"  [{n}/{len(jobs)}] {name}: failed on the cluster ({type(err).__name__}: {err})")
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


# ---------------------------------------------------------------------------------------
# the summary

def point_row(out_dir: str) -> dict:
    """Status, wall time and per-probe peak / RMS of one point's results."""
    row = {"status": point_status(out_dir), "wall_time_s": math.nan}
    try:
        with open(os.path.join(out_dir, POINT_FILE)) as f:
            row["wall_time_s"] = float(json.load(f)["wall_time_s"])
    except (OSError, ValueError, KeyError):
        pass
    if row["status"] == "missing":
        return row
    from .output.results import open_results
    with open_results(os.path.join(out_dir, "results.h5")) as f:
        for name, grp in f["probes"].items():
            v = grp["value"][:]
            v = v[np.isfinite(v)]
            kind = grp.attrs["kind"]
            if kind == "wave_gauge":   # elevation above the still level
                row[f"{name}_peak_m"] = float(np.abs(v).max()) if len(v) else math.nan
                row[f"{name}_rms_m"] = float(np.sqrt(np.mean(v**2))) if len(v) else math.nan
            elif kind == "pressure":
                row[f"{name}_peak_Pa"] = float(v.max()) if len(v) else math.nan
    return row


def summary_rows(points, dirs) -> list[dict]:
    rows = []
    for i, (values, d) in enumerate(zip(points, dirs)):
        row = {"point": i, "folder": os.path.basename(d)}
        row.update(values)
        row.update(point_row(d))
        rows.append(row)
    return rows


def _columns(rows) -> list[str]:
    cols = []
    for row in rows:
        cols += [c for c in row if c not in cols]
    return cols


def write_summary(rows, out: str, case_arg: str, axes) -> tuple[str, str]:
    """OUT/summary.csv and OUT/summary.h5 (/summary/<column>, one value per point)."""
    import h5py
    cols = _columns(rows)
    csv_path, h5_path = os.path.join(out, "summary.csv"), os.path.join(out, "summary.h5")
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, restval="")
        w.writeheader()
        for row in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in row.items()})
    with h5py.File(h5_path, "w") as f:
        f.attrs["case"] = case_arg
        f.attrs["axes"] = json.dumps([[k, v] for k, v in axes])
        g = f.create_group("summary")
        for c in cols:
            data = [row.get(c, math.nan) for row in rows]
            if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in data):
                g[c] = np.asarray(data, float if any(isinstance(v, float) for v in data) else np.int64)
            else:
                g[c] = np.asarray([str(v) for v in data], dtype=h5py.string_dtype())
    return csv_path, h5_path


# ---------------------------------------------------------------------------------------
# the command

def sweep_parser() -> argparse.ArgumentParser:
    from .cli import _positive_float
    p = argparse.ArgumentParser(prog="python -m taichi_slosh sweep",
                                description="Run a case over a grid of settings on Dask, one process per point.")
    p.add_argument("case", help="registered case name or path to a .toml case file")
    p.add_argument("--vary", action="append", required=True, metavar="KEY=SPEC",
                   help="a setting and its values: START:STOP:COUNT or A,B,C, e.g. motion.surge.period=1.1:2.0:10 "
                        "(repeatable: the grid is the product)")
    p.add_argument("--out", help="sweep folder (default: out/sweep_CASE)")
    p.add_argument("--dx", type=_positive_float("--dx"), help="particle spacing of every point, m")
    p.add_argument("--t-end", type=_positive_float("--t-end"), help="end time of every point, s")
    p.add_argument("--preset", choices=tuple(PRESETS), help="solver preset of every point")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="a setting fixed for every point (repeatable)")
    where = p.add_mutually_exclusive_group()
    # default None, not 2: argparse would not see an explicit --workers 2 beside --scheduler
    where.add_argument("--workers", type=int, help="local cluster: worker processes (default 2)")
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="a running Dask scheduler, e.g. tcp://10.0.0.5:8786 (its workers need taichi_slosh "
                            "and this sweep folder at the same path)")
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    return p


def sweep_main(argv) -> int:
    args = sweep_parser().parse_args(argv)
    say = (lambda *a: None) if args.quiet else (lambda *a: print(*a, flush=True))
    # a case file is given to the workers by its absolute path
    case_arg = os.path.abspath(args.case) if os.path.isfile(args.case) else args.case
    args.workers = 2 if args.workers is None else args.workers
    try:
        if args.workers < 1:
            raise CaseError(f"--workers: must be >= 1, got {args.workers}")
        axes = [parse_axis(text) for text in args.vary]
        points = grid(axes)
        check_points(case_arg, axes, args, points)
    except CaseError as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    from .registry import load_case
    case = load_case(case_arg)
    out = os.path.abspath(args.out or os.path.join("out", f"sweep_{case.name}"))
    os.makedirs(out, exist_ok=True)
    dirs = [os.path.join(out, point_name(i, values)) for i, values in enumerate(points)]
    options = [point_args(args, values) for values in points]
    jobs = [(case_arg, opts, d) for opts, d in zip(options, dirs) if not point_done(d, case_arg, opts)]
    say(f"sweep {case.name}: {len(points)} points, {len(points) - len(jobs)} done, {len(jobs)} to run"
        + (f" on {args.scheduler}" if args.scheduler else f" on {args.workers} local workers"))
    started = time.perf_counter()
    if jobs:
        try:
            run_on_dask(jobs, args.scheduler, args.workers, say)
        except KeyboardInterrupt:
            print("interrupted: finished points are kept; run the same command again for the rest",
                  file=sys.stderr)
            return 130
        except CaseError as err:
            print(f"error: {err}", file=sys.stderr)
            return EXIT_BAD_INPUT
    wall = time.perf_counter() - started
    rows = summary_rows(points, dirs)
    csv_path, h5_path = write_summary(rows, out, case_arg, axes)
    from .output.response import response_curves
    figure = response_curves(rows, case, axes, os.path.join(out, "response.png"))
    unfinished = [r["folder"] for r in rows if r["status"] != "finished"]
    say(f"done: {len(jobs)} points run in {wall:.1f} s; wrote {csv_path}, {h5_path}"
        + (f", {figure}" if figure else ""))
    if unfinished:
        print(f"warning: {len(unfinished)} points did not finish: {', '.join(unfinished)} "
              f"(see their run.log; run the same command again to retry them)", file=sys.stderr)
        return EXIT_POINTS_FAILED
    return 0
