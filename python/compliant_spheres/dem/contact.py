"""The linear spring–dashpot contact of LAMMPS' gran/hooke/history, in reduced units.

Reduced units: lengths in σ, masses in ρp σ³, times in 1/u'. Then a sphere has mass
m = π/6, the stiffness is kn = κ* (MODEL.md: κ* = kn/(ρp σ³ u'²), kn ≡ κ = (π/4) E σ),
stresses come out as p*, s* and the temperature as T*.

gran/hooke/history (LAMMPS pair_gran documentation) applies, at overlap δ,
F_n = kn δ − m_eff γn v_n and F_t = −(kt Δs_t + m_eff γt v_t), |F_t| ≤ μ |F_n|, with
m_eff = m_i m_j/(m_i + m_j). The normal motion is a damped oscillator
δ'' + γn δ' + ω0² δ = 0 with ω0² = kn/m_eff; the contact lasts t_c = π/ω,
ω = sqrt(ω0² − γn²/4), and the rebound velocity is e = exp(−γn t_c/2) times the approach
velocity (Schäfer, Dippel & Wolf 1996, J. Phys. I France 6, 5, eq. 3.9; Silbert et al.
2001, Phys. Rev. E 64, 051302). Solving for γn:
    γn = 2 ω0 (−ln e)/sqrt(π² + ln² e),   t_c = sqrt(π² + ln² e)/ω0.
(gran/hooke/history does not clip the tensile end of the dashpot force, so the contact ends
at δ = 0 and this e is exact; collision.py checks it with LAMMPS itself.)

Tangential: kt = (2/7) kn makes the tangential oscillation of two solid spheres (reduced
mass (2/7) m_eff for rolling-free sliding) as fast as the normal one, so one time step
resolves both (Silbert et al. 2001; LAMMPS' default when Kt is NULL); γt = γn/2 (LAMMPS'
default when gamma_t is NULL) damps it at the same rate per unit mass. Coulomb friction μ.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

SPHERE_MASS = math.pi / 6.0  # ρp σ³ units
EFFECTIVE_MASS = SPHERE_MASS / 2.0  # m_eff of two equal spheres


@dataclass(frozen=True)
class Contact:
    """The spring–dashpot parameters of one (κ*, e, μ) in reduced units."""

    kn: float
    kt: float
    gamma_n: float
    gamma_t: float
    mu: float
    contact_time: float  # t_c

    def time_step(self, fraction: float) -> float:
        """dt = fraction · t_c."""
        return fraction * self.contact_time


def contact(kappa_star: float, e: float, mu: float) -> Contact:
    """gran/hooke/history parameters reproducing e and μ at stiffness κ*."""
    if not kappa_star > 0:
        raise ValueError(f"kappa_star = {kappa_star!r} is out of range; admissible: > 0")
    if not 0 < e < 1:
        raise ValueError(f"e = {e!r} is out of range; admissible: 0 < e < 1")
    if not mu >= 0:
        raise ValueError(f"mu = {mu!r} is out of range; admissible: >= 0")
    omega0 = math.sqrt(kappa_star / EFFECTIVE_MASS)
    log_e = math.log(e)
    root = math.sqrt(math.pi**2 + log_e**2)
    gamma_n = 2.0 * omega0 * (-log_e) / root
    return Contact(
        kn=kappa_star,
        kt=2.0 / 7.0 * kappa_star,
        gamma_n=gamma_n,
        gamma_t=gamma_n / 2.0,
        mu=mu,
        contact_time=root / omega0,
    )
