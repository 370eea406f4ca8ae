"""Property tests over MODEL.md's admissible domain: finite outputs, T ≥ 0, p ≥ 0."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from compliant_spheres.model import (
    EFFECT_NAMES,
    Closures,
    CompliantSpheres,
    Effects,
    Limiters,
    Material,
)

effect_sets = (
    st.lists(st.sampled_from(EFFECT_NAMES), unique=True)
    .filter(lambda names: "contactNetwork" not in names or "compliance" in names)
    .map(lambda names: Effects(**{name: name in names for name in EFFECT_NAMES}))
)


@settings(max_examples=300, deadline=None)
@given(
    log_kappa=st.floats(1.0, 11.0),
    e=st.floats(0.05, 0.99),
    mu=st.floats(0.0, 2.0),
    effects=effect_sets,
    radial=st.sampled_from(["seed", "Torquato"]),
    restitution=st.sampled_from(["JenkinsZhang2002", "ChialvoSundaresan2013"]),
    seed=st.integers(0, 2**31),
)
def test_outputs_finite_and_non_negative(log_kappa, e, mu, effects, radial, restitution, seed) -> None:
    """No NaN/Inf outside `inadmissible` points; T ≥ 0 and p ≥ 0 everywhere else."""
    material = Material(sigma=1e-3, rho_p=2500.0, e=e, mu=mu, kn=10**log_kappa * 2500.0 * 1e-9)
    try:
        model = CompliantSpheres(material, effects, Closures(radial, restitution), Limiters(nu_max=1e3))
    except ValueError as error:  # ε outside (−1, 1): the only combination MODEL.md rejects here
        assert "epsilon" in str(error)
        return
    rng = np.random.default_rng(seed)
    count = 200
    phi = rng.uniform(0.0, 0.7, count)
    phi[:3] = (0.0, model.phic, 0.64)
    shear = np.where(rng.random(count) < 0.1, 0.0, 10 ** rng.uniform(-12, 4, count))
    div = rng.choice([-1.0, 1.0, 0.0], count) * 10 ** rng.uniform(-6, 3, count)
    out = model.evaluate(phi, shear, div)
    ok = out.regime != "inadmissible"
    for name in ("T", "p", "s", "ratio", "L", "collision_frequency", "p_prime", "nu"):
        values = getattr(out, name)[ok]
        assert np.all(np.isfinite(values)), name
    assert np.all(out.T[ok] >= 0) and np.all(out.p[ok] >= 0) and np.all(out.s[ok] >= 0)
    assert np.all(out.L[ok] >= material.sigma)
    assert np.all(np.isnan(out.T[~ok]))
    assert np.all(~ok == (~np.bool_(effects.compliance) & (phi >= model.phic)))
