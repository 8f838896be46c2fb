"""Which of the step's loops run in parallel.

Taichi's CPU backend wakes its thread pool for every parallel loop and waits for it to
finish. On this project's 2-core machines that costs about 70 us a loop, with or without
work (12 empty loops over 3000 items: 0.04 ms serialised, 0.7-1.0 ms in parallel), which at
a few thousand particles was more than half of the step. Splitting a loop over two threads
only pays once half its work is more than that, so the cheap loops run serially below a size
and only the pair passes always run in parallel. A loop's result does not depend on the
choice (no loop here sums floats across iterations), so neither do the runs. GPUs keep
every loop parallel.
"""
from __future__ import annotations

from dataclasses import dataclass

DISPATCH_S = 70e-6          # a parallel loop's fixed cost on the CPU
LIGHT_S = 15e-9             # per particle: drift, sort gather, density update, kick (measured, 1 thread)
WALL_S = 120e-9             # per virtual particle: one wall interpolation loop


@dataclass(frozen=True)
class LoopPlan:
    serial_light: bool      # the per-particle loops that touch no neighbour
    serial_walls: bool      # the wall interpolation

    @classmethod
    def for_sizes(cls, fluid: int, virtual: int, cpu: bool) -> "LoopPlan":
        def serial(items, seconds_per_item):
            return cpu and items * seconds_per_item / 2 < DISPATCH_S
        return cls(serial_light=serial(fluid, LIGHT_S), serial_walls=serial(virtual, WALL_S))
