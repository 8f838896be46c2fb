import sys
sys.path.insert(0, '/work/main'); sys.path.insert(0, '/work/main/tools')
from speed_bench import tank, rate
for k in range(3):
    r, sim, busy = rate(tank(3000, True), 600, "cpu")
    print(f"  {r:.3g} ({1e9/r:.0f} ns), busy {busy:.2f}", flush=True)
