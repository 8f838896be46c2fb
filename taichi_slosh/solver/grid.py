"""Uniform cell grid with a counting sort (cell size = kernel support / SPAN).

Moving particles are re-binned every step and their data reordered by cell, so that a
cell's particles lie contiguously. Cells are numbered with y fastest, so each of the
2 SPAN + 1 columns of the block around a cell is one contiguous range: a neighbour search
is 5 range lookups, not 25. SPAN = 2 (cells of size h) scans 42 h^2/dx^2 candidates per
particle instead of the 61 of 2h cells. The prefix sum is a serial loop: cheap on the CPU,
and ti.algorithms.PrefixSumExecutor does not run there in Taichi 1.7.
"""
import numpy as np
import taichi as ti


SPAN = 2


@ti.data_oriented
class CellGrid:
    def __init__(self, lower, upper, support, capacity):
        self.lower = tuple(float(v) for v in lower)
        self.cell_size = float(support) / SPAN
        self.columns = 2 * SPAN + 1
        self.shape = tuple(int(np.ceil((u - l) / self.cell_size)) + 1 for l, u in zip(lower, upper))
        self.cells = self.shape[0] * self.shape[1]
        self.start = ti.field(ti.i32, shape=self.cells + 1)
        self.count = ti.field(ti.i32, shape=self.cells)
        self.cell_of = ti.field(ti.i32, shape=max(capacity, 1))
        self.order = ti.field(ti.i32, shape=max(capacity, 1))   # sorted slot -> previous index

    @ti.func
    def cell_coords(self, x):
        c = ti.cast(ti.floor((x - ti.Vector(self.lower)) / self.cell_size), ti.i32)
        return ti.max(ti.min(c, ti.Vector([self.shape[0] - 1, self.shape[1] - 1])), 0)

    @ti.func
    def cell_index(self, c):
        return c[0] * self.shape[1] + c[1]

    @ti.func
    def column_range(self, c, k):
        """Begin and end of the particles in the k-th column of the block around cell c
        (c inside the grid); an empty range outside the grid."""
        cx = c[0] + k - SPAN
        begin, end = 0, 0
        if 0 <= cx < self.shape[0]:
            low = ti.max(c[1] - SPAN, 0)
            high = ti.min(c[1] + SPAN, self.shape[1] - 1)
            begin = self.start[cx * self.shape[1] + low]
            end = self.start[cx * self.shape[1] + high + 1]
        return begin, end

    @ti.func
    def count_in(self, i, x):
        """Count particle i at x into its cell (inside the step's drift loop). `count` is
        all zero between bins, so no loop clears it."""
        k = self.cell_index(self.cell_coords(x))
        self.cell_of[i] = k
        ti.atomic_add(self.count[k], 1)

    @ti.func
    def bin_counted(self, n):
        """Fill `order` (order[slot] is the particle that goes to `slot`) from the counts of
        `count_in`, and leave `count` zero again. Serial (the step runs it on one worker):
        particles keep their relative order within a cell, so runs are bit-reproducible (a
        parallel scatter orders them by thread timing)."""
        self.start[0] = 0
        for k in range(1, self.cells + 1):
            self.start[k] = self.start[k - 1] + self.count[k - 1]
        # filling each cell from its end, in reverse, counts `count` back down to zero
        for r in range(n):
            i = n - 1 - r
            k = self.cell_of[i]
            self.count[k] -= 1
            self.order[self.start[k] + self.count[k]] = i

    def bin_static(self, points: np.ndarray, loader) -> np.ndarray:
        """Bin fixed points once (numpy); returns the order to lay them out in."""
        c = np.floor((points - np.array(self.lower)) / self.cell_size).astype(int)
        c = np.clip(c, 0, np.array(self.shape) - 1)
        key = c[:, 0] * self.shape[1] + c[:, 1]
        order = np.argsort(key, kind="stable")
        counts = np.bincount(key, minlength=self.cells)
        loader.put(self.start, np.concatenate([[0], np.cumsum(counts)]))
        return order
