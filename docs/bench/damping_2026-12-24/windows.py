"""Each 5-10 periods' decay of a free_mode_long run: usage windows.py DIR/series (accuracy_bench.py --problems free_mode_long --out DIR)."""
import sys, glob, math
import numpy as np
sys.path.insert(0, "/work/main")
from taichi_slosh.theory import natural_frequency
T = 2 * math.pi / natural_frequency(0.3, 0.12); k = math.pi / 0.3
for f in sorted(glob.glob(sys.argv[1] + "/*.npz")):
    d = np.load(f); t, e = d["gauge_t"], d["gauge_value"]
    print(f.split("/")[-1])
    for a, b in ((0, 5), (5, 10), (10, 20), (20, 30), (30, 40), (40, 50)):
        m = (t >= a * T) & (t < b * T)
        tt, ee = t[m], e[m] - e[m].mean()
        # amplitude per period: half the peak-to-peak of each period
        amps = []
        for p in range(a, b):
            q = (t >= p * T) & (t < (p + 1) * T)
            amps.append(0.5 * np.ptp(e[q]))
        amps = np.array(amps)
        slope = np.polyfit((np.arange(a, b) + 0.5) * T, np.log(amps), 1)[0]
        print(f"  periods {a}-{b}: amplitude {amps[0]*1000:.3f} -> {amps[-1]*1000:.3f} mm, decay {-slope:.4f}/s, nu {-slope / (2 * k * k):.2e}")
