"""Run progress: a bar with simulated time, rate and time left on a terminal, plain lines
otherwise (a log file, a pipe, CI), nothing with --quiet.

    progress = make_progress(t_end, particles, quiet=False)
    progress.update(sim)    # after each step; draws at most every `every` seconds
    progress.close()
"""
from __future__ import annotations

import sys
import time
from collections import deque


class Rate:
    """Simulated seconds per wall second over the last `window` wall seconds, and the time
    left at that rate (the rate of a sloshing run drifts as dt follows the flow)."""

    def __init__(self, window: float = 30.0, clock=time.perf_counter):
        self.window = window
        self.clock = clock
        self.samples = deque()

    def add(self, t: float) -> None:
        now = self.clock()
        self.samples.append((now, t))
        while len(self.samples) > 2 and now - self.samples[0][0] > self.window:
            self.samples.popleft()

    @property
    def rate(self) -> float:
        if len(self.samples) < 2:
            return 0.0
        (w0, t0), (w1, t1) = self.samples[0], self.samples[-1]
        return (t1 - t0) / (w1 - w0) if w1 > w0 else 0.0

    def eta(self, t: float, t_end: float) -> float:
        r = self.rate
        return (t_end - t) / r if r > 0 else float("inf")


def format_seconds(s: float) -> str:
    if s != s or s == float("inf"):
        return "?"
    s = int(round(s))
    h, rest = divmod(s, 3600)
    m, sec = divmod(rest, 60)
    return f"{h}:{m:02d}:{sec:02d}" if h else f"{m}:{sec:02d}"


class PlainProgress:
    """One line every `every` wall seconds."""

    def __init__(self, t_end: float, particles: int, stream=None, every: float = 5.0, clock=time.perf_counter):
        self.t_end, self.particles = t_end, particles
        self.stream = stream or sys.stdout
        self.every = every
        self.clock = clock
        self.rate = Rate(clock=clock)
        self.last = clock()
        self.start_steps = None

    def line(self, sim) -> str:
        r = self.rate.rate
        return (f"  t = {sim.t:8.4f} / {self.t_end:g} s ({100 * sim.t / self.t_end:3.0f}%)  "
                f"{r:.3g} s/s  left {format_seconds(self.rate.eta(sim.t, self.t_end))}  "
                f"dt = {sim.dt:.2e}  step {sim.steps}")

    def update(self, sim) -> None:
        self.rate.add(sim.t)
        now = self.clock()
        if now - self.last >= self.every:
            self.last = now
            print(self.line(sim), file=self.stream, flush=True)

    def close(self) -> None:
        pass


class BarProgress(PlainProgress):
    """A rich progress bar (rich comes with Taichi)."""

    def __init__(self, t_end: float, particles: int, stream=None, console=None):
        super().__init__(t_end, particles, stream, every=0.25)
        from rich.console import Console
        from rich.progress import BarColumn, Progress, TextColumn
        self.bar = Progress(TextColumn("  t = {task.fields[t]:.4f} / {task.total:g} s"), BarColumn(),
                            TextColumn("{task.percentage:3.0f}%  {task.fields[rate]:.3g} s/s  "
                                       "left {task.fields[eta]}  step {task.fields[steps]}"),
                            console=console or Console(file=self.stream), transient=False)
        self.task = self.bar.add_task("run", total=t_end, t=0.0, rate=0.0, eta="?", steps=0)
        self.bar.start()

    def update(self, sim, force: bool = False) -> None:
        self.rate.add(sim.t)
        self.sim = sim
        now = self.clock()
        if force or now - self.last >= self.every:
            self.last = now
            self.bar.update(self.task, completed=min(sim.t, self.t_end), t=sim.t, rate=self.rate.rate,
                            eta=format_seconds(self.rate.eta(sim.t, self.t_end)), steps=sim.steps)

    def close(self) -> None:
        if getattr(self, "sim", None) is not None:
            self.update(self.sim, force=True)
        self.bar.stop()


class NoProgress:
    def update(self, sim) -> None:
        pass

    def close(self) -> None:
        pass


def make_progress(t_end: float, particles: int, quiet: bool = False, stream=None):
    """The bar on a terminal, plain lines elsewhere, nothing when quiet."""
    stream = stream or sys.stdout
    if quiet:
        return NoProgress()
    if stream.isatty():
        return BarProgress(t_end, particles, stream)
    return PlainProgress(t_end, particles, stream)
