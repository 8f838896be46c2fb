"""How the step's loops run on the threads.

Taichi's CPU backend wakes its thread pool for every parallel loop and waits for it to
finish. On this project's 2-core machines that costs 70 us a loop or more, with or without
work (12 empty loops over 3000 items: 0.04 ms serialised, 0.7-1.0 ms in parallel), and the
second thread often woke only after the first had done the loop's work. So the step runs all
its loops as the phases of one parallel loop (`PhasedLoop`): one wake a step, and the blocks
of each phase shared between the threads as they go (docs/benchmarks.md, "Speed,
2026-12-18" and the section after it). A launch's steps are that loop's rounds
(`run_steps`): one wake for up to 64 steps ("Speed, 2026-12-20 (twelfth session)"), which
the probes do not cut short: the launch samples them itself (probes.ProbeSet; "Speed,
2026-12-24 (twenty-second session)").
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


def _given(source) -> bool:
    return source is not None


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

    rebuilt_each_step = ("taken", "done", "code_of", "param_of")   # every launch sets them first

    def __init__(self, cpu: bool, threads: int, phases: int, rounds: int = 1):
        self.workers = threads if cpu and threads > 1 else 0
        self.phase_count = max(phases, 1)
        self.rounds = rounds   # the most rounds (steps) of `run_steps`: each has its own counters
        self.taken = ti.field(ti.i32, rounds * self.phase_count * PAD)
        self.done = ti.field(ti.i32, rounds * self.phase_count * PAD)
        self.code_of = ti.field(ti.i32, self.phase_count)    # the phase's index among the distinct ones
        self.param_of = ti.field(ti.i32, self.phase_count)

    @ti.func
    def run(self, phases: ti.template(), arg):
        """The phases once, each with `arg`."""
        self._run(phases, None, arg, 1)

    @ti.func
    def run_steps(self, phases: ti.template(), source: ti.template(), steps):
        """With workers, the phases up to `steps` (at most `rounds`) times in this one parallel
        loop: each round with arg = source.args(), and after it, once every phase's blocks
        are done, an end when source.stopped() (the last phase is a serial one that decides,
        so every worker reads the same answer). Each round has its own block counters: a
        worker that starts late runs through the finished rounds, finding no blocks left,
        and joins the current one. Without workers (GPUs, one thread), once."""
        self._run(phases, source, 0, steps)

    @ti.func
    def _run(self, phases: ti.template(), source: ti.template(), fixed, steps):
        _, which, params = ti.static(shared_code(phases))
        for k in ti.static(range(len(phases))):
            self.code_of[k] = which[k]
            self.param_of[k] = params[k]
        if ti.static(self.workers):
            ti.loop_config(serialize=True)   # a parallel loop would wake the threads once more
            for k in range(self.rounds * self.phase_count):
                self.taken[k * PAD] = 0
                self.done[k * PAD] = 0
            for w in range(self.workers * TAICHI_CPU_MIN_CHUNK):
                if w % TAICHI_CPU_MIN_CHUNK == 0:
                    worker = w // TAICHI_CPU_MIN_CHUNK
                    step = 0
                    while step < steps:
                        if ti.static(_given(source)):
                            self._round(phases, worker, source.args(), step)
                        else:
                            self._round(phases, worker, fixed, step)
                        step += 1
                        if ti.static(_given(source)):
                            if source.stopped():
                                break
        else:
            self._plain(phases, source, fixed)

    @ti.func
    def _round(self, phases: ti.template(), worker, arg, step):
        distinct = ti.static(shared_code(phases)[0])
        for k in range(ti.static(len(phases))):
            code, param = self.code_of[k], self.param_of[k]
            for d in ti.static(range(len(distinct))):
                if code == d:
                    self._share(distinct[d], (step * self.phase_count + k) * PAD, worker, arg, param)

    @ti.func
    def _plain(self, phases: ti.template(), source: ti.template(), fixed):
        for k in ti.static(range(len(phases))):
            ti.loop_config(serialize=phases[k].serial)
            for i in range(phases[k].count):
                # the arguments read per item, as a worker reads them per round: read once
                # before the loops, they reach the loops another way and the step came out
                # 2e-16 m apart after 0.1 s
                if ti.static(_given(source)):
                    self._body(phases[k], i, source.args(), self.param_of[k])
                else:
                    self._body(phases[k], i, fixed, self.param_of[k])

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
