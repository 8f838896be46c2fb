# The bulk viscosity's step limit dt <= F h^2 / zeta (solver/step.py, BULK_STEP_FACTOR): where the
# default scheme still holds, with CFL 1.0 and force factor 1.0 so that the limit binds (2 s of surge_case).
# python edge.py T_END F [F ...]
import os, sys
root = os.environ.get("ROOT", "/work/main")
sys.path[:0] = [root, os.path.join(root, "tests")]
import taichi_slosh.solver.step as step
from taichi_slosh.settings import apply_overrides
from taichi_slosh.stability import survives
from helpers import surge_case
for factor in [float(a) for a in sys.argv[2:]]:
    step.BULK_STEP_FACTOR = factor
    for dx in (0.04, 0.02):
        case = apply_overrides(surge_case(dx=dx, t_end=float(sys.argv[1]), preset="consistent"),
                               settings={"numerics.cfl": 1.0, "numerics.force_factor": 1.0})
        res = survives(case)
        print(f"bulk step factor {factor} dx {dx}: survived={res.survived} {res.reason}", flush=True)
