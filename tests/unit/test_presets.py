"""Issue 17's closures and presets: the new families' tables, known values, and `calibrated` in every place.

The correlation-length and critical-volume-fraction families and the presets hold the same names
(and the presets the same closures and constants) in C++ and Python; each row has known values;
the preset is selectable in a scene's [model] table, on the CLI (--closures/--preset) and in the
CSV contract (column `preset`); bad names and constants are errors naming them. (The cross tests
check every row and preset C++ = Python to 1e-10; tests/openfoam the solver's keyword.)
"""

from __future__ import annotations

import dataclasses
import itertools
import json
import math
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

from compliant_spheres.model import (
    CORRELATION_LENGTHS,
    CORRELATION_MODELS,
    NETWORK_MODELS,
    NETWORK_ONSETS,
    NETWORK_STRESS_RATIOS,
    ONSET_MODELS,
    PHIC_CLOSURES,
    PHIC_MODELS,
    PRESET_NAMES,
    PRESETS,
    RADIAL_MODELS,
    ClosureConstants,
    Closures,
    dimensionless_model,
)
from compliant_spheres.model.closure_constants import CONSTANT_NAMES
from compliant_spheres.model.critical_volume_fraction import critical_volume_fraction
from compliant_spheres.model.network_onset import network_compaction
from compliant_spheres.model.network_stress_ratio import network_stress_ratio
from compliant_spheres.model.radial_distribution import RADIAL_DISTRIBUTIONS, radial_distribution
from compliant_spheres.scenes import scene_from_dict
from compliant_spheres.scenes.case_files import model_coefficients
from compliant_spheres.scenes.kinds.inclined_chute.case import reference_profile
from compliant_spheres.scenes.kinds.inclined_chute.reference import stress_ratio
from compliant_spheres.table import evaluate_table

CALIBRATED = PRESETS["calibrated"].constants
EPS = 0.446085  # ε(0.7, 0.5) of JenkinsZhang2002 (MODEL.md)


def cpp_names(path: Path) -> list[str]:
    """The first string of every row of the last table (`[] =`) of a C++ header."""
    text = path.read_text()
    return re.findall(r'\{\s*"([^"]+)"', text[text.rindex("[] =") :])


def test_new_tables_and_presets_are_the_same_in_both_languages(project_root: Path) -> None:
    """Names in order; each preset's closures; the calibrated constants digit for digit."""
    core = project_root / "src" / "compliantSpheres"
    assert cpp_names(core / "closures" / "CorrelationLength.H") == list(CORRELATION_MODELS)
    assert cpp_names(core / "CriticalVolumeFraction.H") == list(PHIC_MODELS)
    assert cpp_names(core / "closures" / "NetworkStressRatio.H") == list(NETWORK_MODELS)
    assert cpp_names(core / "closures" / "NetworkOnset.H") == list(ONSET_MODELS)
    presets = (core / "closures" / "Presets.H").read_text()
    rows = re.findall(r'\{\s*"(\w+)",\s*' + r",\s*".join([r'"(\w+)"'] * 6), presets)
    assert [row[0] for row in rows] == list(PRESET_NAMES)
    for name, *closures in rows:
        preset = PRESETS[name]
        families = [preset.radial, preset.restitution, preset.correlation, preset.critical, preset.network]
        assert closures == [*families, preset.onset]
    body = presets[presets.index("calibrated()") :]
    for field in dataclasses.fields(ClosureConstants):
        camel = re.sub(r"_(\w)", lambda m: m.group(1).upper(), field.name)
        found = re.search(rf"constants\.{camel} = ([^;]+);", body)
        if found:  # C++ writes the numbers the Python table holds
            numbers = [float(number) for number in found.group(1).split("/")]  # a number or a ratio
            value = numbers[0] / numbers[1] if len(numbers) == 2 else numbers[0]
            assert value == getattr(CALIBRATED, field.name), field.name
    tables = [*CORRELATION_LENGTHS.values(), *PHIC_CLOSURES.values(), *NETWORK_STRESS_RATIOS.values()]
    tables += list(NETWORK_ONSETS.values())
    assert all(closure.source for closure in tables)
    # C++ sets the fitted constants and the fixed ones that differ from the literature's, no more
    fixed = [name for name in CONSTANT_NAMES if name not in PRESETS["calibrated"].free]
    changed = [name for name in fixed if getattr(CALIBRATED, name) != getattr(ClosureConstants(), name)]
    assert changed == ["radial_inelasticity_exponent"]
    assert len(re.findall(r"constants\.\w+ = ", body[: body.index("return")])) == len(
        PRESETS["calibrated"].free
    ) + len(changed)


