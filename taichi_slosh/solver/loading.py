"""The solver's fields filled from numpy at set-up, in one kernel launch.

Taichi's `field.from_numpy` compiles a kernel for each field it fills (15-25 ms apiece with a
warm offline cache, more when cold), and a solver fills about fifteen: a sixth of a warm
start. `FieldLoader` packs every array into one f64 buffer (exact for the i32 and f32
fields too) and copies it out with one kernel.
"""
import numpy as np
import taichi as ti


@ti.data_oriented
class FieldLoader:
    def __init__(self):
        self._plan = []     # (field, offset, count, width): width 0 for a scalar field
        self._chunks = []
        self._size = 0

    def put(self, field, values) -> None:
        """Fill `field` (a 1D scalar or vector field) with `values` at `load()`."""
        width = field.n if hasattr(field, "n") else 0
        shape = field.shape + ((width,) if width else ())
        a = np.asarray(values, dtype=np.float64)
        if a.shape != shape:
            raise ValueError(f"FieldLoader: {shape} values expected for the field, got {a.shape}")
        self._plan.append((field, self._size, shape[0], width))
        self._chunks.append(a.ravel())
        self._size += a.size

    def fill(self, field, value: float) -> None:
        self.put(field, np.full(field.shape, value))

    def load(self) -> None:
        if self._plan:
            self._copy(np.concatenate(self._chunks))
        self._plan, self._chunks, self._size = [], [], 0

    @property
    def _longest(self) -> int:
        """The most values of one field."""
        return max(count for _, _, count, _ in self._plan)

    @ti.kernel
    def _copy(self, buffer: ti.types.ndarray(dtype=ti.f64, ndim=1)):
        # one loop for every field: a loop each made a task each, and their code was most of
        # this kernel's launch (120-150 ms of a warm start, against 20 ms for a small kernel)
        for i in range(ti.static(self._longest)):
            for k in ti.static(range(len(self._plan))):
                field, offset, count, width = ti.static(self._plan[k])
                if i < count:
                    if ti.static(width):
                        for c in ti.static(range(width)):
                            field[i][c] = ti.cast(buffer[offset + i * width + c], field.dtype)
                    else:
                        field[i] = ti.cast(buffer[offset + i], field.dtype)
