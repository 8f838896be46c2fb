"""Which of the step's loops run in parallel.

Taichi's CPU backend wakes its thread pool for every parallel loop and waits for it to
finish. On this project's 2-core machines that costs about 70 us a loop, with or without
work (12 empty loops over 3000 items: 0.04 ms serialised, 0.7-1.0 ms in parallel), which at
a few thousand particles was more than half of the step. Splitting a loop over two threads
only pays once half its work is more than that, so the cheap loops run serially below a size
and only the pair passes always run in parallel. A loop's result does not depend on the
choice (no loop here sums floats across iterations), so neither do the runs. GPUs keep
every loop parallel.

The pair passes run as a `BalancedLoop`: Taichi splits a CPU loop into one fixed chunk per
thread, so the thread that wakes second, or has the dearer half, held every pass up. Sharing
the blocks as they go took the speed bench's 3k tank from 1.24 to 1.69 cores busy and 1.13x
the particle-steps/s (docs/benchmarks.md, "Speed, 2026-12-18").
"""

from dataclasses import dataclass

import taichi as ti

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


# Taichi 1.7's CPU backend cuts every parallel range-for into one static chunk per thread, of
# max(ceil(n / threads), 512) items (its make_cpu_multithreaded_range_for pass): loops of 512
# items or fewer run on one thread, and the chunks are never rebalanced. A thread that wakes
# late, or a chunk with more pairs than the other, then holds the whole loop up.
TAICHI_CPU_MIN_CHUNK = 512
BLOCK = 32                  # particles a worker takes at a time


@ti.data_oriented
class BalancedLoop:
    """A parallel loop over n particles whose work the threads share as they go. On the CPU
    there is one worker per static chunk (per thread), and the workers take blocks of BLOCK
    particles until none are left, so a thread that starts late, or has the cheaper
    particles, takes fewer. With two workers the first takes blocks from the front and the
    second from the back, each walking memory in order as in a static split; a shared count of
    blocks taken keeps them apart. With more, they take the next block from a shared counter.
    Which thread computes a particle does not change what it computes (no sum crosses
    particles), so the results are a plain loop's, bit for bit. Elsewhere (GPUs) a plain loop."""

    def __init__(self, cpu: bool, threads: int):
        self.workers = threads if cpu and threads > 1 else 0
        self.taken = ti.field(ti.i32, ())

    @ti.func
    def each(self, n, body: ti.template(), arg):
        """body(i, arg) for i in [0, n), in parallel."""
        if ti.static(self.workers):
            self.taken[None] = 0
            blocks = (n + BLOCK - 1) // BLOCK
            for w in range(self.workers * TAICHI_CPU_MIN_CHUNK):
                if w % TAICHI_CPU_MIN_CHUNK == 0:
                    worker = w // TAICHI_CPU_MIN_CHUNK
                    mine = 0
                    while True:
                        block = ti.atomic_add(self.taken[None], 1)
                        if block >= blocks:
                            break
                        if ti.static(self.workers == 2):
                            block = mine if worker == 0 else blocks - 1 - mine
                        mine += 1
                        for i in range(block * BLOCK, ti.min(n, (block + 1) * BLOCK)):
                            body(i, arg)
        else:
            for i in range(n):
                body(i, arg)
