"""Taichi's one initialisation per process, shared by the simulation and the renderers."""
from __future__ import annotations

import functools
import linecache
import os
import sys
import types
import warnings

ARCHS = ("cpu", "cuda", "vulkan", "gpu")
# Taichi's offline cache holds 100 MB by default and drops its least recently used quarter
# when it is over. A step kernel is about 1 MB, one per case, resolution and preset, and
# one run of the test suite writes 60 MB (750 kernels, 43 of them steps), so a case run the
# day before started cold (5 s, not 1.8 s: docs/benchmarks.md).
# TI_OFFLINE_CACHE_MAX_SIZE_OF_FILES still overrides it.
OFFLINE_CACHE_BYTES = 1 << 30
_config = {"current": None}


def init_taichi(precision: str = "f64", arch: str = "cpu") -> None:
    """Initialise Taichi for (precision, arch). A later call with other settings
    re-initialises it, which invalidates every Simulation built before. The solver's struct
    types are remade for the precision (solver/structs.py): Taichi fixes `float` when a
    type is made, and a solver module may have been imported before."""
    import taichi as ti
    config = (precision, arch)
    if _config["current"] == config:
        return
    if arch not in ARCHS:
        raise ValueError(f"arch: must be one of {', '.join(ARCHS)}, got {arch!r}")
    if _config["current"] is not None:
        warnings.warn(f"re-initialising Taichi for {config}; earlier Simulations are invalid")
        ti.reset()
    # cfg_optimization: Taichi's store forwarding over a whole offloaded task grows faster than
    # the task, and the step is one task (solver/loops.py, PhasedLoop): with it, the step took
    # 30 s to compile cold, against 8-11 s without, at the same speed (LLVM forwards as much)
    cache = {} if "TI_OFFLINE_CACHE_MAX_SIZE_OF_FILES" in os.environ else \
        {"offline_cache_max_size_of_files": OFFLINE_CACHE_BYTES}
    ti.init(arch=getattr(ti, arch), default_fp=ti.f64 if precision == "f64" else ti.f32,
            offline_cache=True, log_level=ti.WARN, cfg_optimization=False, **cache)
    from .solver import structs
    structs.remake()
    _memoise_front_end()
    _config["current"] = config


def _memoise_front_end() -> None:
    """Taichi 1.7 turns a kernel's Python into IR before it looks in the offline cache, and
    re-reads and re-parses every ti.func at each of its call sites. Under cProfile, 0.85 s of
    the 2.9 s that `pitch` takes to build and step once with a warm cache went into the source
    excerpt written for every AST node (16,000 of them, a TextWrapper each), and more into
    re-reading the same sources. The same function and node always give the same text, so
    both are memoised here: the IR, the offline cache key and the error messages are
    unchanged, and the warm start falls by a fifth (docs/benchmarks.md). A source file
    edited after its first compile in this process is not re-read (Taichi keeps the kernels
    compiled from it anyway). And the excerpt is only written for an error's message: Taichi
    asks for every node's position before it builds the node, for the debug info of its IR,
    and there the first line (file, line, function) is kept; when a build fails it asks again
    from within its handler, and gets the excerpt (0.15-0.2 s of a 1.9 s warm start). The
    test of whether a ti.func is a method (`_inside_class`) is replaced too. Skipped on any
    other Taichi layout."""
    try:
        from taichi.lang import kernel_impl
        from taichi.lang.ast import ast_transformer_utils
        context = ast_transformer_utils.ASTTransformerContext
        context.get_pos_info, kernel_impl.getsourcelines, kernel_impl.getsourcefile, kernel_impl.textwrap
        kernel_impl._inside_class, kernel_impl._KERNEL_CLASS_STACKFRAME_STMT_RES
    except (ImportError, AttributeError):
        return
    if getattr(context, "_memoised", False):
        return
    position = context.get_pos_info
    positions = {}

    def get_pos_info(self, node):
        if sys.exc_info()[0] is None:   # building, not reporting an error (Builder.__call__)
            return f'File "{self.file}", line {node.lineno + self.lineno_offset}, in {self.func.func.__name__}:\n'
        body = getattr(node, "body", None)
        key = (self.file, self.lineno_offset, self.indent, self.func.func.__name__, type(node).__name__,
               node.lineno, node.end_lineno, node.col_offset, node.end_col_offset,
               body[0].lineno if isinstance(body, list) and body else None)
        info = positions.get(key)
        if info is None:
            info = positions[key] = position(self, node)
        return info

    lines = functools.lru_cache(maxsize=None)(_source_lines_from_code(kernel_impl.getsourcelines))

    def source_lines(function):
        src, start = lines(function)
        return list(src), start   # a copy: the caller rewrites its lines

    taichis_source_file = kernel_impl.getsourcefile

    @functools.lru_cache(maxsize=None)
    def source_file(function):
        path = getattr(getattr(function, "__code__", None), "co_filename", "")
        return path if path.endswith(".py") and os.path.isfile(path) else taichis_source_file(function)

    context.get_pos_info = get_pos_info
    context.taichi_get_pos_info = position
    kernel_impl.taichis_inside_class = kernel_impl._inside_class
    kernel_impl._inside_class = _inside_class
    kernel_impl.getsourcefile = source_file
    kernel_impl.getsourcelines = source_lines
    kernel_impl.textwrap = types.SimpleNamespace(fill=functools.lru_cache(maxsize=None)(kernel_impl.textwrap.fill),
                                                 dedent=functools.lru_cache(maxsize=None)(kernel_impl.textwrap.dedent))
    context._memoised = True


