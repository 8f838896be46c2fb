for r in 1 2; do for t in /tmp/s31/old /work/main; do
  cd $t && /work/main/.venv/bin/python -c "
import time, sys; sys.path.insert(0, '.')
import taichi_slosh as ts
case = ts.load_case('surge_t13')
sim = ts.Simulation(case); sim.advance_to(0.2)
t0 = time.perf_counter(); sim.advance_to(4.2); print('$t', 'surge_t13 0.2-4.2 s', round(time.perf_counter() - t0, 1), 's')
" 2>&1 | grep surge_t13
done; done
