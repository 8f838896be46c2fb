# ROOT=tree python skin_case.py CASE T SKIN: run time and relists of a registry case
import os, sys, time
sys.path.insert(0, os.environ["ROOT"])
import taichi_slosh as ts
c = ts.apply_overrides(ts.load_case(sys.argv[1]), settings={"numerics.neighbour_skin": float(sys.argv[3]),
                                                         "numerics.t_end": float(sys.argv[2])})
sim = ts.Simulation(c)
sim.step()
t0 = time.perf_counter(); s0 = sim.steps
sim.advance_to(float(sys.argv[2]))
wall = time.perf_counter() - t0
relists = sim.solver.list_state.to_numpy()[5] if sim.solver.list_state is not None else sim.steps
print(f"relists {relists:.0f} of {sim.steps} steps"); print(f"{sys.argv[1]} skin {sys.argv[3]}: {wall:.2f} s, {sim.steps - s0} steps, {sim.solver.fluid.n * (sim.steps - s0) / wall:.3g} particle-steps/s, probe {list(sim.series)[:1]}")