def test_default_preset_is_model_md() -> None:
    """`default` = the families' first rows with the literature's constants: MODEL.md check 6 unchanged."""
    assert Closures.of_preset() == Closures.of_preset("default") == Closures()
    assert Closures().constants == ClosureConstants()
    assert (Closures().correlation, Closures().critical) == ("BerziVescovi2015", "ChialvoSunSundaresan2012")
    assert Closures().network == "kinetic" and ClosureConstants().contact_duration_divisor == 5.0
    out = dimensionless_model(1e3, 0.7, 0.5, closures=Closures.of_preset("default")).evaluate(0.58, 1.0)
    assert (float(out.p), float(out.s), float(out.T)) == pytest.approx((10.684, 5.1516, 0.39376), rel=5e-5)


def test_named_closures_override_the_preset() -> None:
    """A family named beside a preset replaces the preset's closure only; the constants stay the preset's."""
    closures = Closures.of_preset("calibrated", radial="seed")
    assert closures.radial == "seed" and closures.correlation == PRESETS["calibrated"].correlation
    assert closures.constants == CALIBRATED


def test_correlation_rows_known_values() -> None:
    """BerziVescovi2015 is MODEL.md's B; saturating caps it at B∞; jammingSaturated holds it at φc."""
    phi = np.array([0.45, 0.55, 0.6, 0.63])
    model = dimensionless_model(1e4, 0.7, 0.5)
    expected = np.where(phi > 0.49, 1 + (26 / 15) * (1 - model.epsilon) * (phi - 0.49) / (0.64 - phi), 1.0)
    bv = CORRELATION_LENGTHS["BerziVescovi2015"].bracket
    slope = (26 / 15) * (1 - model.epsilon)
    np.testing.assert_allclose(bv(phi, 0.587, slope, ClosureConstants()), expected, rtol=1e-15)
    capped = CORRELATION_LENGTHS["saturating"].bracket(
        phi, 0.587, slope, ClosureConstants(correlation_limit=2.0)
    )
    np.testing.assert_array_equal(capped, np.minimum(expected, 2.0))
    held = CORRELATION_LENGTHS["jammingSaturated"].bracket(phi, 0.587, slope, ClosureConstants())
    at_phic = 1 + slope * (0.587 - 0.49) / (0.64 - 0.587)
    np.testing.assert_allclose(held, [1.0, expected[1], at_phic, at_phic], rtol=1e-15)
    onset = CORRELATION_LENGTHS["BerziVescovi2015"].bracket(
        np.array([0.39, 0.5]), 0.587, slope, ClosureConstants(correlation_onset=0.4)
    )
    np.testing.assert_allclose(onset, [1.0, 1 + slope * 0.1 / 0.14], rtol=1e-15)
    softened = CORRELATION_LENGTHS["softenedJammingSaturated"].bracket
    rigid = softened(phi, 0.587, slope, ClosureConstants(), 0.0)
    np.testing.assert_array_equal(rigid, held)  # τc u' = 0: jammingSaturated
    # a τc u' = 0.03: B at 0.97 min(φ, φc), e.g. 0.55 → 0.5335 and φc → 0.56939
    soft = softened(phi, 0.587, slope, ClosureConstants(), 0.03)
    shrunk = np.array([0.45, 0.55, 0.587, 0.587]) * 0.97
    np.testing.assert_allclose(soft, 1 + slope * (shrunk - 0.49).clip(0) / (0.64 - shrunk), rtol=1e-14)
    assert soft[1] == pytest.approx(1 + slope * 0.0435 / 0.1065, rel=1e-14)
    # very soft (a τc u' > 1): the product is negative, below φ0, and B = 1
    np.testing.assert_array_equal(softened(phi, 0.587, slope, ClosureConstants(), 1.5), 1.0)


