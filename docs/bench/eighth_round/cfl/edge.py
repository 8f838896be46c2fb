import sys
sys.path[:0] = ["/work/main", "/work/main/tests"]
import taichi_slosh.simulation as simulation
from taichi_slosh.settings import apply_overrides
from taichi_slosh.stability import survives
from helpers import surge_case
for factor in [float(a) for a in sys.argv[2:]]:
    simulation.BULK_STEP_FACTOR = factor
    for dx in (0.04, 0.02):
        case = apply_overrides(surge_case(dx=dx, t_end=float(sys.argv[1]), preset="consistent"),
                               settings={"numerics.cfl": 1.0, "numerics.force_factor": 1.0})
        res = survives(case)
        print(f"bulk step factor {factor} dx {dx}: survived={res.survived} {res.reason}", flush=True)
