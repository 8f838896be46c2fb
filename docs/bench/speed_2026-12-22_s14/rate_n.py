# ROOT=tree python rate_n.py N STEPS: particle-steps/s of the speed bench's tank at N (speed_bench.rate)
import os, sys
root = os.environ["ROOT"]; sys.path.insert(0, root); sys.path.insert(0, os.path.join(root, "tools"))
import speed_bench as sb
n, steps = int(sys.argv[1]), int(sys.argv[2])
r, sim, busy = sb.rate(sb.tank(n, moving=True), steps, "cpu")
print(f"{root} N={sim.solver.fluid.n} {r:.3g} CPU/wall {busy:.2f}")
