"""Two revisions, whole process, in turn (A B A B), on one registry case at its own dx:
python rev_ab.py REV_A CASE T_END ROUNDS (B = the working tree). Prints the process's wall and
CPU time, the run's own wall time and the steps taken, and the probes' largest difference."""
import json, os, resource, subprocess, sys, tempfile, time
import h5py
import numpy as np
ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
rev, case, t_end, rounds = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
tree_a = tempfile.mkdtemp(prefix="rev_ab_")
subprocess.run(["git", "-C", ROOT, "worktree", "add", "--detach", "-q", tree_a, rev], check=True)
runs, probes = {"A": [], "B": []}, {}
try:
    for tree in (tree_a, ROOT):   # a short run each first: both compile into the offline cache
        subprocess.run([sys.executable, "-m", "taichi_slosh", case, "--t-end", "0.01", "--quiet", "--no-paraview",
                        "--out", tempfile.mkdtemp(prefix="rev_ab_out_")], cwd=tree, check=True, capture_output=True,
                       env=dict(os.environ, PYTHONPATH=tree))
    for k in range(rounds):
        for label, tree in (("A", tree_a), ("B", ROOT)):
            out = tempfile.mkdtemp(prefix="rev_ab_out_")
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            t0 = time.perf_counter()
            subprocess.run([sys.executable, "-m", "taichi_slosh", case, "--t-end", t_end, "--quiet", "--no-paraview",
                            "--out", out], cwd=tree, check=True, capture_output=True,
                           env=dict(os.environ, PYTHONPATH=tree))
            wall = time.perf_counter() - t0
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
            with h5py.File(os.path.join(out, "results.h5"), "r") as f:
                stats = json.loads(f.attrs["stats"])
                probes[label] = {name: f["probes"][name]["value"][()] for name in f["probes"]} if "probes" in f else {}
            runs[label].append((wall, cpu, stats["wall_time_s"], stats["steps"]))
            print("round %d %s: process wall %.1f s, CPU/wall %.2f, run wall %.1f s, steps %d, particles %d" % (
                k + 1, label, wall, cpu / wall, stats["wall_time_s"], stats["steps"], stats["fluid_particles"]), flush=True)
finally:
    subprocess.run(["git", "-C", ROOT, "worktree", "remove", "--force", tree_a], check=False)
for i, what in ((0, "process wall"), (2, "run wall")):
    a, b = (float(np.median([r[i] for r in runs[l]])) for l in "AB")
    print("median %s A %.1f s, B %.1f s, B/A %.3f" % (what, a, b, b / a))
for name in probes["A"]:
    a, b = np.asarray(probes["A"][name]), np.asarray(probes["B"][name])
    if a.shape == b.shape:
        print("probe %s: largest |B - A| %.3g (range of A %.3g)" % (name, np.abs(b - a).max(), np.ptp(a)))
