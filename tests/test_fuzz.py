"""Fuzzed case files (tools/fuzz.py has the generator and runs thousands): each is refused
with one line naming a field, or runs 20 steps with no crash, no NaN and no particle lost.
Validation is cheap, so 50 files are checked; each accepted file that runs compiles its own
kernels (seconds), so only the first RUNS of them run."""
import os
import sys

from hypothesis import HealthCheck, given, settings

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
