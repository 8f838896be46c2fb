# The momentum's pressure pair alone, 20k particles x 30 listed neighbours, one thread: what a pair costs
# on this CPU outside the solver (LLVM vectorises it with 4-wide gathers).
import taichi as ti, numpy as np
ti.init(arch=ti.cpu, default_fp=ti.f64, cpu_max_num_threads=1, kernel_profiler=True)
n, cap, K = 20000, 85, 30
x = ti.Vector.field(2, float, n); v = ti.Vector.field(2, float, n)
rho = ti.field(float, n); inv = ti.field(float, n); p = ti.field(float, n); m = ti.field(float, n)
L = ti.Matrix.field(2, 2, float, n); lap = ti.Vector.field(2, float, n); acc = ti.Vector.field(2, float, n)
nb = ti.field(ti.i32, (n, cap)); gf = ti.field(float, (n, cap)); cnt = ti.field(ti.i32, n)
rng = np.random.default_rng(0)
x.from_numpy(rng.random((n, 2))); v.from_numpy(rng.random((n, 2))); rho.fill(1000.); inv.fill(1e-3); p.fill(1.); m.fill(1.)
L.from_numpy(np.tile(np.eye(2), (n, 1, 1))); lap.fill(0.1)
idx = (np.arange(n)[:, None] + rng.integers(-150, 150, (n, cap))) % n
nb.from_numpy(idx.astype(np.int32)); gf.from_numpy(rng.random((n, cap))); cnt.fill(K)
h = 0.01
@ti.kernel
def mom():
    for i in range(n):
        xi, vi, ri, ii, pi, Li = x[i], v[i], rho[i], inv[i], p[i], L[i]
        a = ti.Vector.zero(float, 2)
        for k in range(cnt[i]):
            j = nb[i, k]
            xij = xi - x[j]; r2 = xij.norm_sqr(); gw = gf[i, k] * xij
            rj = rho[j]; ij = inv[j]; mj = m[j]
            a += -mj * ii * ij * (pi * (L[j] @ gw) + p[j] * (Li @ gw))
            rec = 1.0 / ((ri + rj) * (r2 + 0.01 * h * h))
            kk = 4.0 * mj * xij.dot(gw) * rec
            a += 1e-6 * kk * (vi - v[j]) - 1e-3 * kk * (lap[i] - lap[j])
        acc[i] = a
for _ in range(3): mom()
ti.profiler.clear_kernel_profiler_info()
for _ in range(20): mom()
ti.profiler.print_kernel_profiler_info()
