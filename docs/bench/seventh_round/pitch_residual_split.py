"""The pitch residual (p less its 2 rad/s fit, after 2 s) split at half the fill's first acoustic mode,
c / (4 depth), and the noise once the first sloshing mode's free oscillation is fitted too,
from the stored series, as tools/accuracy_bench.py now does:
    python docs/bench/seventh_round/pitch_residual_split.py docs/bench/seventh_round/*/series/pitch_*.npz"""
import sys, math, numpy as np
import taichi_slosh as ts
from taichi_slosh.solver.geometry import cfl_sound_speed
from taichi_slosh.theory import acoustic_frequency, natural_frequency, split_bands
for f in sys.argv[1:]:
    name = f.split('/')[-1]
    deg = 4 if "4deg" in name else 8
    case = ts.load_case(f"pitch_pressure_{deg}deg")
    c = cfl_sound_speed(case); depth = case.still_level
    om = 2 * math.pi / case.motion.pitch.period
    d = np.load(f); out = []
    for P, amp in (("P1", 327.0), ("P2", 323.0)):
        amp *= deg / 4
        t, p = d[P + "_t"], d[P + "_value"]; k = t >= 2.0
        A = np.column_stack([np.ones(k.sum()), np.sin(om * t[k]), np.cos(om * t[k])])
        co, *_ = np.linalg.lstsq(A, p[k], rcond=None); r = p[k] - A @ co
        lo, hi = split_bands(t[k], r, 0.5 * acoustic_frequency(depth, c))
        w1 = natural_frequency(case.tank.length, depth)
        B = np.column_stack([A] + [f(w1 * t[k]) * t[k] ** e for e in (0, 1) for f in (np.sin, np.cos)])
        cb, *_ = np.linalg.lstsq(B, p[k], rcond=None)
        out.append(f"{P} {np.std(r)/amp:.3f} = hydro {np.std(lo)/amp:.3f} + acoustic {np.std(hi)/amp:.3f}, noise {np.std(p[k] - B @ cb)/amp:.3f}")
    print(f"{name:32s} f_a {acoustic_frequency(depth, c):.1f} Hz | " + " | ".join(out))
