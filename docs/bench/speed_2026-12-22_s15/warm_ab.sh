# warm start of CASE, whole process to the first step, trees A and B in turn: warm_ab.sh A B CASE ROUNDS
A=$1; B=$2; CASE=$3; R=$4
code="import time; t0 = time.perf_counter(); import taichi_slosh as ts; c = ts.load_case('$CASE'); sim = ts.Simulation(c); sim.step(); print(round(time.perf_counter() - t0, 3))"
for t in $A $B; do (cd $t && PYTHONPATH=$t python -c "$code" >/dev/null 2>&1); done
for r in $(seq $R); do
  for t in $A $B; do echo "$t $(cd $t && PYTHONPATH=$t python -c "$code" 2>/dev/null | tail -1)"; done
done
