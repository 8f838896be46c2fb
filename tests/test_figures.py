"""Paper-style figures from a results file: a hand-made fixture in the results layout, and
a short real run written by ResultsWriter."""
import dataclasses
import json

import numpy as np
import pytest

import taichi_slosh as ts

h5py = pytest.importorskip("h5py")
Image = pytest.importorskip("PIL.Image")

ALL = {"wave_height.png", "pressure.png", "velocity.png", "pressure_field.png", "particles.png"}


def write_results(path, case, snapshot_times=(0.0, 0.1, 0.2, 0.3, 0.4, 0.5), probes=True,
                  with_case=True):
    """A small results file in the layout of taichi_slosh/output/results.py."""
    dx = case.numerics.dx
    depth = case.fluid_blocks[0].height
    xs, ys = np.meshgrid(np.arange(dx / 2, case.tank.length, dx), np.arange(dx / 2, depth, dx))
    pos0 = np.column_stack([xs.ravel(), ys.ravel()])
    rho, g = case.fluid.density, case.fluid.gravity
    rng = np.random.default_rng(0)
    with h5py.File(path, "w") as f:
        if with_case:
            f.attrs["case"] = json.dumps(dataclasses.asdict(case))
        f.attrs["version"] = ts.__version__
        f.attrs["status"] = "finished"
        f.attrs["stats"] = json.dumps({"steps": 10})
        if probes:
            t = np.arange(0.0, 0.5 + 1e-9, 0.01)
            for p in case.probes:
                grp = f.create_group(f"probes/{p.name}")
                grp.attrs.update(kind=p.kind, x=p.x, y=p.y)
                grp["t"] = t
                grp["value"] = (0.002 * np.sin(4.34 * t) if p.kind == "wave_gauge"
                                else rho * g * (depth - p.y) * (1 + 0.1 * np.sin(4.34 * t)))
        for k, ts_ in enumerate(snapshot_times):
            grp = f.create_group(f"snapshots/{k:05d}")
            grp.attrs["t"] = ts_
            tilt = 0.05 * np.sin(4.34 * ts_) * (pos0[:, 0] - case.tank.length / 2)
            pos = pos0 + np.column_stack([np.zeros(len(pos0)), tilt * pos0[:, 1] / depth])
            grp["position"] = pos
            grp["velocity"] = np.column_stack([np.full(len(pos), 0.05 * np.cos(4.34 * ts_)),
                                               0.01 * rng.standard_normal(len(pos))])
            grp["pressure"] = rho * g * (depth - pos[:, 1])
            grp["density"] = np.full(len(pos), rho)
        L, H = case.tank.length, case.tank.height
        s = np.linspace(0, 1, 60)
        ring = np.concatenate([np.column_stack([s * L, np.full_like(s, -dx / 2)]),
                               np.column_stack([np.full_like(s, -dx / 2), s * H]),
                               np.column_stack([np.full_like(s, L + dx / 2), s * H])])
        f["walls/position"] = ring
        f["walls/kind"] = np.zeros(len(ring), np.int32)
    return path


@pytest.fixture
def pitch_case():
    case = ts.load_case("pitch")
    case.numerics.dx = 0.005
    return case


def check_pngs(paths, names):
    assert {p.name for p in paths} == names
    for p in paths:
        with Image.open(p) as im:
            assert im.format == "PNG" and im.size[0] > 200 and im.size[1] > 100


def test_plot_results_writes_each_figure(tmp_path, pitch_case):
    from taichi_slosh.output.figures import plot_results
    path = write_results(tmp_path / "results.h5", pitch_case)
    paths = plot_results(path)
    assert all(p.parent == tmp_path / "figures" for p in paths)
    check_pngs(paths, ALL)


def test_plot_results_out_dir_and_times(tmp_path, pitch_case):
    from taichi_slosh.output.figures import plot_results
    path = write_results(tmp_path / "results.h5", pitch_case)
    paths = plot_results(path, tmp_path / "figs", times=[0.1, 0.42])
    check_pngs(paths, ALL)
    assert all(p.parent == tmp_path / "figs" for p in paths)


def test_pick_nearest_snapshots():
    from taichi_slosh.output.figures import _pick, _Snapshot
    snaps = [_Snapshot(t, None, None, None) for t in (0.0, 0.1, 0.2, 0.3, 0.4, 0.5)]
    assert [s.t for s in _pick(snaps, [0.12, 0.11, 0.48], 4)] == [0.1, 0.5]
    default = [s.t for s in _pick(snaps, None, 4)]
    assert len(default) == 4 and default[0] > 0 and default[-1] == 0.5
    assert [s.t for s in _pick(snaps[:1], None, 4)] == [0.0]
    assert _pick([], None, 4) == []