def test_softened_clusters_give_softer_spheres_a_larger_s_over_p_below_phic() -> None:
    """calibrated: s/p at φ = 0.60 < φc falls with κ*, as the DEM's (0.388 → 0.343 from 1e3 to 1e6)."""
    closures = Closures.of_preset("calibrated")
    ratios = [
        dimensionless_model(kappa, 0.9, 0.15, closures=closures).evaluate(0.60, 1.0).ratio.item()
        for kappa in (1e3, 1e4, 1e5, 1e6)
    ]
    assert dimensionless_model(1e6, 0.9, 0.15, closures=closures).phic > 0.60
    assert all(a > b for a, b in itertools.pairwise(ratios))
    assert ratios[0] / ratios[-1] > 1.05  # the DEM's fall is 1.13x (docs/dem-calibration/points.csv)
    # the default keeps MODEL.md check 3: s/p independent of κ*
    default = [dimensionless_model(k, 0.9, 0.15).evaluate(0.60, 1.0).ratio.item() for k in (1e3, 1e6)]
    assert default[0] == pytest.approx(default[1], rel=1e-12)


def test_jamming_saturated_keeps_s_over_p_finite_at_rcp() -> None:
    """Default: s/p → 0 towards 0.64 (Fig. 7); jammingSaturated: s/p constant above φc, as the DEM's."""
    phi = np.array([0.62, 0.635, 0.6399])
    default = dimensionless_model(1e5, 0.7, 0.5).evaluate(phi, 1.0).ratio
    assert default[-1] < 0.2 * default[0]
    held = dimensionless_model(1e5, 0.7, 0.5, closures=Closures(correlation="jammingSaturated")).evaluate(
        phi, 1.0
    )
    assert np.ptp(held.ratio) < 1e-12 and held.ratio[0] > 0.35


def test_exponential_phic_known_values() -> None:
    """φc(0) = 0.634; φc(μφ) = φ∞ + (0.634 − φ∞)/e; φc(∞) = φ∞; the user's φc and friction off win."""
    k = ClosureConstants(phic_rough=0.56, phic_friction=0.2)
    assert critical_volume_fraction(0.0, model="exponential", constants=k) == 0.634
    assert critical_volume_fraction(0.2, model="exponential", constants=k) == pytest.approx(
        0.56 + 0.074 / math.e, rel=1e-15
    )
    assert critical_volume_fraction(50.0, model="exponential", constants=k) == pytest.approx(0.56, abs=1e-15)
    assert critical_volume_fraction(0.5, False, None, "exponential", k) == 0.634
    assert critical_volume_fraction(0.5, True, 0.6, "exponential", k) == 0.6
    assert critical_volume_fraction(0.5) == 0.587  # the default row: MODEL.md's table


def test_exponential_network_ratio_known_values() -> None:
    """μ_el(0) = μ0, μ_el(μφ) = μ∞ + (μ0 − μ∞)/e, μ_el(∞) = μ∞; friction off reads μ = 0; kinetic: None."""
    k = ClosureConstants(network_ratio_smooth=0.2, network_ratio_rough=0.45, phic_friction=0.3)
    assert network_stress_ratio(0.0, True, "exponential", k) == 0.2
    assert network_stress_ratio(0.3, True, "exponential", k) == pytest.approx(0.45 - 0.25 / math.e, rel=1e-15)
    assert network_stress_ratio(60.0, True, "exponential", k) == pytest.approx(0.45, abs=1e-15)
    assert network_stress_ratio(0.5, False, "exponential", k) == 0.2
    assert network_stress_ratio(0.5, True, "kinetic", k) is None


def test_exponential_network_carries_its_own_ratio_above_phic() -> None:
    """s = s_kinetic + (μ_el − η) p_el above φc, continuous at φc, s/p → μ_el as κ* → ∞; p unchanged."""
    kinetic = Closures.of_preset("calibrated", network="kinetic")
    network = Closures.of_preset("calibrated")
    mu_el = network_stress_ratio(0.3, True, "exponential", CALIBRATED)
    for kappa in (1e3, 1e5, 1e9):
        old = dimensionless_model(kappa, 0.8, 0.3, closures=kinetic)
        new = dimensionless_model(kappa, 0.8, 0.3, closures=network)
        phic = new.phic
        phi = np.array([0.5, phic - 1e-9, phic, 0.62, 0.63])
        a, b = old.evaluate(phi, 1.0), new.evaluate(phi, 1.0)
        compaction, _ = network_compaction(
            phi - phic, phi >= phic, network.onset, CALIBRATED.network_onset_width
        )
        elastic = kappa * compaction / 2  # p_el* = κ* c/2 (MODEL.md: c = φ − φc)
        np.testing.assert_array_equal(b.p, a.p)
        np.testing.assert_allclose(b.s, a.s + (mu_el - a.ratio) * elastic, rtol=1e-13)
        np.testing.assert_allclose(b.ratio, b.s / b.p, rtol=1e-15)
        assert b.s[2] == pytest.approx(b.s[1], rel=1e-6)  # continuous at φc
    assert float(b.ratio[-1]) == pytest.approx(mu_el, rel=1e-3)  # κ* = 1e9: the network's ratio


