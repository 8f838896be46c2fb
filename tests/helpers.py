"""Small cases for the CPU test suite (a few hundred to a thousand particles)."""
from taichi_slosh.settings import (Case, FluidBlock, Harmonic, Motion, Numerics, Probe, Tank,
                                   apply_overrides)

RHO, G = 1000.0, 9.81


def hydrostatic_case(preset="improved", dx=0.015, t_end=0.8, **settings):
    case = Case(name="hydrostatic_small", tank=Tank(0.6, 0.4), fluid_blocks=[FluidBlock(height=0.3)],
                probes=[Probe("bottom", "pressure", 0.3, 0.0)],
                numerics=Numerics(dx=dx, t_end=t_end, snapshot_interval=0.0))
    return apply_overrides(case, preset=preset, settings=settings)


def free_oscillation_case(dx=0.005, t_end=2.7, amplitude=0.003):
    return Case(name="free_small", tank=Tank(0.3, 0.25),
                fluid_blocks=[FluidBlock(height=0.12, wave_amplitude=amplitude)],
                probes=[Probe("gauge", "wave_gauge", 0.075)],  # L/4: off the wall meniscus
                numerics=Numerics(dx=dx, t_end=t_end, probe_interval=0.005, snapshot_interval=0.0))


def surge_case(dx=0.04, t_end=0.6, preset="improved", **settings):
    case = Case(name="surge_small", tank=Tank(1.73, 1.15), fluid_blocks=[FluidBlock(height=0.6)],
                motion=Motion(surge=Harmonic(0.032, 1.5, 1.5707963267948966)),
                probes=[Probe("gauge", "wave_gauge", 0.05), Probe("wall", "pressure", 0.0, 0.3)],
                numerics=Numerics(dx=dx, t_end=t_end, snapshot_interval=0.0))
    return apply_overrides(case, preset=preset, settings=settings)


def baffle_case(dx=0.04, t_end=0.5, x=0.865, thickness=0.0, moving=False, preset="consistent"):
    """Shao et al.'s baffle tank (baffle_d30's): 0.6 m of water, a plate 0.30 m high at x."""
    from taichi_slosh.settings import Baffle
    case = Case(name="baffle_small", tank=Tank(1.73, 1.15), fluid_blocks=[FluidBlock(height=0.6)],
                baffles=[Baffle(x=x, height=0.30, thickness=thickness)],
                motion=Motion(surge=Harmonic(0.032, 1.5, 1.5707963267948966)) if moving else Motion(),
                numerics=Numerics(dx=dx, t_end=t_end, snapshot_interval=0.0))
    return apply_overrides(case, preset=preset)
