"""Pair terms and corrections against hand-computed values (VALIDATION.md 5)."""

import numpy as np
import pytest
import taichi as ti

import taichi_slosh as ts
from taichi_slosh.solver.walls import repulsive_force
from helpers import hydrostatic_case


def hand_repulsive(r, h, dd, c2):
    """Eq. (25)-(28) written out by hand for a pair on the x axis."""
    if not 0 < r < dd:
        return 0.0
    chi = 1 - r / dd
    eta = r / (0.75 * h)
    if eta <= 2 / 3:
        f = 2 / 3
    elif eta <= 1:
        f = 2 * eta - 1.5 * eta**2
    elif eta < 2:
        f = 0.5 * (2 - eta) ** 2
    else:
        f = 0.0
    return 0.01 * c2 * chi * f / r


@pytest.fixture
def sim():
    return ts.Simulation(hydrostatic_case(dx=0.02, t_end=0.01))


def test_repulsive_force_matches_hand_values(sim):
    dd, h, c2 = 0.01, 0.013, 400.0
    rs = np.array([0.001, 0.003, 0.0049, 0.006, 0.0072, 0.0085, 0.0099, 0.0101, 0.02])
    out = ti.Vector.field(2, float, len(rs))
    r_field = ti.field(float, len(rs))
    r_field.from_numpy(rs)

    @ti.kernel
    def evaluate():
        for k in range(r_field.shape[0]):
            x = ti.Vector([r_field[k], 0.0])
            out[k] = repulsive_force(x, r_field[k], h, dd, c2)

    evaluate()
    got = out.to_numpy()
    expected = [hand_repulsive(r, h, dd, c2) for r in rs]
    # spot values worked by hand: r = 0.003 -> eta = 0.3077, f = 2/3, chi = 0.7
    assert expected[1] == pytest.approx(0.01 * 400 * 0.7 * (2 / 3) / 0.003)
    np.testing.assert_allclose(got[:, 0], expected, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(got[:, 1], 0.0, atol=1e-15)
    assert got[-2, 0] == 0.0 and got[-1, 0] == 0.0   # beyond the initial spacing: no force


def _disorder(sim, seed, amplitude=0.2):
    """Perturb the fluid particles by up to `amplitude` dx and re-bin them."""
    rng = np.random.default_rng(seed)
    x = sim.solver.fluid.x.to_numpy()
    dx = sim.case.numerics.dx
    x += rng.uniform(-amplitude, amplitude, x.shape) * dx
    sim.solver.fluid.x.from_numpy(x)
    sim.refresh()


def test_kgc_reproduces_linear_gradients_on_a_disordered_cloud(sim):
    s = sim.solver
    _disorder(sim, seed=1)
    grad = ti.Vector.field(2, float, s.fluid.n)
    a, b = 0.7, np.array([1.3, -2.1])
    sim.diagnostics.gradient_of_linear(a, b, grad)
    g = grad.to_numpy()
    L = s.fluid.L.to_numpy()
    corrected = np.abs(np.linalg.det(L) - 1) > 1e-12      # where L_i is applied
    x = s.fluid.x.to_numpy()
    h = s.h
    cut = (x[:, 1] > 0.3 - 2 * h) | (x[:, 0] < 2 * h) | (x[:, 1] < 2 * h)  # free surface or wall in the support
    assert np.count_nonzero(corrected & cut) > 20
    err = np.abs(g[corrected] - b).max()
    assert err < 1e-10
    # the plain gradient is not exact on the same cloud
    s.fluid.L.from_numpy(np.tile(np.eye(2), (s.fluid.n, 1, 1)))
    sim.diagnostics.gradient_of_linear(a, b, grad)
    assert np.abs(grad.to_numpy() - b).max() > 1e-2


def test_shepard_density_reproduces_a_constant(sim):
    s = sim.solver
    _disorder(sim, seed=2, amplitude=0.3)
    s.fluid.rho.fill(1012.5)
    s.walls.rho.fill(1012.5)
    sim.diagnostics.apply_shepard()
    np.testing.assert_allclose(s.fluid.rho.to_numpy(), 1012.5, rtol=1e-12)


def test_eddy_viscosity_of_uniform_shear(sim):
    s = sim.solver
    _disorder(sim, seed=3)
    shear = 2.5
    x = s.fluid.x.to_numpy()
    v = np.zeros_like(x)
    v[:, 0] = shear * x[:, 1]
    s.fluid.v.from_numpy(v)
    sim.refresh()
    x = s.fluid.x.to_numpy()
    nu_t = s.fluid.nu_t.to_numpy()
    h = s.h
    interior = (x[:, 0] > 2.5 * h) & (x[:, 0] < 0.6 - 2.5 * h) & (x[:, 1] > 2.5 * h) & (x[:, 1] < 0.3 - 2.5 * h)
    assert np.count_nonzero(interior) > 50
    expected = (sim.case.features.smagorinsky * h) ** 2 * shear
    np.testing.assert_allclose(nu_t[interior], expected, rtol=1e-6)


def test_lattice_sum_matches_validation(sim):
    from taichi_slosh.solver.kernel import SmoothingKernel
    dx = 1.0
    cubic = SmoothingKernel("cubic_spline", 1.3 * dx)
    i, j = np.meshgrid(np.arange(-4, 5), np.arange(-4, 5))
    r = np.hypot(i, j) * dx
    assert np.sum(cubic.value_np(r)) * dx**2 == pytest.approx(0.99995, abs=5e-5)
    top = j <= 0
    assert np.sum(cubic.value_np(r[top])) * dx**2 == pytest.approx(0.763, abs=1e-3)
    assert cubic.lattice_sum(dx) == pytest.approx(np.sum(cubic.value_np(r)) * dx**2, rel=1e-12)


@pytest.mark.parametrize("kind", ["wendland_c2", "cubic_spline"])
def test_kernel_is_normalised_and_its_derivative_is_its_slope(kind):
    """int W dA = 1 over the 2h disc, the Taichi dW/dr is the slope of W (central
    differences), both in the Taichi functions the step compiles, and the pairs' grad W
    factor is dW/dr / r (the Wendland kernel's has its own formula, without a division by r)."""
    from taichi_slosh.solver.kernel import SmoothingKernel
    h = 0.013
    kernel = SmoothingKernel(kind, h)
    r = np.linspace(0.0, 2.0 * h, 40001)
    assert np.sum(kernel.value_np(r) * 2 * np.pi * r) * (r[1] - r[0]) == pytest.approx(1.0, abs=1e-6)
    radii = ti.field(float, 64)
    out = ti.Vector.field(5, float, 64)
    radii.from_numpy(np.linspace(0.01, 1.99, 64) * h)
    step = 1e-6 * h

    @ti.kernel
    def evaluate():
        for k in radii:
            factor, softened = kernel.gradient_factor_and_softened(radii[k] ** 2)
            out[k] = ti.Vector([kernel.value(radii[k]), kernel.derivative(radii[k]),
                                (kernel.value(radii[k] + step) - kernel.value(radii[k] - step)) / (2 * step),
                                factor, softened])

    evaluate()
    v = out.to_numpy()
    at = radii.to_numpy()
    np.testing.assert_allclose(v[:, 0], kernel.value_np(at), rtol=1e-12)
    np.testing.assert_allclose(v[:, 1], kernel.derivative_np(at), rtol=1e-12)
    np.testing.assert_allclose(v[:, 1], v[:, 2], rtol=1e-6, atol=1e-9 * np.abs(v[:, 1]).max())
    np.testing.assert_allclose(v[:, 3], kernel.derivative_np(at) / at, rtol=1e-12)
    np.testing.assert_allclose(v[:, 4], 1.0 / (at**2 + 0.01 * h**2), rtol=1e-12)


def test_the_default_kernel_holds_the_square_start_against_a_row_sliding():
    """Under the hydrostatic pressure a row of the square start that slides sideways as a whole
    meets a lattice sum of d2W/dx2 (kernel.row_sliding_stiffness), whose sign changes with h / dx.
    Where it pushes the row on, the still tank's bottom rows slid at exp(sqrt(K g / dx) t): the
    Wendland kernel at 1.5 dx, K = +0.066, an e-folding time of 0.11 s at 40 particles across
    the depth, as the solver showed (docs/benchmarks.md, "Fourteenth round")."""
    from taichi_slosh.solver.kernel import SmoothingKernel
    case = hydrostatic_case(preset="consistent", dx=0.0075)
    kernel = SmoothingKernel.for_case(case)
    for row in (0, 1, 2, 20):
        assert kernel.row_sliding_stiffness(case.numerics.dx, row=row) < -0.05
    # the sum the solver's growth rate confirmed, and the kernels it tells apart
    assert SmoothingKernel("wendland_c2", 1.5).row_sliding_stiffness(1.0) == pytest.approx(0.066, abs=2e-3)
    assert SmoothingKernel("wendland_c2", 1.3).row_sliding_stiffness(1.0) > 0.5
    assert SmoothingKernel("cubic_spline", 1.3).row_sliding_stiffness(1.0) < -4.0


@ti.data_oriented
class _FrameAt:
    def __init__(self, motion):
        self.motion = motion
        self.out = ti.Vector.field(4, ti.f64, 8)

    @ti.kernel
    def sample(self, times: ti.types.ndarray(dtype=ti.f64, ndim=1)):
        for k in range(8):
            self.out[k] = self.motion.frame_at(times[k])


def test_the_kernels_tank_frame_is_the_hosts():
    """The frame a launch works out for its steps (frame.DeviceMotion) against kinematics.py's,
    for a sum of surge harmonics and a pitch about an off-centre point."""
    from taichi_slosh.runtime import init_taichi
    from taichi_slosh.settings import Harmonic, HarmonicSum
    from taichi_slosh.solver.frame import DeviceMotion, frame_at
    init_taichi("f64", "cpu")   # what every Simulation does first
    case = ts.load_case("pitch")
    case.motion.surge = HarmonicSum([Harmonic(0.02, 1.5, 0.5), Harmonic(0.005, 0.5, 1.5707963)])
    case.motion.pitch = Harmonic(0.07, 1.1, -0.35)
    times = np.linspace(0.0, 2.9, 8)
    device = _FrameAt(DeviceMotion(case))
    assert device.motion.available
    device.sample(times)
    host = np.array([frame_at(case, t) for t in times])
    assert np.abs(device.out.to_numpy() - host).max() <= 1e-12 * np.abs(host).max()
    assert np.abs(host[:, 0]).max() > 0.1 and np.abs(host[:, 3]).max() > 0.1   # the test sees every part
