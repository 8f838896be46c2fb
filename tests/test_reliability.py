"""Nothing lost, nothing crashes: the output folder is claimed safely, stop signals flush the
results, a full disk leaves a readable file, and a run is bit-for-bit repeatable."""
import os
import resource
import signal
import subprocess
import sys
import time

import h5py
import numpy as np
import pytest

from taichi_slosh.cli import main
from taichi_slosh.output import safety

TINY_CASE = """
name = "tiny"
[tank]
length = 0.4
height = 0.3
[[fluid_block]]
height = 0.1
[[probe]]
name = "gauge"
kind = "wave_gauge"
x = 0.05
[motion.surge]
amplitude = 0.01
period = 0.5
[numerics]
dx = 0.01
t_end = {t_end}
probe_interval = 0.005
snapshot_interval = {snapshot_interval}
"""
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def tiny_case(tmp_path, t_end=0.03, snapshot_interval=0.01):
    path = tmp_path / "tiny.toml"
    path.write_text(TINY_CASE.format(t_end=t_end, snapshot_interval=snapshot_interval))
    return str(path)


def env():
    return dict(os.environ, PYTHONPATH=REPO + os.pathsep + os.environ.get("PYTHONPATH", ""))


def start_cli(*args, preexec_fn=None):
    """The CLI in a child with the stop signals at their defaults: a test runner started in
    the background (`cmd &` in a script) passes SIGINT on ignored, and the run keeps an
    ignored signal ignored, as nohup asks."""
    def child():
        for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
            signal.signal(s, signal.SIG_DFL)
        if preexec_fn is not None:
            preexec_fn()
    return subprocess.Popen([sys.executable, "-m", "taichi_slosh", *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env(), preexec_fn=child)


def wait_for_stepping(proc, timeout=120):
    """Read the run's output until its first progress line (it steps from then on)."""
    deadline = time.time() + timeout
    while time.time() < deadline:
        line = proc.stdout.readline()
        if " t = " in line:
            return
        assert line or proc.poll() is None, proc.stderr.read()
    raise AssertionError("no progress line within the timeout")


def datasets(path):
    """Every dataset of an HDF5 file by name, as numpy arrays."""
    out = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda name, obj: out.__setitem__(name, obj[()]) if isinstance(obj, h5py.Dataset) else None)
    return out


# --------------------------------------------------------------------------- output folder