def test_theory_curve_is_drawn_when_it_applies(tmp_path, pitch_case, monkeypatch):
    from taichi_slosh.output import figures
    calls = []

    def fake(case, x, t):
        calls.append((case.name, x))
        return None if x > 0.3 else 0.001 * np.sin(np.asarray(t))
    monkeypatch.setattr(figures, "wave_elevation", fake)
    path = write_results(tmp_path / "results.h5", pitch_case)
    figures.plot_results(path, tmp_path / "out")
    gauges = sorted(p.x for p in pitch_case.probes if p.kind == "wave_gauge")
    assert sorted(x for _, x in calls) == gauges
    assert all(name == "pitch" for name, _ in calls)


def test_real_theory_on_the_pitch_case(pitch_case):
    from taichi_slosh.output.figures import _theory
    t = np.linspace(0, 1, 11)
    eta = _theory(pitch_case, 0.05, t)
    assert eta is not None and eta.shape == t.shape and np.isfinite(eta).all()


def test_partial_files(tmp_path, pitch_case):
    """No probes, one snapshot, no case record: the figures that can be drawn are."""
    from taichi_slosh.output.figures import plot_results
    path = write_results(tmp_path / "r.h5", pitch_case, snapshot_times=(0.2,), probes=False,
                         with_case=False)
    check_pngs(plot_results(path, tmp_path / "o"), {"velocity.png", "pressure_field.png", "particles.png"})
    empty = tmp_path / "empty.h5"
    with h5py.File(empty, "w"):
        pass
    assert plot_results(empty, tmp_path / "e") == []
    with pytest.raises(FileNotFoundError):
        plot_results(tmp_path / "missing.h5")


def test_case_record_round_trip(pitch_case):
    from taichi_slosh.output.results import case_from_json, case_to_json
    case = case_from_json(case_to_json(pitch_case))
    assert case.name == "pitch"
    assert case.tank == pitch_case.tank
    assert case.motion.pitch.amplitude == pytest.approx(pitch_case.motion.pitch.amplitude)
    assert tuple(case.motion.centre) == pytest.approx(tuple(pitch_case.motion.centre))
    assert case.numerics.dx == pitch_case.numerics.dx
    assert case.features == pitch_case.features


def short_real_run(path, t_end, snapshot_interval, during=None):
    """A coarse still tank written by ResultsWriter to `path`; during(sim) before it closes."""
    from taichi_slosh.output import results
    case = ts.load_case("hydrostatic")
    case.numerics.dx = 0.05
    case.numerics.snapshot_interval = snapshot_interval
    sim = ts.Simulation(case)
    writer = results.ResultsWriter(str(path), sim)
    sim.listeners.append(writer)
    try:
        sim.advance_to(t_end)
        if during is not None:
            during(sim)
    finally:
        writer.close("finished", sim.stats())
    return sim


def test_figures_from_a_short_real_run(tmp_path):
    from taichi_slosh.output.figures import plot_results
    short_real_run(tmp_path / "results.h5", 0.03, 0.01)
    check_pngs(plot_results(tmp_path / "results.h5", tmp_path), ALL)


def test_probe_samples_wait_for_their_write_but_none_is_lost(tmp_path, monkeypatch):
    """Probe samples are written at most every PROBE_WRITE_INTERVAL_S of wall time; close()
    writes those still waiting, so the file holds every sample the run took."""
    from taichi_slosh.output import results
    monkeypatch.setattr(results, "PROBE_WRITE_INTERVAL_S", 1e9)
    path = tmp_path / "results.h5"

    def first_sample_only(sim):
        with results.open_results(path) as f:
            assert len(f["probes/bottom/t"]) == 1

    sim = short_real_run(path, 0.05, 0.0, during=first_sample_only)
    t, p = sim.probe("bottom")
    assert len(t) >= 5
    with h5py.File(path, "r") as f:
        assert np.array_equal(f["probes/bottom/t"][:], t) and np.array_equal(f["probes/bottom/value"][:], p)


def test_a_record_from_before_the_kernel_switch_resumes_on_the_cubic_spline(pitch_case):
    """Results and checkpoints written before features.kernel existed ran the cubic spline; a
    resume must not switch such a run to the Wendland kernel halfway."""
    import json
    from taichi_slosh.output.results import case_from_json, case_to_json
    record = json.loads(case_to_json(pitch_case))
    assert case_from_json(json.dumps(record)).features.kernel == pitch_case.features.kernel == "wendland_c2"
    del record["features"]["kernel"]
    record["numerics"]["h_factor"] = 1.3   # as every record then stored it
    old = case_from_json(json.dumps(record))
    assert old.features.kernel == "cubic_spline" and old.h_factor == 1.3
