import sys, math, time
sys.path.insert(0, "/work/main")
import numpy as np
from taichi_slosh.theory import surge_elevation, surge_elevation_second_order, natural_frequency
L, h = 1.73, 0.6
T = 2 * math.pi / (0.7 * natural_frequency(L, h))
t = np.arange(0, 2 * T, 0.01)
for x in (0.05, 0.665):
    lin = surge_elevation(L, h, 0.02, T, math.pi / 2, x, t)
    res = {}
    for modes, points, dt in ((80, 800, 2e-3), (160, 1600, 1e-3), (320, 3200, 5e-4)):
        t0 = time.time()
        res[modes] = surge_elevation_second_order(L, h, 0.02, T, math.pi / 2, x, t, modes=modes, points=points, dt=dt)
        print(x, modes, "rms eta2/peak lin %.4f" % (np.sqrt(np.mean(res[modes]**2)) / abs(lin).max()), "max %.2f mm" % (1000 * abs(res[modes]).max()), "%.1f s" % (time.time() - t0))
    print("  diff 80-320 %.2e, 160-320 %.2e (of peak)" % (np.sqrt(np.mean((res[80] - res[320])**2)) / abs(lin).max(), np.sqrt(np.mean((res[160] - res[320])**2)) / abs(lin).max()))
    half = surge_elevation_second_order(L, h, 0.01, T, math.pi / 2, x, t)
    print("  scaling A^2:", np.abs(4 * half - res[160]).max())
