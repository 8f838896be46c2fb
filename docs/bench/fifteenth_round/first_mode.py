"""The first mode's swing (0.88 Hz) in P1 / P2's residual after the steady fit, from the saved
4-degree series, against what linear theory from rest puts there (theory.pitch_start_pressure):
python first_mode.py SERIES.npz ..."""
import math, os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))
from taichi_slosh.theory import natural_frequency, pitch_start_pressure
L, depth, W = 0.92, 0.465, 2.0
w1 = natural_frequency(L, depth)
for path in sys.argv[1:]:
    d = np.load(path)
    out = []
    for name, y in (("P1", 0.06), ("P2", 0.17)):
        t, p = d[name + "_t"], d[name + "_value"]
        m = t >= 2.0
        A = np.column_stack([np.ones(m.sum()), np.sin(W * t[m]), np.cos(W * t[m])])
        c, *_ = np.linalg.lstsq(A, p[m], rcond=None)
        M = np.column_stack([np.sin(w1 * t[m]), np.cos(w1 * t[m])])
        measured, *_ = np.linalg.lstsq(M, p[m] - A @ c, rcond=None)
        free = pitch_start_pressure(L, depth, math.radians(4), math.pi, math.pi, 0.31 - depth, L, y, t[m])
        predicted, *_ = np.linalg.lstsq(M, free, rcond=None)
        out.append("%s %.1f Pa at phase %+.0f deg (from rest: %.1f Pa at %+.0f deg)" % (
            name, math.hypot(*measured), math.degrees(math.atan2(measured[1], measured[0])),
            math.hypot(*predicted), math.degrees(math.atan2(predicted[1], predicted[0]))))
    print(os.path.basename(path) + ": " + "; ".join(out))
