import numpy as np
import os
B = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "baffles_2026-12-24")
HERE = os.path.dirname(os.path.abspath(__file__))
def noise(f):
    d = np.load(f); t, p = d['pt'], d['p']
    dt = np.median(np.diff(t)); k = max(1, int(round(0.05 / dt)))
    sm = np.convolve(p, np.ones(k) / k, mode='same'); m = (t > 1) & (t < t[-1] - 0.1)
    return np.std((p - sm)[m]), p[m].max() - p[m].min()
def com(f, dx):
    d = np.load(f); t, c = d['t'], d['com']; last = t > t[-1] - 1.5 - 1e-9
    return c[last].mean() / dx, d['cmean'][-1], d['cp99'][-1], max(d['cp99']), float(d['wall'])
if __name__ == "__main__":
  print("| case | dx | edge_summation | centre of mass, last period (dx) | consistency mean / p99 at 10 s | worst p99 | left-wall noise (Pa) | left-wall range (Pa) | wall (s) |")
  print("|---|---|---|---|---|---|---|---|---|")
  for c in ("baffle_d30", "baffle_d40"):
      for dx in ("0.04", "0.02", "0.01"):
          for label, f in (("0 (plate hiding only)", f"{B}/{c}_{dx}_new.npz"), ("0.1", f"{B}/{c}_{dx}_relax.npz"),
                           ("0.005", os.path.join(HERE, f"{c}_{dx}_a0.005.npz"))):
              try:
                  n, r = noise(f); m = com(f, float(dx))
              except FileNotFoundError:
                  continue
              print(f"| {c} | {dx} | {label} | {m[0]:+.3f} | {100*m[1]:.2f}% / {100*m[2]:.1f}% | {100*m[3]:.1f}% | {n:.0f} | {r:.0f} | {m[4]:.0f} |")
