"""Taichi's front end as the simulator sets it up (runtime.init_taichi)."""
import ast
import os

import pytest
import taichi as ti

from taichi_slosh.runtime import OFFLINE_CACHE_BYTES, ensure_taichi


def test_source_lines_from_the_code_are_inspects_for_every_solver_function():
    """Every function and method of the package and of Taichi's matrix operations (which the
    kernels call), decorated or not, nested classes included: the same first line and the
    same lines, less inspect's trailing comment lines."""
    import importlib
    import inspect
    import pkgutil

    import taichi_slosh
    from taichi_slosh.runtime import _function_blocks, _source_lines_from_code

    def unwrapped(f):
        f = getattr(f, "__func__", f)
        while True:   # a ti.func's Func, a wrapper's __wrapped__ (Taichi's preconditions on a pyfunc)
            inner = getattr(getattr(f, "func", None), "func", None) or getattr(f, "__wrapped__", None)
            if inner is None or inner is f:
                return f
            f = inner

    fast = _source_lines_from_code(lambda f: None)
    checked = taichis = 0
    names = [info.name for info in pkgutil.walk_packages(taichi_slosh.__path__, "taichi_slosh.")
             if not info.name.endswith("__main__")]
    for name in names + ["taichi.lang.matrix_ops"]:
        module = importlib.import_module(name)
        owners = [module] + [c for c in vars(module).values() if inspect.isclass(c) and c.__module__ == name]
        for owner in owners:
            for value in vars(owner).values():
                f = unwrapped(value)
                if not inspect.isfunction(f) or f.__module__ != name or f.__code__.co_filename != module.__file__:
                    continue   # not from this file (a dataclass's generated methods)
                lines, start = inspect.getsourcelines(f)
                while lines[-1].strip().startswith("#") or not lines[-1].strip():
                    lines = lines[:-1]
                assert fast(f) == (lines, start), f.__qualname__
                first, last = _function_blocks(module.__file__)[1][start]   # Python 3.10's way
                assert (first, last) == (start, start + len(lines) - 1), f.__qualname__
                checked += 1
                taichis += name.startswith("taichi.")
    assert checked > 400 and taichis > 20, (checked, taichis)


def test_the_offline_cache_keeps_a_gigabyte_of_kernels():
    """Taichi's 100 MB default evicted yesterday's step kernels (about 1 MB each)."""
    ensure_taichi()
    limit = ti.lang.impl.current_cfg().offline_cache_max_size_of_files
    if "TI_OFFLINE_CACHE_MAX_SIZE_OF_FILES" in os.environ:
        assert limit == int(os.environ["TI_OFFLINE_CACHE_MAX_SIZE_OF_FILES"])
    else:
        assert limit == OFFLINE_CACHE_BYTES >= 10 * 100 * 1024**2


def test_memoised_source_positions_are_taichis_own_text():
    ensure_taichi()
    from taichi.lang.ast import ast_transformer_utils
    context = ast_transformer_utils.ASTTransformerContext
    assert context._memoised
    position = context.taichi_get_pos_info

    class Func:   # what get_pos_info reads of the function being built
        func = test_memoised_source_positions_are_taichis_own_text

    src = ["def f(x):", "    for i in range(3):", "        x = x + i * 2  # a comment", "    return x"]
    ctx = context.__new__(context)
    ctx.file, ctx.lineno_offset, ctx.indent, ctx.func, ctx.src = "f.py", 10, 0, Func, src
    tree = ast.parse("\n".join(src))
    nodes = [n for n in ast.walk(tree) if isinstance(n, (ast.stmt, ast.expr))]
    assert len(nodes) > 8
    for node in nodes:
        full = position(ctx, node)
        # while building: Taichi's first line (file, line, function), for the IR's debug info
        assert context.get_pos_info(ctx, node) == full.splitlines(keepends=True)[0]
        try:
            raise ValueError("a failed build")
        except ValueError:   # reporting an error: Taichi's own text, the second time from the memo
            first = context.get_pos_info(ctx, node)
            assert first == full
            assert context.get_pos_info(ctx, node) is first


@ti.kernel
def _adds_a_vector_to_a_scalar() -> ti.f64:
    v = ti.Vector([1.0, 2.0])
    s = 0.0
    s += v @ v.transpose()   # a matrix into a scalar
    return s


def test_a_compile_error_still_names_the_file_line_and_source():
    ensure_taichi()
    with pytest.raises(Exception) as error:
        _adds_a_vector_to_a_scalar()
    message = str(error.value)
    assert "test_runtime.py" in message
    assert "s += v @ v.transpose()" in message