def _inside_class(level_of_class_stackframe):
    """Taichi's test, at each ti.func's decoration, of whether the frame that many levels up
    runs a class body: whether the line it runs starts `class` or `@...data_oriented`. Taichi
    reads that line with inspect.getframeinfo, which searches every module for the frame's
    file (30-60 ms for the solver's 140 functions); the line is the file's, from linecache."""
    from taichi.lang.kernel_impl import _KERNEL_CLASS_STACKFRAME_STMT_RES
    try:
        frame = sys._getframe(level_of_class_stackframe)
        line = linecache.getline(frame.f_code.co_filename, frame.f_lineno).strip()
    except ValueError:   # fewer frames than that
        return False
    return any(pattern.match(line) for pattern in _KERNEL_CLASS_STACKFRAME_STMT_RES)


def _last_line(code) -> int:
    """The last source line of a code object's statements, nested functions and
    comprehensions included (Python 3.11's instruction positions)."""
    last = code.co_firstlineno
    for _, end, _, _ in code.co_positions():
        if end is not None and end > last:
            last = end
    for const in code.co_consts:
        if isinstance(const, types.CodeType):
            last = max(last, _last_line(const))
    return last


@functools.lru_cache(maxsize=None)
def _function_blocks(path: str) -> tuple:
    """Python 3.10: a source file's lines, and for each function in it the (first, last) line
    of its source, decorators included, keyed by the first: one parse per file."""
    import ast
    lines = linecache.getlines(path)
    blocks = {}
    for node in ast.walk(ast.parse("".join(lines))):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            first = min([node.lineno] + [d.lineno for d in node.decorator_list])
            blocks[first] = (first, node.end_lineno)
    return lines, blocks


def _source_lines_from_code(fallback):
    """inspect.getsourcelines for a function defined in a .py file, from its code object's
    line numbers: inspect tokenizes the file up to each function (0.06 s of a warm start for
    the step's 100 functions) and searches every module for it (0.05 s), and parsing each
    file instead took 60 ms for the step's 18. The first line is the code's (its first
    decorator's) and the last that of its last statement, so the lines are inspect's less
    any comment lines after the last statement. (Python keeps a position for every statement
    that can run, PEP 626, so only unreachable code at the end could be left out, which
    changes nothing.) Python 3.10 has no end lines in its code objects and parses the file.
    Anything else goes to `fallback`."""
    def source_lines(function):
        code = getattr(function, "__code__", None)
        path = getattr(code, "co_filename", "")
        if path.endswith(".py") and os.path.isfile(path):
            if hasattr(code, "co_positions"):
                lines = linecache.getlines(path)
                first, last = code.co_firstlineno, _last_line(code)
                if 0 < first <= last <= len(lines):
                    return lines[first - 1:last], first
            else:
                try:
                    lines, blocks = _function_blocks(path)
                except (OSError, SyntaxError, ValueError):
                    blocks = {}
                block = blocks.get(code.co_firstlineno)
                if block is not None:
                    return lines[block[0] - 1:block[1]], block[0]
        return fallback(function)
    return source_lines


def ensure_taichi(precision: str = "f64") -> None:
    """Initialise Taichi on the CPU unless something already did (a renderer made before
    any Simulation)."""
    if _config["current"] is None:
        init_taichi(precision, "cpu")
