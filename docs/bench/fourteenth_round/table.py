"""The fourteenth round's tables (python table.py), printed by the eleventh round's script: G (the
default) from the thirteenth round's JSON files, measured on that session's machine; H14 (the
default at h = 1.4 dx) from H14*/accuracy.json beside this one."""
import os
import runpy

HERE = os.path.dirname(os.path.abspath(__file__))
VARIANTS = {"G: the default (Wendland, h = 1.5 dx)": os.path.join(HERE, "..", "thirteenth_round", "G_"),
            "H14: the default at h = 1.4 dx": os.path.join(HERE, "H14*", "accuracy")}
runpy.run_path(os.path.join(HERE, "..", "eleventh_round", "table.py"), init_globals={"VARIANTS": VARIANTS})