def test_smoothstep_network_onset() -> None:
    """c = w t³(2 − t) over φc ± w (t = (φ − φc + w)/(2w)), the sharp c outside it; T unchanged; p, pPrime
    continuous at φc ± w; the sharp onset as w → 0; a bed at rest carried from φc − w on."""
    sharp = Closures.of_preset("calibrated")
    smooth = Closures.of_preset("calibrated", onset="smoothstep")
    assert sharp.onset == "sharp"
    w = CALIBRATED.network_onset_width
    a, b = (dimensionless_model(1e5, 0.8, 0.3, closures=c) for c in (sharp, smooth))
    phic = a.phic
    delta = np.array([-2 * w, -w, -0.5 * w, 0.0, 0.5 * w, w, 2 * w])
    t = np.clip((delta + w) / (2 * w), 0.0, 1.0)
    compaction = np.where(delta >= w, delta, w * t**3 * (2 - t))
    np.testing.assert_allclose(compaction[[2, 3, 4]], [w / 32 * 7 / 4 * 0.5, 3 * w / 16, w * 27 / 64 * 5 / 4])
    for div_u in (0.0, -2.0, 3.0):
        ra, rb = a.evaluate(phic + delta, 1.0, div_u), b.evaluate(phic + delta, 1.0, div_u)
        np.testing.assert_array_equal(rb.T, ra.T)  # the elastic stresses do no work
        modulus = 1e5 / 2  # (π/8) E = κ*/2 at ρp = σ = 1
        elastic = modulus * (compaction - np.maximum(delta, 0.0))
        np.testing.assert_allclose(rb.p, ra.p + elastic, rtol=1e-13)
        np.testing.assert_allclose(
            rb.p_prime - ra.p_prime, modulus * (t**2 * (3 - 2 * t) - (delta >= 0)), atol=1e-8
        )
    for edge in (phic - w, phic + w):  # C¹: p and pPrime continuous at the ends of the ramp
        near = b.evaluate(np.array([edge - 1e-10, edge + 1e-10]), 1.0)
        assert near.p[1] == pytest.approx(near.p[0], rel=1e-6)
        assert near.p_prime[1] == pytest.approx(near.p_prime[0], rel=1e-4, abs=1e-3 * modulus)
    narrow = dataclasses.replace(CALIBRATED, network_onset_width=1e-9)
    c = dimensionless_model(1e5, 0.8, 0.3, closures=dataclasses.replace(smooth, constants=narrow))
    d = dimensionless_model(1e5, 0.8, 0.3, closures=dataclasses.replace(sharp, constants=narrow))
    phi = np.array([0.5, phic - 1e-3, phic + 1e-3, 0.63])
    np.testing.assert_allclose(c.evaluate(phi, 1.0).p, d.evaluate(phi, 1.0).p, rtol=1e-14)
    assert b.network_onset_phi == phic - w and a.network_onset_phi == phic
    rest = b.evaluate(np.array([phic - w, phic - 0.5 * w]), 0.0)
    assert (
        rest.T.tolist() == [0.0, 0.0]
        and rest.p[0] == 0.0
        and rest.p[1] == pytest.approx(modulus * w / 32 * 7 / 8)
    )
    assert np.isinf(rest.nu[1])  # at rest on the network: a yield stress (capped by ν_max in a CFD)


def test_contact_duration_divisor() -> None:
    """τc = (σ/d)(ρp/E)^½: d = 5 is MODEL.md's eq. 38; the calibrated preset's d, its own."""
    material = dimensionless_model(1e4, 0.7, 0.5).material
    tau = dimensionless_model(1e4, 0.7, 0.5).contact_duration
    assert tau == pytest.approx(0.2 * math.sqrt(material.rho_p / material.young), rel=1e-15)
    fitted = dimensionless_model(1e4, 0.7, 0.5, closures=Closures.of_preset("calibrated")).contact_duration
    assert fitted == pytest.approx(tau * 5.0 / CALIBRATED.contact_duration_divisor, rel=1e-15)
    with pytest.raises(ValueError, match=r"contact_duration_divisor = 0 is out of range"):
        ClosureConstants(contact_duration_divisor=0)


