"""The off-resonance surge split by amplitude: eta(a) = a eta1 + a^2 eta2 + O(a^3), so
4 eta(a/2) - eta(a) = a eta1 + O(a^3) is the run's linear part, to compare with linear theory,
and eta(a) - 2 eta(a/2) = a^2 eta2 / 2 its second-order part. Reads offres.py's npz files
(20 and 10 mm) from DIR. usage: amplitude_split.py DIR N [N ...]"""
import math, os, sys
sys.path.insert(0, os.environ.get("TREE", "/work/main"))
import numpy as np
from taichi_slosh.settings import Case, FluidBlock, Harmonic, Motion, Numerics, Tank
from taichi_slosh.theory import natural_frequency, wave_elevation

folder, ns = sys.argv[1], [int(a) for a in sys.argv[2:]]
h, L = 0.6, 1.73
T = 2 * math.pi / (0.7 * natural_frequency(L, h))
xs = [0.05, 0.1, 0.2, 0.4, L / 2 - 0.2]
case = Case(name="offres", tank=Tank(L, 1.15), fluid_blocks=[FluidBlock(height=h)],
            motion=Motion(surge=Harmonic(0.02, T, math.pi / 2)), numerics=Numerics(dx=h / 20, t_end=2 * T))
t = np.arange(0.0, 2 * T, 0.01)
second = {}
print("gauge x | n | rms/peak at 20 mm | at 10 mm | linear part 4 eta(10) - eta(20) | second-order part / peak(20 mm)")
for i, x in enumerate(xs):
    ref = wave_elevation(case, x, t)
    peak = np.abs(ref).max()
    for n in ns:
        runs = {}
        for a in (20, 10):
            d = np.load(os.path.join(folder, f"offres_consistent_{n}_{a}_.npz"))
            runs[a] = np.interp(t, d[f"t{i}"], d[f"e{i}"])
        e20 = np.sqrt(np.mean((runs[20] - ref) ** 2)) / peak
        e10 = np.sqrt(np.mean((runs[10] - ref / 2) ** 2)) / (peak / 2)
        linear = 4 * runs[10] - runs[20]
        el = np.sqrt(np.mean((linear - ref) ** 2)) / peak
        second[(x, n)] = runs[20] - 2 * runs[10]
        s = np.sqrt(np.mean(second[(x, n)] ** 2)) / peak
        print(f"{x:.3f} | {n} | {e20:.4f} | {e10:.4f} | {el:.4f} | {s:.4f}")
print("\nthe second-order part against the finest n's, RMS / peak(20 mm)")
for i, x in enumerate(xs):
    peak = np.abs(wave_elevation(case, x, t)).max()
    print(f"{x:.3f}: " + ", ".join(f"n={n}: {np.sqrt(np.mean((second[(x, n)] - second[(x, ns[-1])]) ** 2)) / peak:.4f}" for n in ns[:-1]))
