"""taichi_slosh: liquid sloshing in tanks by the improved SPH of Shao et al. (2012), in Taichi."""
__version__ = "0.1.0"

from .settings import Case, CaseError, apply_overrides, validate  # noqa: E402
from .registry import list_cases, load_case  # noqa: E402


def __getattr__(name):
    # Simulation imports Taichi: only on first use, so `list` and bad input stay fast
    if name in ("Simulation", "SimulationUnstable"):
        from . import simulation
        return getattr(simulation, name)
    raise AttributeError(name)
