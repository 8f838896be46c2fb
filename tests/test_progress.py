"""Progress: time left from the recent rate; a bar on a terminal, lines elsewhere."""
import io

from taichi_slosh.output.progress import BarProgress, NoProgress, PlainProgress, make_progress


class Clock:
    def __init__(self):
        self.now = 0.0

    def __call__(self):
        return self.now


class Run:
    t, dt, steps = 0.0, 1e-4, 0


def test_lines_give_simulated_time_rate_and_time_left():
    clock, stream, sim = Clock(), io.StringIO(), Run()
    progress = PlainProgress(t_end=10.0, particles=1000, stream=stream, every=5.0, clock=clock)
    for k in range(1, 41):          # 0.05 simulated s per wall s
        clock.now = k * 1.0
        sim.t, sim.steps = 0.05 * k, 100 * k
        progress.update(sim)
    lines = stream.getvalue().splitlines()
    assert len(lines) == 8          # one every 5 s
    assert "t =   2.0000 / 10 s ( 20%)" in lines[-1]
    assert "0.05 s/s" in lines[-1] and "left 2:40" in lines[-1]    # 8 s to go at 0.05 s/s = 160 s


def test_a_terminal_gets_the_bar_and_quiet_gets_nothing():
    from rich.console import Console
    buffer = io.StringIO()
    bar = BarProgress(t_end=2.0, particles=10, console=Console(file=buffer, force_terminal=True, width=120))
    sim = Run()
    bar.clock = Clock()
    bar.rate.clock = bar.clock
    for k in range(1, 6):
        bar.clock.now = float(k)
        sim.t, sim.steps = 0.1 * k, k
        bar.update(sim)
    bar.close()
    text = buffer.getvalue()
    assert "0.5000 / 2 s" in text and "left 0:15" in text and "25%" in text
    assert isinstance(make_progress(1.0, 10, quiet=True), NoProgress)
    assert type(make_progress(1.0, 10, stream=io.StringIO())) is PlainProgress     # not a terminal
