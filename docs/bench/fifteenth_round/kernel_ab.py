"""The default at h = 1.4 dx (B) against h = 1.5 dx (A, the last default), whole process, in
turn (A B A B), on one registry case at its own dx: python kernel_ab.py CASE T_END ROUNDS.
Prints the process's wall and CPU time, the run's own wall time and the steps taken."""
import json, os, resource, subprocess, sys, tempfile, time
import h5py
import numpy as np
ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
case, t_end, rounds = sys.argv[1], sys.argv[2], int(sys.argv[3])
runs = {"A": [], "B": []}
for k in range(rounds):
    for label, extra in (("A", ["--set", "h_factor=1.5"]), ("B", [])):
        out = tempfile.mkdtemp(prefix="kernel_ab_")
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "taichi_slosh", case, "--t-end", t_end, "--quiet", "--no-paraview",
                        "--out", out] + extra, cwd=ROOT, check=True, capture_output=True)
        wall = time.perf_counter() - t0
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        with h5py.File(os.path.join(out, "results.h5"), "r") as f:
            stats = json.loads(f.attrs["stats"])
        steps, run_wall = stats["steps"], stats["wall_time_s"]
        runs[label].append((wall, cpu, steps))
        print("round %d %s: process wall %.1f s, CPU/wall %.2f, run wall %.1f s, steps %d, particles %d" % (
            k + 1, label, wall, cpu / wall, run_wall, steps, stats["fluid_particles"]), flush=True)
wa, wb = (float(np.median([w for w, _, _ in runs[l]])) for l in "AB")
print("median process wall A %.1f s, B %.1f s, B/A %.3f" % (wa, wb, wb / wa))
