"""The twelfth round's tables (python table.py), printed by the eleventh round's script: F from
the JSON files beside this one, D and E from the eleventh round's (measured on that session's
machine, which ran the same work 3.3-8.8 times faster)."""
import os
import runpy

HERE = os.path.dirname(os.path.abspath(__file__))
ELEVENTH = os.path.join(HERE, "..", "eleventh_round")
VARIANTS = {"D: Wendland, alpha 0.05 (the eleventh round's default)": os.path.join(ELEVENTH, "D_"),
            "E: Wendland, (k h)^4 filter": os.path.join(ELEVENTH, "E_"),
            "F: E with the bulk viscosity (the new default)": os.path.join(HERE, "F_")}
runpy.run_path(os.path.join(ELEVENTH, "table.py"), init_globals={"VARIANTS": VARIANTS})
