"""Taichi's front end as the simulator sets it up (runtime.init_taichi)."""
import ast

import pytest
import taichi as ti

from taichi_slosh.runtime import ensure_taichi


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
