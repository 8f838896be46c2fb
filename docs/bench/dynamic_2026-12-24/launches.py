import sys, time; sys.path.insert(0, "/work/main"); sys.path.insert(0, "/work/main/tools")
import speed_bench as sb, taichi_slosh as ts
case = sb.tank(3000, True)
sim = ts.Simulation(case)
sim.advance_to(5.5 * sim.dt)
adv = sim.solver.advance; calls = [0]
def counted(*a, **k):
    calls[0] += 1; return adv(*a, **k)
sim.solver.advance = counted
s0 = sim.steps; t0 = time.perf_counter(); c0 = time.process_time()
sim.advance_to(sim.t + 2000 * sim.dt)
w = time.perf_counter() - t0
print("steps", sim.steps - s0, "launches", calls[0], "steps/launch", (sim.steps - s0) / calls[0], "cpu/wall", (time.process_time() - c0) / w, "ms/step", 1e3 * w / (sim.steps - s0))
print("probe interval", case.numerics.probe_interval if hasattr(case.numerics, "probe_interval") else None, "dt", sim.dt)
