"""The a-sweep of features.edge_summation on baffle_d40 at dx = 0.02, 10 s (../baffles_2026-12-24/baffle_conv.py with EDGE_SUMMATION), with
the plate hiding alone (a = 0) and a = 0.1 from ../baffles_2026-12-24/."""
import os
import numpy as np
here = os.path.dirname(os.path.abspath(__file__)); old = os.path.join(here, "..", "baffles_2026-12-24")
from noise_table import noise, com
rows = [("0", os.path.join(old, "baffle_d40_0.02_new.npz"))]
rows += [(a, os.path.join(here, f"sweep_baffle_d40_0.02_a{a}.npz")) for a in ("0.002", "0.005", "0.01", "0.02", "0.05")]
rows += [("0.1", os.path.join(old, "baffle_d40_0.02_relax.npz"))]
print("| edge_summation | centre of mass, last period (dx) | consistency mean / p99 at 10 s | worst p99 | left-wall noise (Pa) | left-wall range (Pa) |")
print("|---|---|---|---|---|---|")
for a, f in rows:
    n, r = noise(f); m = com(f, 0.02)
    print(f"| {a} | {m[0]:+.3f} | {100*m[1]:.2f}% / {100*m[2]:.1f}% | {100*m[3]:.1f}% | {n:.0f} | {r:.0f} |")
