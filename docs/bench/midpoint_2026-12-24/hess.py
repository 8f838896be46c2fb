import sys; sys.path.insert(0, sys.argv[1])
import numpy as np, taichi as ti
ti.init(arch=ti.cpu, default_fp=ti.f64)
from taichi_slosh.solver.kernel import SmoothingKernel
for kind, hf in (("wendland_c2", 1.4), ("cubic_spline", 1.3)):
    k = SmoothingKernel(kind, hf * 0.01)
    @ti.kernel
    def form(x: ti.types.vector(2, float), u: ti.types.vector(2, float)) -> float:
        return k.hessian_form(x, x.norm_sqr(), u)
    rng = np.random.default_rng(1); worst = 0
    for _ in range(200):
        x = rng.uniform(-0.03, 0.03, 2); u = rng.normal(size=2)
        e = 1e-6
        W = lambda y: k.value_np(np.linalg.norm(y))
        fd = (W(x + e*u) - 2*W(x) + W(x - e*u)) / e**2
        worst = max(worst, abs(form(x, u) - fd) / (abs(fd) + 1e3))
    print(kind, "worst rel", worst)
