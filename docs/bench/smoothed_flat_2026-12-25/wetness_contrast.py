"""The wetness test's free mode (n = 12, 6 mm, eight periods) with and without the smoothed correction:
the gauge's range in period 8 over period 1, wet and with the wall rows counted whole.
usage: wetness_contrast.py (from the repository root or anywhere: the tests' helpers are found from here)"""
import math, os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tests"))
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
