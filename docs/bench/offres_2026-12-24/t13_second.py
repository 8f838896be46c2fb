import sys, math, glob
sys.path.insert(0, "/work/main")
import numpy as np
from taichi_slosh.theory import surge_elevation, surge_elevation_second_order
for f in sorted(glob.glob(sys.argv[1] + "/*.npz")):   # usage: t13_second.py DIR (accuracy_bench series of surge_t13)
    d = np.load(f); t, e = d["gauge_t"], d["gauge_value"]
    lin = surge_elevation(1.73, 0.6, 0.032, 1.3, math.pi / 2, 0.05, t)
    sec = surge_elevation_second_order(1.73, 0.6, 0.032, 1.3, math.pi / 2, 0.05, t)
    peak = abs(lin).max()
    for a, b in ((0, 3), (3, 6), (6, 10), (0, 10)):
        m = (t >= a) & (t < b)
        print(f.split("/")[-1], f"{a}-{b} s: linear {np.sqrt(np.mean((e[m]-lin[m])**2))/peak:.4f}, + second {np.sqrt(np.mean((e[m]-lin[m]-sec[m])**2))/peak:.4f}, second part {np.sqrt(np.mean(sec[m]**2))/peak:.4f}, peak {peak*1000:.0f} mm")
