"""Fuzzed case files (tools/fuzz.py has the generator and runs thousands): each is refused
with one line naming a field, or runs 20 steps with no crash, no NaN and no particle lost.
Validation is cheap, so 50 files are checked; each accepted file that runs compiles its own
kernels (seconds), so only the first RUNS of them run."""
import os
import sys

import pytest
from hypothesis import HealthCheck, given, settings

from taichi_slosh.output.safety import OutputRefused
from taichi_slosh.settings import CaseError

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tools"))
import fuzz  # noqa: E402

RUNS = 3
outcomes = []


@settings(max_examples=50, derandomize=True, database=None, deadline=None,
          suppress_health_check=list(HealthCheck))
@given(fuzz.case_dicts())
def test_a_fuzzed_case_file_is_refused_with_its_field_or_runs_clean(data):
    outcome = fuzz.check_case_text(fuzz.to_toml(data), run=outcomes.count("ran") < RUNS)
    outcomes.append(outcome)


def test_the_fuzzed_files_both_refuse_and_run():
    # runs after the property (file order): it saw both kinds of file
    assert outcomes.count("refused") >= 10 and outcomes.count("ran") >= 1, outcomes


def test_the_toml_writer_round_trips():
    import tomllib
    data = {"name": "水位 \"q\"\n", "tank": {"length": float("inf"), "a b": [1, 2.5]},
            "probe": [{"name": "a", "x": -0.0}, {"name": "b", "x": 1e300}]}
    back = tomllib.loads(fuzz.to_toml(data))
    assert back["name"] == data["name"] and back["tank"] == data["tank"] and back["probe"] == data["probe"]


BASE = {"tank": {"length": 0.4, "height": 0.3}, "fluid_block": [{"height": 0.1}],
        "numerics": {"dx": 0.01, "t_end": 0.1}}


def with_(**sections):
    return {**BASE, **sections}


# what the fuzzer found (x_min, kind, preset, tank.height, the quoted key) and what reading the
# validation for it showed (the rest): each crashed the validation with a traceback, or was
# accepted with a value no run can use (NaN, inf, c = 0, a doubled fill, inf bytes to write)
FOUND = [
    (with_(fluid_block=[{"height": 0.1, "x_min": "left"}]), "fluid_block[0].x_min"),   # TypeError in <=
    (with_(probe=[{"name": "p", "kind": ["pressure"], "x": 0.1}]), "probe[0].kind"),    # unhashable
    (with_(features={"preset": ["delta"]}), "features.preset"),                         # unhashable
    (with_(features="consistent"), "features"),                                         # .get on a str
    (with_(motion=[1]), "motion"),
    (with_(motion={"surge": {"amplitude": [0.01], "period": 1.0}}), "motion.surge.amplitude"),
    (with_(motion={"surge": {"amplitude": 0.01, "period": 1.0, "phase_deg": float("nan")}}),
     "motion.surge.phase_deg"),
    (with_(motion={"centre": [float("inf"), 0.0], "pitch": {"amplitude_deg": 5.0, "period": 1.0}}),
     "motion.centre[0]"),
    (with_(motion={"surge": {"amplitude": 0.01, "period": 1e-300}}), "motion.surge.period"),
    (with_(tank={"length": 1.0, "height": 3.2e155}, fluid_block=[{"height": 8.1e154}],
           numerics={"dx": 1.3407807929942597e154, "t_end": 1.0}), "tank.height"),       # OverflowError
    (with_(numerics={"dx": 1e-300, "t_end": 0.1}), "numerics.dx"),
    (with_(numerics={"dx": 0.01, "t_end": 0.1, "sound_speed": 1e300}), "numerics.sound_speed"),
    (with_(fluid={"density": 1e300}), "fluid.density"),
    (with_(fluid={"gravity": 0.0}), "fluid.gravity"),                                   # c = 0: NaN at t = 0
    (with_(fluid_block=[{"height": 0.1}, {"height": 0.08, "x_min": 0.2}]), "fluid_block[1]"),   # doubled liquid
    (with_(tank={"length": 0.4, "height": 0.3, "a b": 1}), "tank.'a b'"),
    (with_(numerics={"dx": 0.01, "t_end": 0.1, "snapshot_interval": 1e-300}),             # every step
     "numerics.snapshot_interval"),
    (with_(numerics={"dx": 0.01, "t_end": 1e6, "snapshot_interval": 1e-6}), "--out"),     # 1e13 bytes
]


@pytest.mark.parametrize("data, field", FOUND, ids=[f for _, f in FOUND])
def test_what_the_fuzzer_found_is_refused_with_its_field(tmp_path, data, field):
    path = tmp_path / "case.toml"
    path.write_text(fuzz.to_toml(data), encoding="utf-8")
    with pytest.raises((CaseError, OutputRefused)) as e:
        fuzz.validated_case(str(path), str(tmp_path / "out"))
    message = str(e.value)
    assert message.startswith(field) and "\n" not in message, message
    fuzz.check_refusal(e.value)
