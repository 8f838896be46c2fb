"""Horizontal stiffness of a fluid row sliding over the rest of a still lattice (numpy, L = I):
K = d F_x / d delta at delta = 0 for the row at height `row` sliding as a whole, every other row
fixed, F the standard pressure pair -m_j (p_i + p_j) / rho^2 grad W, in a fill H = 40 dx deep. Printed:
kappa = K / (g (H / dx) / dx), so that K = kappa (H / dx) g / dx. K < 0: restoring; K > 0: the row
slides off, growing as exp(sqrt(K) t). Walls: ghost rows at -(k + 1/2) dx carrying the hydrostatic pressure."""
import numpy as np
def kernel(kind, h):
    if kind == "wendland":
        s = 7 / (4 * np.pi * h**3)
        return lambda r: s * np.where(r / h < 2, -5 * (r / h) * (1 - r / h / 2) ** 3, 0.0)
    s = 10 / (7 * np.pi * h**3)
    def d(r):
        q = r / h
        return s * np.where(q < 1, -3 * q + 2.25 * q * q, np.where(q < 2, -0.75 * (2 - q) ** 2, 0.0))
    return d
def force_x(dW, rowy, delta, ys, pressure, columns=12):
    f = 0.0
    for y in ys:
        if abs(y - rowy) < 1e-9:
            continue
        x = np.arange(-columns, columns + 1, dtype=float)
        dxv, dyv = delta - x, rowy - y
        r = np.hypot(dxv, dyv)
        f += np.sum(-(pressure(rowy) + pressure(y)) * dW(r) * dxv / r)
    return f
H = 40.0   # depth in dx
p = lambda y: (H - y)   # rho g (H - y), rho g = 1
for kind, hf in (("wendland", 1.5), ("cubic", 1.3), ("wendland", 1.3), ("wendland", 1.7), ("cubic", 1.5)):
    dW = kernel(kind, hf)
    fluid = [k + 0.5 for k in range(40)]
    walls = [-(k + 0.5) for k in range(4)]
    out = []
    for row in (0.5, 1.5, 2.5, 20.5):
        e = 1e-4
        K = (force_x(dW, row, e, fluid + walls, p) - force_x(dW, row, -e, fluid + walls, p)) / (2 * e)
        out.append("row %.1f: %+.4f" % (row, K / H))
    print(kind, hf, " | ".join(out))

print("# staggered rows (every other row shifted by dx/2), and hexagonal at the same density (a = 1.0746 dx)")
def force_x2(dW, row_index, delta, rows, pressure, columns=14):
    f = 0.0
    ri_y, ri_off, a = rows[row_index]
    for k, (y, off, a2) in enumerate(rows):
        if k == row_index:
            continue
        x = np.arange(-columns, columns + 1, dtype=float) * a2 + off
        dxv, dyv = ri_off + delta - x, ri_y - y
        r = np.hypot(dxv, dyv)
        f += np.sum(-(pressure(ri_y) + pressure(y)) * dW(r) * dxv / r)
    return f
for kind, hf in (("wendland", 1.5), ("cubic", 1.3)):
    dW = kernel(kind, hf)
    for name, dy, a in (("square", 1.0, 1.0), ("staggered", 1.0, 1.0), ("hexagonal", 1.0746 * np.sqrt(3) / 2, 1.0746)):
        rows = [(-(k + 0.5) * dy, (0.5 * a * (k % 2) if name != "square" else 0.0), a) for k in range(5)][::-1]
        rows += [((k + 0.5) * dy, (0.5 * a * ((k + 1) % 2) if name != "square" else 0.0), a) for k in range(int(H / dy))]
        out = []
        for target in (0, 1, 2):
            idx = 5 + target
            e = 1e-4
            K = (force_x2(dW, idx, e, rows, p) - force_x2(dW, idx, -e, rows, p)) / (2 * e)
            out.append("row %d: %+.4f" % (target, K / H))
        print(kind, hf, name, " | ".join(out))

print("# row 0 (the bottom row) against h / dx, the square lattice")
fluid = [k + 0.5 for k in range(40)]; walls = [-(k + 0.5) for k in range(4)]
for kind in ("wendland", "cubic"):
    row = []
    for hf in np.arange(1.2, 2.05, 0.1):
        dW = kernel(kind, hf); e = 1e-4
        K = (force_x(dW, 0.5, e, fluid + walls, p, columns=14) - force_x(dW, 0.5, -e, fluid + walls, p, columns=14)) / (2 * e)
        row.append("%.1f:%+.4f" % (hf, K / H))
    print(kind, " ".join(row))

print("# finer, Wendland, row 0")
row = []
for hf in np.arange(1.30, 1.56, 0.02):
    dW = kernel("wendland", hf); e = 1e-4
    K = (force_x(dW, 0.5, e, fluid + walls, p, columns=14) - force_x(dW, 0.5, -e, fluid + walls, p, columns=14)) / (2 * e)
    row.append("%.2f:%+.4f" % (hf, K / H))
print("wendland", " ".join(row))
