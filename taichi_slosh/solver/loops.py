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
from typing import Optional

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
    one worker runs the whole phase (the sort's scan and scatter). param: the body is
    body(i, arg, param); on the CPU's workers, phases with the same body, count, block and
    serial (the step's four wall updates) share one compiled copy of it."""
    body: object
    count: int
    block: int = BLOCK
    serial: bool = False
    param: Optional[int] = None

    @property
    def blocks(self) -> int:
        return 1 if self.serial else (self.count + self.block - 1) // self.block

    @property
    def takes_param(self) -> bool:
        return self.param is not None

    @property
    def code(self) -> tuple:
        """What the compiled loop depends on, all but the param."""
        return (self.body, self.count, self.block, self.serial, self.takes_param)


def shared_code(phases) -> tuple:
    """(the distinct phases, each phase's index among them, each phase's param)."""
    codes = []
    for phase in phases:
        if phase.code not in codes:
            codes.append(phase.code)
    distinct = tuple(next(p for p in phases if p.code == code) for code in codes)
    return distinct, tuple(codes.index(p.code) for p in phases), tuple(p.param or 0 for p in phases)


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
    results are the plain loops', bit for bit. The workers go through the phases in a loop of
    their own, so a body that several phases share is compiled in once: the four wall updates'
    copies cost 0.2-0.3 s of a warm start (docs/benchmarks.md). Elsewhere (GPUs, one thread)
    each phase is its own top-level loop, serial where the phase is. Both read a phase's param
    from a field that the launch writes first, so both compile the same arithmetic (a param
    folded in as a constant let LLVM fuse other multiply-adds, 1e-15 m apart after 0.1 s)."""

    def __init__(self, cpu: bool, threads: int, phases: int):
        self.workers = threads if cpu and threads > 1 else 0
        self.taken = ti.field(ti.i32, max(phases, 1) * PAD)
        self.done = ti.field(ti.i32, max(phases, 1) * PAD)
        self.code_of = ti.field(ti.i32, max(phases, 1))    # the phase's index among the distinct ones
        self.param_of = ti.field(ti.i32, max(phases, 1))

    @ti.func
    def run(self, phases: ti.template(), arg):
        distinct, which, params = ti.static(shared_code(phases))
        for k in ti.static(range(len(phases))):
            self.code_of[k] = which[k]
            self.param_of[k] = params[k]
        if ti.static(self.workers):
            for k in ti.static(range(len(phases))):
                self.taken[k * PAD] = 0
                self.done[k * PAD] = 0
            for w in range(self.workers * TAICHI_CPU_MIN_CHUNK):
                if w % TAICHI_CPU_MIN_CHUNK == 0:
                    worker = w // TAICHI_CPU_MIN_CHUNK
                    for k in range(ti.static(len(phases))):
                        code, param = self.code_of[k], self.param_of[k]
                        for d in ti.static(range(len(distinct))):
                            if code == d:
                                self._share(distinct[d], k * PAD, worker, arg, param)
        else:
            for k in ti.static(range(len(phases))):
                ti.loop_config(serialize=phases[k].serial)
                for i in range(phases[k].count):
                    self._body(phases[k], i, arg, self.param_of[k])

    @ti.func
    def _body(self, phase: ti.template(), i, arg, param):
        if ti.static(phase.takes_param):
            phase.body(i, arg, param)
        else:
            phase.body(i, arg)

    @ti.func
    def _share(self, phase: ti.template(), slot, worker, arg, param):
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
                self._body(phase, i, arg, param)
        ti.atomic_add(self.done[slot], mine)
        while ti.atomic_add(self.done[slot], 0) < blocks:   # an atomic: read anew each time
            pass
