import sys, time; sys.path.insert(0, '/work/main')
import taichi_slosh as ts
from taichi_slosh.output import results
interval = float(sys.argv[1]); results.PROBE_WRITE_INTERVAL_S = interval
case = ts.load_case("surge_t13"); case.numerics.t_end = 1.0
sim = ts.Simulation(case)
w = results.ResultsWriter("/tmp/prof/w.h5", sim)
spent = [0.0]
def timed(s, e):
    t = time.perf_counter(); w(s, e); spent[0] += time.perf_counter() - t
sim.listeners.append(timed)
t0 = time.perf_counter(); sim.advance_to(1.0); t1 = time.perf_counter()
w.close("finished", sim.stats())
print("interval", interval, "run %.2f s, in the writer %.3f s" % (t1 - t0, spent[0]))
