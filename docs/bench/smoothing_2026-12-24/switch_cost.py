"""A switch's cost: the bench tank (surge, probes) with the default and with KEY=VALUE, in turn.
usage: switch_cost.py N ROUNDS [KEY=VALUE] (smoothed_correction=true unless named; the twenty-seventh
round: wall_wetness=false)"""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tools"))
import speed_bench as sb
from taichi_slosh.settings import parse_value
n, rounds = int(sys.argv[1]), int(sys.argv[2])
key, value = (sys.argv[3] if len(sys.argv) > 3 else "smoothed_correction=true").split("=", 1)
steps = max(10, 200 * 20_000 // n // 6)
for k in range(rounds):
    for label, case in (("default", sb.tank(n, True)), (key, sb.tank(n, True, **{key: parse_value(value)}))):
        r, sim, busy = sb.rate(case, steps, "cpu")
        print(f"round {k} {label:19s} N = {sim.solver.fluid.n}: {r:.3g} particle-steps/s, CPU/wall {busy:.2f}", flush=True)
