# ns per particle-step at 20k and 320k, 2 threads (ROOT=checkout python flat.py)
import os, sys, json
root = os.environ.get("ROOT", "/work/main")
sys.path.insert(0, root); sys.path.insert(0, os.path.join(root, "tools"))
from speed_bench import tank, rate
out = {}
for n in (20_000, 320_000):
    r, sim, busy = rate(tank(n, moving=True), max(10, 200 * 20_000 // n // 6), "cpu")
    out[n] = (1e9 / r, busy)
print(json.dumps(out), "ratio", out[320_000][0] / out[20_000][0])