def test_chialvo_sundaresan_constant() -> None:
    """c of the dense term is a constant: c = 1.2 at φ = 0.5, φc = 0.6 gives 6 + 1.2·0.25/0.1^{3/2}."""
    value = radial_distribution(0.5, 0.6, "ChialvoSundaresan2013", ClosureConstants(radial_dense=1.2))
    assert value == pytest.approx(6.0 + 0.3 / 0.1**1.5, rel=1e-14)


def test_inelastic_contact_value_scales_the_dense_coefficient_by_one_minus_eps_to_beta() -> None:
    """c (1 − ε)^β: g0 = ω√πσ/(24 φ T^½) of the solved state is the row's g0 with that c; β = 0: c."""
    closures = Closures.of_preset("calibrated")
    beta = CALIBRATED.radial_inelasticity_exponent
    assert beta > 0
    for e in (0.7, 0.9):
        model = dimensionless_model(1e6, e, 0.3, closures=closures)
        scale = (1.0 - model.epsilon) ** beta
        expected = CALIBRATED.radial_dense * scale
        assert model.radial_constants.radial_dense == pytest.approx(expected, rel=1e-15)
        out = model.evaluate(0.55, 1.0)
        omega = out.collision_frequency / (1.0 - out.collision_frequency * model.contact_duration)
        g0 = omega * math.sqrt(math.pi) / (24.0 * 0.55 * math.sqrt(out.T))
        row = radial_distribution(0.55, model.phic, "ChialvoSundaresan2013Dense", CALIBRATED)
        assert g0 == pytest.approx(row * scale, rel=1e-9)
    # the literature's β = 0 leaves every row's constants as they are, bit for bit
    default = dimensionless_model(1e6, 0.7, 0.3)
    assert default.radial_constants == default.closures.constants
    with pytest.raises(ValueError, match=r"radial_inelasticity_exponent = -0.5 is out of range"):
        ClosureConstants(radial_inelasticity_exponent=-0.5)


@pytest.mark.parametrize("name", RADIAL_MODELS)
def test_g0_prime_with_the_calibrated_constants(name: str) -> None:
    """Analytic g0′ against a centred difference, relative 1e-7, with the calibrated constants."""
    closure, phic = RADIAL_DISTRIBUTIONS[name], 0.58
    phi = np.concatenate([np.linspace(0.05, 0.485, 15), np.linspace(0.495, phic - 1e-3, 15)])
    step = 1e-5 * np.minimum(phi, phic - phi)
    numeric = (closure.g0(phi + step, phic, CALIBRATED) - closure.g0(phi - step, phic, CALIBRATED)) / (
        2 * step
    )
    np.testing.assert_allclose(closure.g0_prime(phi, phic, CALIBRATED), numeric, rtol=1e-7)


def test_bad_names_and_constants_are_named_errors() -> None:
    """Unknown preset or closure, constants out of range: ValueError naming it and the admissible values."""
    with pytest.raises(
        ValueError, match=r"preset = 'calib' is out of range; admissible: default or calibrated"
    ):
        Closures.of_preset("calib")
    with pytest.raises(
        ValueError, match=r"correlation = 'Jenkins' is out of range; admissible: BerziVescovi2015"
    ):
        Closures(correlation="Jenkins")
    with pytest.raises(ValueError, match=r"critical = 'x' is out of range"):
        Closures(critical="x")
    with pytest.raises(
        ValueError, match=r"network = 'x' is out of range; admissible: kinetic or exponential"
    ):
        Closures(network="x")
    with pytest.raises(ValueError, match=r"onset = 'x' is out of range; admissible: sharp or smoothstep"):
        Closures(onset="x")
    with pytest.raises(
        ValueError,
        match=r"network_onset_width = 0 is out of range; admissible: 0 < network_onset_width <= 0.1",
    ):
        ClosureConstants(network_onset_width=0)
    with pytest.raises(ValueError, match=r"radial_dense = -1 is out of range; admissible: radial_dense >= 0"):
        ClosureConstants(radial_dense=-1)
    with pytest.raises(ValueError, match=r"phic_rough = 0.7 is out of range"):
        ClosureConstants(phic_rough=0.7)


SCENE = {
    "scene": {"name": "calibrated", "kind": "homogeneousShear"},
    "material": {"sigma": 1e-3, "rho_p": 2500.0, "e": 0.7, "mu": 0.5, "kappa_star": 1e4},
    "flow": {"phi": 0.56, "wall_velocity": 0.1, "gap": 0.01},
}


