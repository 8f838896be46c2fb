"""The case registry: one TOML file per case, shipped in the package (`cases/` in the repo)."""
from __future__ import annotations

import os
import sys
from importlib import resources
from pathlib import Path

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

from .settings import Case, CaseError, case_from_dict


def _case_dir() -> Path:
    try:
        d = Path(str(resources.files("taichi_slosh.cases")))
        if d.is_dir():
            return d
    except (ModuleNotFoundError, TypeError):
        pass
    return Path(__file__).resolve().parent.parent / "cases"  # a source checkout


def registry() -> dict[str, Path]:
    return {p.stem: p for p in sorted(_case_dir().glob("*.toml"))}


def list_cases() -> list[tuple[str, str]]:
    """(name, one-line description) of every registered case."""
    out = []
    for name, path in registry().items():
        with open(path, "rb") as f:
            out.append((name, tomllib.load(f).get("description", "")))
    return out


def load_case(name_or_path: str | os.PathLike) -> Case:
    """A registered case by name, or a case file by path."""
    text = str(name_or_path)
    reg = registry()
    if text in reg:
        path = reg[text]
    elif text.endswith(".toml") or os.path.sep in text:
        path = Path(text)
        if not path.is_file():
            raise CaseError(f"case: no such case file {text!r}")
    else:
        raise CaseError(f"case: unknown case {text!r} (known: {', '.join(reg)}; or give a .toml path)")
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except tomllib.TOMLDecodeError as err:
        raise CaseError(f"case file {path}: not valid TOML ({err})")
    return case_from_dict(data, name=path.stem, base_dir=str(path.resolve().parent))
