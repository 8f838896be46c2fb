import math, sys, numpy as np
sys.path.insert(0, "/work/main/tests")
import taichi_slosh as ts
from taichi_slosh.theory import natural_frequency

from helpers import free_oscillation_case
L, H = 0.3, 0.12
period = 2 * math.pi / natural_frequency(L, H)
for sm in (True, False):
    for wet in (True, False):
        case = ts.apply_overrides(free_oscillation_case(dx=H / 12, t_end=8 * period, amplitude=0.006),
                                  settings={"features.wall_wetness": wet, "features.smoothed_correction": sm})
        sim = ts.Simulation(case); sim.run()
        t, eta = sim.probe("gauge")
        first, last = (np.ptp(eta[(t >= k * period) & (t < (k + 1) * period)]) for k in (0, 7))
        print("smoothed", sm, "wet", wet, last / first, flush=True)