def test_scene_model_table_selects_the_preset() -> None:
    """[model] closures = "calibrated": the reference and the case's compliantSpheresCoeffs use it."""
    scene = scene_from_dict({**SCENE, "model": {"closures": "calibrated"}})
    assert scene.reference().closures == Closures.of_preset("calibrated")
    coeffs = model_coefficients(scene)
    preset = PRESETS["calibrated"]
    assert coeffs["closures"] == "calibrated"
    assert (coeffs["radialDistribution"], coeffs["effectiveRestitution"]) == (
        preset.radial,
        preset.restitution,
    )
    assert (coeffs["correlationLength"], coeffs["criticalVolumeFraction"]) == (
        preset.correlation,
        preset.critical,
    )
    assert coeffs["networkStressRatio"] == preset.network
    plain = model_coefficients(scene_from_dict(SCENE))
    assert "networkStressRatio" not in plain
    assert "closures" not in plain and plain["radialDistribution"] == "seed"  # old cases unchanged
    with pytest.raises(
        ValueError, match=r"model.closures = 'fitted' is out of range; admissible: default or"
    ):
        scene_from_dict({**SCENE, "model": {"closures": "fitted"}})


def cli(*arguments: str) -> subprocess.CompletedProcess[str]:
    """Run `compliant-spheres` in this interpreter."""
    command = [sys.executable, "-c", "from compliant_spheres.cli import main; raise SystemExit(main())"]
    return subprocess.run([*command, *arguments], capture_output=True, text=True, timeout=120)


def test_cli_and_csv_select_the_preset(tmp_path: Path) -> None:
    """--closures and --preset give the preset's numbers; the CSV column `preset` too (empty: default)."""
    state = ["--phi", "0.56", "--shear-rate", "1", "--kn", "1e4", "--rho-p", "1", "--sigma", "1"]
    state += ["--e", "0.7", "--mu", "0.5", "--json"]
    expected = dimensionless_model(1e4, 0.7, 0.5, closures=Closures.of_preset("calibrated")).evaluate(
        0.56, 1.0
    )
    for flag in ("--closures", "--preset"):
        done = cli("evaluate", *state, flag, "calibrated")
        assert done.returncode == 0, done.stderr
        assert json.loads(done.stdout)["p"] == float(expected.p)
    bad = cli("evaluate", *state, "--closures", "fitted")
    assert bad.returncode == 2 and "--closures/--preset: invalid choice: 'fitted'" in bad.stderr
    states = tmp_path / "states.csv"
    states.write_text(
        "phi,shear_rate,kn,rho_p,sigma,e,mu,preset\n0.56,1,1e4,1,1,0.7,0.5,calibrated\n0.56,1,1e4,1,1,0.7,0.5,\n"
    )
    evaluate_table(states, tmp_path / "out.csv")
    rows = (tmp_path / "out.csv").read_text().splitlines()
    header = rows[0].split(",")
    p = [float(row.split(",")[header.index("p")]) for row in rows[1:]]
    default = dimensionless_model(1e4, 0.7, 0.5).evaluate(0.56, 1.0)
    assert p == [float(expected.p), float(default.p)]
    states.write_text("phi,shear_rate,kn,rho_p,sigma,e,mu,preset\n0.56,1,1e4,1,1,0.7,0.5,fitted\n")
    done = cli("evaluate", "--input", str(states), "--output", str(tmp_path / "bad.csv"))
    assert done.returncode == 2 and "preset = 'fitted' is out of range" in done.stderr


def test_chute_takes_a_rate_dependent_network_ratio(project_root: Path) -> None:
    """inclinedChute accepts the calibrated preset (issue 30): its 1-D solution solves (φ, u') per height
    (rate_dependent_chute_profile); s/p(φ) alone, which the default path uses, still refuses it by name."""
    raw = tomllib.loads((project_root / "tutorials" / "inclinedChute" / "scene.toml").read_text())
    raw.setdefault("model", {})["closures"] = "calibrated"
    with pytest.raises(ValueError, match=r"model.network = 'exponential' is out of range for inclinedChute"):
        stress_ratio(scene_from_dict(raw).reference(), 0.5)
    profile = reference_profile(scene_from_dict(raw))
    loaded = profile.p > 0
    assert np.allclose(profile.s[loaded] / profile.p[loaded], 0.5, rtol=1e-9)
    raw["model"]["network"] = "kinetic"
    assert 0.3 < float(stress_ratio(scene_from_dict(raw).reference(), 0.5)) < 0.7
