"""Particle sets and the one place that decides which terms a case compiles in."""

from dataclasses import dataclass, fields as dc_fields

import numpy as np
import taichi as ti

from ..settings import Case
from .kernel import DIM


def real_array(a):
    """a in Taichi's default float type (f32 fields take f32 arrays without a warning)."""
    return np.asarray(a, dtype=np.float32 if ti.lang.impl.get_runtime().default_fp == ti.f32 else np.float64)


@dataclass(frozen=True)
class TermSet:
    """Which terms a case needs, decided once from its settings. Everything off is compiled
    out with ti.static."""
    ghost_layers: bool           # coupled SBT: ghost rows behind the repulsive row (Eq. 29-30)
    mls_walls: bool              # MLS instead of Shepard for virtual values
    flat_repulsion: bool         # the repulsive row pushes along its normal only (features.wall_repulsion)
    wall_hydrostatic: bool       # body-force term in the ghost pressure
    density_correction: bool     # Shepard re-normalisation (Eq. 10-11)
    kgc: bool                    # kernel gradient correction (Eq. 16-17), L_i in the pressure (and the Reynolds stresses)
    kgc_continuity: bool         # ... and in the continuity
    reverse_kgc: bool            # the conservative pressure pair (p_i L_j + p_j L_i)
    mirrored_ghost_correction: bool  # ... with a ghost's L_b the mirror image of L_i
    carried_ghost_correction: bool   # ... or the Shepard mean of the fluid's L around the ghost (its mirror with the above)
    smoothed_correction: bool    # ... with L_i the Shepard mean of the fluid's L around i
    wall_wetness: bool           # a virtual particle counts in the fluid's M and momentum with its wetness
    continuity_walls_at_rest: bool   # the wall's own velocity in the continuity, not Eq. (30)'s
    midpoint_continuity: bool    # the continuity's rate at the step's midpoint (terms.midpoint_continuity)
    density_gradient: bool       # renormalised grad rho, for the delta-SPH term
    inverse_density_gradient: bool   # ... corrected with M^-1 itself where det M allows
    dynamic_density_gradient: bool   # ... of the density less the frame's uniform hydrostatic part
    inverse_filter_gradient: bool    # the hyperviscosity's linear part from M^-1 where det M allows
    turbulence: bool             # RANS eddy viscosity (Eq. 20-24)
    laminar_viscosity: bool      # Eq. (6) second term, off for an inviscid fluid
    density_diffusion: bool      # delta-SPH
    artificial_viscosity: bool   # Monaghan's alpha
    riemann_dissipation: bool    # the limited Riemann-solver dissipation (Zhang, Hu & Adams 2017)
    reconstructed_jump: bool     # the dissipation sees the velocity jump less its linear part
    wall_normal_jump: bool       # in wall pairs it sees only the jump's wall-normal part
    wall_slip_jump: bool         # in wall pairs it sees a free-slip image tangentially
    bulk_viscosity: bool         # the momentum's pressure carries zeta drho/dt
    hyperviscosity: bool         # -nu4 lap(lap v) against particle noise
    vorticity_viscosity: bool    # a viscosity on the (absolute) vorticity alone
    motion: bool                 # tank-frame body force of a moving tank
    rotation: bool               # its rotational part
    baffles: bool                # baffle crossing check
    edge_summation: bool         # the density drawn to its sum at a baffle's top edge

    @classmethod
    def for_case(cls, case: Case) -> "TermSet":
        f = case.features
        coupled = f.boundary == "coupled"
        dissipates = f.artificial_viscosity > 0 or f.riemann_limiter > 0   # the terms that act on a velocity jump
        renormalised = f.density_diffusion > 0 and f.density_diffusion_form in ("renormalised", "dynamic")
        return cls(
            ghost_layers=coupled,
            mls_walls=f.interpolation == "mls",
            flat_repulsion=f.wall_repulsion == "flat",
            wall_hydrostatic=coupled and f.wall_hydrostatic,
            density_correction=f.density_correction_interval > 0,
            kgc=f.kgc,
            kgc_continuity=f.kgc and f.kgc_continuity,
            reverse_kgc=f.reverse_kgc,
            mirrored_ghost_correction=f.reverse_kgc and coupled and f.ghost_correction in ("mirrored", "carried_mirrored"),
            carried_ghost_correction=f.reverse_kgc and coupled and f.ghost_correction in ("carried", "carried_mirrored"),
            smoothed_correction=f.reverse_kgc and f.smoothed_correction,
            wall_wetness=coupled and f.wall_wetness,
            continuity_walls_at_rest=f.continuity_walls == "at_rest",
            midpoint_continuity=f.midpoint_continuity,

            density_gradient=renormalised,
            inverse_density_gradient=renormalised and f.density_gradient_correction == "inverse",
            dynamic_density_gradient=renormalised and f.density_diffusion_form == "dynamic",
            inverse_filter_gradient=f.hyperviscosity > 0 and f.filter_gradient_correction == "inverse",
            turbulence=f.turbulence,
            laminar_viscosity=case.fluid.viscosity > 0,
            density_diffusion=f.density_diffusion > 0,
            artificial_viscosity=f.artificial_viscosity > 0,
            riemann_dissipation=f.riemann_limiter > 0,
            reconstructed_jump=f.viscosity_jump == "reconstructed" and dissipates,
            hyperviscosity=f.hyperviscosity > 0,
            vorticity_viscosity=f.vorticity_viscosity > 0,
            wall_normal_jump=f.wall_dissipation == "normal" and dissipates,
            wall_slip_jump=f.wall_dissipation == "slip" and dissipates,
            bulk_viscosity=f.bulk_viscosity > 0,
            motion=case.motion.moving,
            rotation=case.motion.pitch is not None,
            baffles=len(case.baffles) > 0,
            edge_summation=f.edge_summation > 0 and len(case.baffles) > 0,
        )

    @property
    def correction_matrix(self) -> bool:
        """Whether L_i is computed."""
        return self.kgc or self.reverse_kgc or self.density_gradient or self.vorticity_viscosity

    @property
    def velocity_gradient(self) -> bool:
        """Whether grad v is computed (the eddy viscosity, the reconstructed jump)."""
        return self.turbulence or self.reconstructed_jump

    @property
    def fluid_velocity_gradient(self) -> bool:
        """Whether the gradient pass keeps the fluid pairs' own M and grad v sums (the
        hyperviscosity's linear part, the vorticity)."""
        return self.hyperviscosity or self.vorticity_viscosity

    @property
    def antisymmetric_momentum(self) -> bool:
        """Whether every fluid pair term of the momentum is antisymmetric (m_i a_i from j =
        -m_j a_j from i), so that each pair can be computed once: the reverse KGC or none
        in the pressure, and no L_i in the Reynolds stresses (the paper's KGC, `improved`)."""
        corrected = self.kgc or self.reverse_kgc
        return (self.reverse_kgc or not self.kgc) and not (self.turbulence and corrected)

    @property
    def gradients(self) -> bool:
        """Whether a step needs the gradient pass (L_i, grad v, grad rho)."""
        return self.correction_matrix or self.velocity_gradient or self.hyperviscosity

    def compiled(self) -> list[str]:
        return [f.name for f in dc_fields(self) if getattr(self, f.name)]


