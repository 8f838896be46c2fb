"""Struct types whose `float` members follow the run's precision.

ti.types.struct fixes `float` when the type is made, and before ti.init that is f32: a
solver module imported before the first Simulation (a script's or a test file's import)
carried f32 pair sums and frame values into an f64 run, silently. So the solver's struct
types are made here, from their members as written, and remade in place at each
initialisation (runtime.init_taichi), before any kernel that uses them is compiled.
"""
from __future__ import annotations

from taichi.lang.matrix import MatrixType
from taichi.lang.struct import StructType
import taichi as ti

_made: list[tuple[StructType, dict]] = []   # in the order made: a struct's struct members first


def vector(n: int) -> tuple:
    """A member: an n-vector of the run's float."""
    return ("vector", n)


def matrix(n: int, m: int) -> tuple:
    """A member: an n x m matrix of the run's float."""
    return ("matrix", n, m)


def _member(spec):
    if isinstance(spec, tuple) and spec[0] == "vector":
        return ti.types.vector(spec[1], float)
    if isinstance(spec, tuple) and spec[0] == "matrix":
        return ti.types.matrix(spec[1], spec[2], float)
    if isinstance(spec, MatrixType):
        raise TypeError("a vector or matrix member is written vector(n) or matrix(n, m), so that it follows "
                        "the precision")
    return spec   # float (cooked by Taichi), an integer type, or a struct made here


def _cooked(members: dict) -> dict:
    return {name: _member(spec) for name, spec in members.items()}


def struct(**members) -> StructType:
    """ti.types.struct(**members), with vector(n) and matrix(n, m) for the float ones."""
    made = StructType(**_cooked(members))
    _made.append((made, members))
    return made


def remake() -> None:
    """Remake every struct type for Taichi's current default float, in place, so that the
    modules' names and the structs nested in others stay the same objects."""
    for made, members in _made:
        StructType.__init__(made, **_cooked(members))
