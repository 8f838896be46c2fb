"""The off-resonance surge against linear theory and against linear + second-order theory
(theory.surge_elevation_second_order), at every gauge of offres.py, from its npz files in DIR
(20 and 10 mm). usage: second_order.py DIR N [N ...]"""
import math, os, sys
sys.path.insert(0, os.environ.get("TREE", "/work/main"))
import numpy as np
from taichi_slosh.theory import natural_frequency, surge_elevation, surge_elevation_second_order

folder, ns = sys.argv[1], [int(a) for a in sys.argv[2:]]
h, L = 0.6, 1.73
T = 2 * math.pi / (0.7 * natural_frequency(L, h))
xs = [0.05, 0.1, 0.2, 0.4, L / 2 - 0.2]
print("A (mm) | gauge x (m) | second-order part RMS / peak | RMS error / peak against linear, n = " + " / ".join(map(str, ns))
      + " | against linear + second order | order p over n (second order)")
for amp in (20, 10):
    for i, x in enumerate(xs):
        against = {"linear": [], "second": []}
        for n in ns:
            d = np.load(os.path.join(folder, f"offres_consistent_{n}_{amp}_.npz"))
            t, eta = d[f"t{i}"], d[f"e{i}"]
            lin = surge_elevation(L, h, amp / 1000, T, math.pi / 2, x, t)
            second = surge_elevation_second_order(L, h, amp / 1000, T, math.pi / 2, x, t)
            peak = np.abs(lin).max()
            against["linear"].append(np.sqrt(np.mean((eta - lin) ** 2)) / peak)
            against["second"].append(np.sqrt(np.mean((eta - lin - second) ** 2)) / peak)
        p = np.polyfit(np.log(1.0 / np.array(ns)), np.log(against["second"]), 1)[0]
        print(f"{amp} | {x:.3f} | {np.sqrt(np.mean(second ** 2)) / peak:.4f} | "
              + " / ".join(f"{e:.4f}" for e in against["linear"]) + " | "
              + " / ".join(f"{e:.4f}" for e in against["second"]) + f" | {p:.2f}")