@ti.data_oriented
class FluidParticles:
    """Moving particles, reordered by cell every step. `pid` follows each particle."""
    rebuilt_each_step = ("inverse_rho", "p")   # the step sets them before any pass reads them

    def __init__(self, position, mass, density, terms: TermSet, loader):
        n = len(position)
        self.terms = terms
        self.n = n
        self.x = ti.Vector.field(DIM, float)
        self.v = ti.Vector.field(DIM, float)
        self.rho = ti.field(float)
        self.mass = ti.field(float)
        # 1/rho, set with rho (`set_density`: the reorder, the density update, Shepard): the
        # pair terms multiply by it instead of dividing per pair (a division costs what a
        # pair's multiplications do)
        self.inverse_rho = ti.field(float)
        self.p = ti.field(float)   # the pressure the momentum sees, set by the step's density update
        # what every pass reads of a partner j, side by side (one 64-byte line in f64): a
        # field of its own each put eight streams of gathers through the cache
        ti.root.dense(ti.i, n).place(self.x, self.v, self.rho, self.inverse_rho, self.p, self.mass)
        self.pid = ti.field(ti.i32, n)
        self.acc = ti.Vector.field(DIM, float, n)
        self.drho = ti.field(float, n)
        # the drift's output, gathered by `reorder` (rho_s is also the Shepard pass's output)
        self.x_s = ti.Vector.field(DIM, float, n)
        self.v_s = ti.Vector.field(DIM, float, n)
        self.rho_s = ti.field(float, n)
        self.mass_s = ti.field(float, n)
        self.pid_s = ti.field(ti.i32, n)
        # per-particle gradient data, only where a term needs it
        momentum_partner = []   # what the momentum reads of j besides the above, side by side
        if terms.correction_matrix:
            self.L = ti.Matrix.field(DIM, DIM, float)
            momentum_partner.append(self.L)
        if terms.smoothed_correction:
            self.L_smoothed = ti.Matrix.field(DIM, DIM, float, n)   # the smoothing's output, copied into L
        if terms.kgc:   # where the paper's L_i applies (corrections.bulk)
            self.support_sum = ti.field(float, n)   # sum_j V_j W_ij, fluid and walls: 1 inside
        if terms.density_gradient:
            self.grad_rho = ti.Vector.field(DIM, float, n)
            self.grad_rho_previous = ti.Vector.field(DIM, float, n)   # the last step's, in this step's order
        if terms.hyperviscosity:
            self.laplacian_v = ti.Vector.field(DIM, float)   # lap v_i over the fluid (Morris), for lap(lap v)
            momentum_partner.append(self.laplacian_v)
        if terms.vorticity_viscosity:
            # minus the corrected curl of the inertial frame's velocity over the fluid
            # (corrections.GradientCorrection.finish)
            self.vorticity = ti.field(float)
            momentum_partner.append(self.vorticity)
        if momentum_partner:
            ti.root.dense(ti.i, n).place(*momentum_partner)
        if terms.reconstructed_jump:
            self.grad_v = ti.Matrix.field(DIM, DIM, float, n)
        if terms.turbulence:
            self.R = ti.Matrix.field(DIM, DIM, float, n)
            self.nu_t = ti.field(float, n)
        for field, values in ((self.x, position), (self.rho, density), (self.mass, mass), (self.pid, np.arange(n))):
            loader.put(field, values)

    @ti.func
    def volume(self, j):
        return self.mass[j] / self.rho[j]

    @ti.func
    def step_volume(self, j):
        """m_j / rho_j within the step's passes (inverse_rho is current there only)."""
        return self.mass[j] * self.inverse_rho[j]

    @ti.func
    def set_density(self, i, rho):
        self.rho[i] = rho
        self.inverse_rho[i] = 1.0 / rho

    @ti.func
    def stage(self, i, x, v):
        """Particle i's state after the drift, into the scratch that `reorder` gathers from."""
        self.x_s[i] = x
        self.v_s[i] = v
        self.rho_s[i] = self.rho[i]
        self.mass_s[i] = self.mass[i]
        self.pid_s[i] = self.pid[i]

    @ti.func
    def reorder(self, k, i):
        """Move the staged particle i to slot k."""
        self.x[k] = self.x_s[i]
        self.v[k] = self.v_s[i]
        self.set_density(k, self.rho_s[i])
        self.mass[k] = self.mass_s[i]
        self.pid[k] = self.pid_s[i]
        if ti.static(self.terms.density_gradient):
            self.grad_rho_previous[k] = self.grad_rho[i]

    @ti.func
    def settle(self, k):
        """`reorder` of particle k to its own slot, where the drift moved it in place (a kept
        pair list): what the gather sets besides the staged values."""
        self.set_density(k, self.rho[k])   # 1 / rho: a restored checkpoint does not hold it
        if ti.static(self.terms.density_gradient):
            self.grad_rho_previous[k] = self.grad_rho[k]
