"""The README's two commands: what they install is what the suite needs, and CI runs the
test line itself."""
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib


def block_after(heading: str) -> str:
    text = (ROOT / "README.md").read_text()
    section = text.split(f"## {heading}", 1)[1]
    return re.search(r"```bash\n(.*?)\n```", section, re.S).group(1)


def test_the_two_commands_set_up_a_fresh_venv_and_ci_runs_the_test_line():
    run, test = block_after("Install and run"), block_after("Run the tests")
    for line in (run, test):
        assert line.startswith("python3 -m venv .venv && . .venv/bin/activate && pip install -e ")
    assert run.endswith("&& python -m taichi_slosh pitch")
    assert '.[test]"' in test and test.endswith("&& python -m pytest -q tests")
    ci = subprocess.run(["bash", str(ROOT / ".ci" / "run"), "--print"], capture_output=True, text=True)
    assert ci.returncode == 0 and ci.stdout.strip() == test
    extras = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["optional-dependencies"]["test"]
    assert {e.split(">")[0].split("=")[0] for e in extras} >= {"pytest", "vtk"}