def test_the_field_loader_fills_every_field_exactly_in_one_launch():
    ensure_taichi()
    import numpy as np
    from taichi_slosh.solver.loading import FieldLoader
    ids, points, level = ti.field(ti.i32, 5), ti.Vector.field(2, float, 3), ti.field(float, 4)
    loader = FieldLoader()
    loader.put(ids, [0, 1, -7, 2**31 - 1, 123456789])
    loader.put(points, [[0.1, -2.5], [1e-300, 3.0], [np.pi, np.e]])
    loader.fill(level, 1000.25)
    with pytest.raises(ValueError, match=r"\(3, 2\) values expected"):
        loader.put(points, np.zeros((2, 3)))
    loader.load()
    assert ids.to_numpy().tolist() == [0, 1, -7, 2**31 - 1, 123456789]
    assert (points.to_numpy() == np.array([[0.1, -2.5], [1e-300, 3.0], [np.pi, np.e]])).all()
    assert (level.to_numpy() == 1000.25).all()


def test_a_simulation_compiles_two_kernels_to_its_first_step(monkeypatch):
    """The set-up's loader and the step: the probes' points go through the loader, and the
    starting centre of mass comes from the set-up's arrays (a from_numpy or to_numpy compiles a
    kernel, 20-30 ms of a warm start apiece)."""
    from taichi.lang import kernel_impl
    from taichi_slosh import Simulation
    from helpers import surge_case
    compiled = []
    materialize = kernel_impl.Kernel.materialize

    def counted(self, *args, **kwargs):
        compiled.append(self.func.__name__)
        return materialize(self, *args, **kwargs)

    monkeypatch.setattr(kernel_impl.Kernel, "materialize", counted)
    case = surge_case()
    assert {p.kind for p in case.probes} == {"wave_gauge", "pressure"}
    sim = Simulation(case)
    sim.step()
    assert sorted(set(compiled)) == ["_copy", "advance"]
    sim = Simulation(case)   # the start's centre of mass, from the fields (after the set-up's zero-length steps)
    assert sim.centre_of_mass() == pytest.approx(sim._centre0, abs=1e-12)


def test_the_class_body_test_is_taichis_own():
    """runtime._inside_class reads the line as Taichi does, without inspect's module search."""
    ensure_taichi()
    from taichi.lang import kernel_impl
    from taichi_slosh import runtime
    answers = []

    def probe(f):   # as ti.func calls it: three frames up is the scope of the class statement
        answers.append((runtime._inside_class(3), kernel_impl.taichis_inside_class(3)))
        return f

    @probe
    def free():
        pass

    class Plain:
        @probe
        def method(self):
            pass

    @ti.data_oriented
    class Oriented:
        @probe
        def method(self):
            pass

    @ti.data_oriented
    class Stacked:
        @probe
        @staticmethod
        def method():
            pass

    assert [ours == taichis for ours, taichis in answers] == [True] * 4
    assert [taichis for _, taichis in answers] == [False, True, True, True]


STRUCT_PRECISION_SCRIPT = """
import importlib, json, pkgutil, sys
import numpy as np
from taichi.lang.struct import StructType
import taichi_slosh, taichi_slosh.solver
from taichi_slosh.runtime import init_taichi
sys.path.insert(0, sys.argv[1])
from helpers import surge_case

modules = [importlib.import_module(info.name)   # every solver module, before Taichi's initialisation
           for info in pkgutil.walk_packages(taichi_slosh.solver.__path__, "taichi_slosh.solver.")]

def float_members():
    def leaves(t):
        for member in t.members.values():
            if isinstance(member, StructType):
                yield from leaves(member)
            else:
                yield str(getattr(member, "dtype", member))
    kinds = {}
    for module in modules:
        for name, value in vars(module).items():
            if isinstance(value, StructType):
                kinds[module.__name__ + "." + name] = sorted({d for d in leaves(value) if d.startswith("f")})
    return kinds

sim = taichi_slosh.Simulation(surge_case(dx=0.08, t_end=0.05))
sim.run()
np.save(sys.argv[2], sim.positions())
print(json.dumps({"f64": float_members()}))
init_taichi("f32")
print(json.dumps({"f32": float_members()}))
"""


def test_the_solver_struct_types_take_the_runs_precision_when_imported_before_taichi(tmp_path):
    """A script that imports the solver before its first Simulation (as pytest's collection
    does) got f32 pair sums and frame values in an f64 run; its positions now match this
    process's to the bit, and a re-initialisation for f32 makes the types f32."""
    import json
    import subprocess
    import sys

    import numpy as np
    import taichi_slosh as ts
    from helpers import surge_case

    script = tmp_path / "imports_first.py"
    script.write_text(STRUCT_PRECISION_SCRIPT)
    out = subprocess.run([sys.executable, str(script), os.path.dirname(__file__), str(tmp_path / "x.npy")],
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-3000:]
    kinds = {}
    for line in out.stdout.splitlines():
        if line.startswith("{"):
            kinds.update(json.loads(line))
    assert len(kinds["f64"]) >= 10, kinds
    assert all(v == ["f64"] for v in kinds["f64"].values()), kinds["f64"]
    assert all(v == ["f32"] for v in kinds["f32"].values()), kinds["f32"]

    sim = ts.Simulation(surge_case(dx=0.08, t_end=0.05))
    sim.run()
    np.testing.assert_array_equal(np.load(tmp_path / "x.npy"), sim.positions())
