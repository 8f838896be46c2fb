"""How the step's loops run on the threads.

Taichi's CPU backend wakes its thread pool for every parallel loop and waits for it to
finish. On this project's 2-core machines that costs 70 us a loop or more, with or without
work (12 empty loops over 3000 items: 0.04 ms serialised, 0.7-1.0 ms in parallel), and the
second thread often woke only after the first had done the loop's work. So the step runs all
its loops as the phases of one parallel loop (`PhasedLoop`): one wake a step, and the blocks
of each phase shared between the threads as they go (docs/benchmarks.md, "Speed,
2026-12-18" and the section after it).
"""

from dataclasses import dataclass

import taichi as ti

# Taichi 1.7's CPU backend cuts every parallel range-for into one static chunk per thread, of
# max(ceil(n / threads), 512) items (its make_cpu_multithreaded_range_for pass): loops of 512
# items or fewer run on one thread, and the chunks are never rebalanced. A thread that wakes
# late, or a chunk with more pairs than the other, then holds the whole loop up.
TAICHI_CPU_MIN_CHUNK = 512
BLOCK = 32                  # particles a worker takes at a time in a pair pass
LIGHT_BLOCK = 256           # ... in a loop that touches no neighbour
PAD = 16                    # i32 slots per counter: one 64-byte cache line each


@dataclass(frozen=True)
class Phase:
    """One loop of the step: body(i, arg) for i in [0, count). Each i must be independent of
    the others in the same phase; a phase sees everything the earlier phases wrote. serial:
    one worker runs the whole phase (the sort's scan and scatter)."""
    body: object
    count: int
    block: int = BLOCK
    serial: bool = False

    @property
    def blocks(self) -> int:
        return 1 if self.serial else (self.count + self.block - 1) // self.block


@ti.data_oriented
class PhasedLoop:
    """The step's loops, in order. On the CPU with several threads they run as one parallel
    loop with one worker per Taichi chunk (per thread): each phase's blocks are shared as the
    workers go, and a worker that runs out waits for the phase's last block before the next
    phase. Taichi wakes its thread pool once a step instead of once a loop (70 us or more
    each on these machines, and the second thread often woke after the first had done a
    loop's work), and a thread that wakes late or has the cheaper particles takes fewer
    blocks. With two workers the first takes blocks from the front and the second from the
    back, each walking memory in order as in a static split; a shared count of blocks taken
    keeps them apart. With more, they take the next block from that count. No worker ever
    waits for one that has not started, so no order of scheduling can deadlock; and which
    thread computes an item does not change what it computes (no sum crosses items), so the
    results are the plain loops', bit for bit. Elsewhere (GPUs, one thread) each phase is its
    own top-level loop, serial where the phase is."""

    def __init__(self, cpu: bool, threads: int, phases: int):
        self.workers = threads if cpu and threads > 1 else 0
        self.taken = ti.field(ti.i32, max(phases, 1) * PAD)
        self.done = ti.field(ti.i32, max(phases, 1) * PAD)

    @ti.func
    def run(self, phases: ti.template(), arg):
        if ti.static(self.workers):
            for k in ti.static(range(len(phases))):
                self.taken[k * PAD] = 0
                self.done[k * PAD] = 0
            for w in range(self.workers * TAICHI_CPU_MIN_CHUNK):
                if w % TAICHI_CPU_MIN_CHUNK == 0:
                    worker = w // TAICHI_CPU_MIN_CHUNK
                    for k in ti.static(range(len(phases))):
                        self._share(phases[k], k * PAD, worker, arg)
        else:
            for k in ti.static(range(len(phases))):
                ti.loop_config(serialize=phases[k].serial)
                for i in range(phases[k].count):
                    phases[k].body(i, arg)

    @ti.func
    def _share(self, phase: ti.template(), slot: ti.template(), worker, arg):
        blocks = ti.static(phase.blocks)
        size = ti.static(phase.count if phase.serial else phase.block)
        mine = 0
        while True:
            block = ti.atomic_add(self.taken[slot], 1)
            if block >= blocks:
                break
            if ti.static(self.workers == 2):
                block = mine if worker == 0 else blocks - 1 - mine
            mine += 1
            for i in range(block * size, ti.min(phase.count, (block + 1) * size)):
                phase.body(i, arg)
        ti.atomic_add(self.done[slot], mine)
        while ti.atomic_add(self.done[slot], 0) < blocks:   # an atomic: read anew each time
            pass
