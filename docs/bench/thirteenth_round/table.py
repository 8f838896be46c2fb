"""The thirteenth round's tables (python table.py), printed by the eleventh round's script: G
from the JSON files beside this one, F from the twelfth round's (measured on that session's
machine, which ran the same work at about the speed of this one)."""
import os
import runpy

HERE = os.path.dirname(os.path.abspath(__file__))
VARIANTS = {"F: the twelfth round's default (side-wall rows on the tank's height)":
            os.path.join(HERE, "..", "twelfth_round", "F_"),
            "G: F with the side walls' rows level with the fill (the new layout)": os.path.join(HERE, "G_")}
runpy.run_path(os.path.join(HERE, "..", "eleventh_round", "table.py"), init_globals={"VARIANTS": VARIANTS})
