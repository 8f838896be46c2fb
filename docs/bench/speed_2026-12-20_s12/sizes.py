"""Particle-steps/s and CPU/wall of the default at each size, as speed_bench.rate times them
(spans of advance_to): python sizes.py N [N ...]."""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..", "tools"))
from speed_bench import rate, tank
for n in map(int, sys.argv[1:]):
    r, sim, busy = rate(tank(n, moving=True), max(10, 200 * 20_000 // n // 6), "cpu", chunks=4)
    print(f"{sim.solver.fluid.n:7d} particles: {r:.3g} particle-steps/s, CPU/wall {busy:.2f}, "
          f"{sim._steps_per_launch} steps a launch", flush=True)
