import sys
sys.path.insert(0, sys.argv[1])
sys.path.insert(0, '/work/main/tools')
import taichi_slosh as ts
from taichi_slosh.settings import apply_overrides
from speed_bench import rate
mid = sys.argv[2] == "1"
c1 = apply_overrides(ts.load_case("surge_t13"), settings={"features.midpoint_continuity": mid})
for _ in range(2):
    r, sim, busy = rate(c1, 600, "cpu")
    print(f"mid {mid}: {r:.3g} ({1e9/r:.0f} ns), busy {busy:.2f}", flush=True)
