# the still tank's state at its largest speed after 10 s (trace_regions.py's npz): how many particles move,
# the mean velocity over a 10 x 6 grid of bins (1e-4 sqrt(g H), top row first), the fastest particles
# (x, y in dx; u, v in 1e-3 sqrt(g H)) and the mean speed around the fastest. usage: late_field.py NPZ
import sys
import numpy as np
d = np.load(sys.argv[1]); x, v, dx = d["x"], d["v"], float(d["dx"])
sp = np.linalg.norm(v, axis=1)
print(f"t {float(d['t']):.2f} s: {(sp > 1e-3).sum()} of {len(sp)} particles above 1e-3, {(sp > 2e-3).sum()} above 2e-3")
W, H = x[:, 0].max() + x[:, 0].min(), x[:, 1].max()
bx = np.clip((x[:, 0] / W * 10).astype(int), 0, 9); by = np.clip((x[:, 1] / H * 6).astype(int), 0, 5)
for j in range(5, -1, -1):
    print(" ".join(f"{np.mean(v[(bx == i) & (by == j), 0]) * 1e4:+5.0f},{np.mean(v[(bx == i) & (by == j), 1]) * 1e4:+5.0f}"
                   for i in range(10)))
k = np.argsort(-sp)[:10]
print(np.column_stack([x[k] / dx, v[k] * 1e3]).round(2))
r = np.linalg.norm(x - x[k[0]], axis=1) / dx
for rr in (1.5, 3, 6, 12):
    print(f"within {rr} dx of the fastest: mean speed {sp[r < rr].mean():.2e} over {(r < rr).sum()} particles")