def test_existing_results_are_refused_overwrite_replaces_them_bit_for_bit(tmp_path, capsys):
    case, out = tiny_case(tmp_path), str(tmp_path / "run")
    assert main([case, "--out", out, "--quiet"]) == 0
    first = datasets(os.path.join(out, "results.h5"))
    assert main([case, "--out", out, "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "--overwrite" in err and "resume" in err and "--out" in err and err.count("\n") == 1
    assert main([case, "--out", out, "--quiet", "--overwrite"]) == 0
    again = datasets(os.path.join(out, "results.h5"))
    # determinism: the same case twice gives the same bits on the CPU
    assert first.keys() == again.keys() and len(first) > 6
    for name in first:
        assert np.array_equal(first[name], again[name]), name
    assert not os.path.exists(os.path.join(out, ".lock"))


def test_a_folder_another_run_is_writing_is_refused_before_taichi(tmp_path):
    out = tmp_path / "busy"
    out.mkdir()
    sleeper = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        (out / ".lock").write_text(f"{sleeper.pid} -\n")
        code = ("import sys; from taichi_slosh.cli import main; rc = main(sys.argv[1:]); "
                "assert 'taichi' not in sys.modules; sys.exit(rc)")
        r = subprocess.run([sys.executable, "-c", code, tiny_case(tmp_path), "--out", str(out)],
                           capture_output=True, text=True, env=env())
    finally:
        sleeper.kill()
        sleeper.wait()
    assert r.returncode == 2, r.stderr
    assert f"pid {sleeper.pid}" in r.stderr and "--out" in r.stderr and r.stderr.count("\n") == 1


def test_a_stale_lock_is_taken_over(tmp_path):
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    (tmp_path / ".lock").write_text(f"{dead.pid} -\n")
    lock = safety.claim_output(str(tmp_path), _case())
    assert (tmp_path / ".lock").read_text().split()[0] == str(os.getpid())
    lock.release()
    assert not (tmp_path / ".lock").exists()


def _case():
    from taichi_slosh.registry import load_case
    return load_case("hydrostatic")


def test_an_unwritable_out_is_refused_with_exit_2(tmp_path, capsys):
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    for out in (blocker, blocker / "sub"):
        assert main([tiny_case(tmp_path), "--out", str(out)]) == 2
        err = capsys.readouterr().err
        assert f"--out {out}" in err and err.count("\n") == 1


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes through folder permissions")
def test_a_folder_without_write_permission_is_refused(tmp_path, capsys):
    locked = tmp_path / "ro"
    locked.mkdir(mode=0o555)
    assert main([tiny_case(tmp_path), "--out", str(locked)]) == 2
    assert "cannot write there" in capsys.readouterr().err


def test_too_little_free_space_is_refused_before_the_run(tmp_path, capsys, monkeypatch):
    class Usage:
        free = 1000   # bytes
    monkeypatch.setattr(safety.shutil, "disk_usage", lambda path: Usage)
    assert main([tiny_case(tmp_path), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "MB free" in err and "--out" in err and "numerics.snapshot_interval" in err
    assert not (tmp_path / "o" / ".lock").exists()


# --------------------------------------------------------------------------- signals

@pytest.mark.parametrize("signals, code", [
    ((signal.SIGTERM,), 143),
    # Ctrl-C then more signals while it flushes: the first decides, the file stays whole
    ((signal.SIGINT, signal.SIGINT, signal.SIGHUP, signal.SIGINT), 130),
])
def test_a_stop_signal_flushes_the_results(tmp_path, signals, code, capsys):
    out = tmp_path / "run"
    case = tiny_case(tmp_path, t_end=60.0)
    proc = start_cli(case, "--out", str(out))
    try:
        wait_for_stepping(proc)
        # a second run into the folder being written is refused (it used to compile, then
        # end in BlockingIOError)
        assert main([case, "--out", str(out), "--overwrite"]) == 2
        assert f"another run (pid {proc.pid})" in capsys.readouterr().err
        for s in signals:
            proc.send_signal(s)
            time.sleep(0.02)
        _, err = proc.communicate(timeout=120)
    finally:
        proc.kill()
    assert proc.returncode == code, err
    assert "interrupted" in err and "Traceback" not in err
    with h5py.File(out / "results.h5", "r") as f:
        assert f.attrs["status"] == "interrupted"
        t = f["probes/gauge/t"][:]
        assert len(t) == len(f["probes/gauge/value"]) >= 2 and np.all(np.diff(t) > 0)
        assert len(f["snapshots/t"]) >= 1 and "stats" in f.attrs
    assert not (out / ".lock").exists()


def test_sighup_is_noted_while_stepping_and_stops_between_steps():
    before = signal.signal(signal.SIGHUP, signal.SIG_DFL)   # as in a terminal, also under nohup
    with safety.StopSignals() as stop:
        stop.deferred = True
        os.kill(os.getpid(), signal.SIGHUP)
        assert stop.received == signal.SIGHUP      # noted, nothing raised mid-step
        with pytest.raises(KeyboardInterrupt) as e:
            stop.check()
    assert e.value.signum == signal.SIGHUP and safety.exit_code_for(e.value.signum) == 129
    assert signal.getsignal(signal.SIGHUP) is signal.SIG_DFL   # the handlers are put back
    signal.signal(signal.SIGHUP, signal.SIG_IGN)
    with safety.StopSignals():   # a signal ignored on purpose (nohup) stays ignored
        assert signal.getsignal(signal.SIGHUP) is signal.SIG_IGN
    signal.signal(signal.SIGHUP, before)


# --------------------------------------------------------------------------- disk full

def _file_size_limit(nbytes):
    def limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)   # a write past the limit fails with EFBIG
        resource.setrlimit(resource.RLIMIT_FSIZE, (nbytes, nbytes))
    return limit


def test_running_out_of_space_mid_run_keeps_a_readable_file(tmp_path):
    # a 1 MB file-size limit stands for a full disk: it is hit after some 30 snapshots
    out = tmp_path / "full"
    proc = start_cli(tiny_case(tmp_path, t_end=0.1, snapshot_interval=0.0005), "--out", str(out), "--quiet",
                     preexec_fn=_file_size_limit(1_000_000))
    _, err = proc.communicate(timeout=300)
    assert proc.returncode == 4, err
    ours = [line for line in err.splitlines() if not line.startswith(("[W ", "[Taichi]"))]   # not Taichi's log
    assert "File too large" in err and "Traceback" not in err and len(ours) == 1, err
    from taichi_slosh.output.results import open_results, read_snapshots
    with open_results(out / "results.h5") as f:
        assert f.attrs["status"].startswith("interrupted: results could not grow")
        snaps = read_snapshots(f)
        assert 5 <= len(snaps) < 200
        for snap in snaps:
            assert np.all(np.isfinite(snap["density"]))


# --------------------------------------------------------------------------- soak

def test_the_soak_measure_reports_a_short_run(tmp_path):
    from taichi_slosh.registry import load_case
    from taichi_slosh.stability import soak
    s = soak(load_case(tiny_case(tmp_path, t_end=0.05)), check_every=0.02)
    assert s.status == "finished" and s.reached == pytest.approx(0.05) and s.steps > 10
    assert s.particles_lost == 0 and abs(s.volume_drift) < 1e-3 and s.consistency["particles"] > 0
    assert s.particle_pressure[1] > 500    # Pa, about rho g h at the bottom of the 0.1 m fill
