"""docs/reference.md (issue 34): the page equals what `compliant-spheres reference` writes now, and
the keyword tables it is written from (openfoam/keywords.py) equal what the C++ readers accept."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import pytest

from compliant_spheres.cli import main
from compliant_spheres.model import PRESETS, RADIAL_DISTRIBUTIONS
from compliant_spheres.model.conductivity import CONDUCTIVITIES
from compliant_spheres.openfoam.keywords import (
    BUMPY_BASE_TEMPERATURE,
    COMPLIANT_SPHERES_COEFFS,
    DICTIONARIES,
    MU_I_COEFFS,
    PENDING,
    UNIFORM_ACCELERATION_SOURCE,
    Dictionary,
)
from compliant_spheres.reference_page import DEFAULT_OUTPUT, field_comments, render
from compliant_spheres.scenes.registry import SCENE_KINDS
from compliant_spheres.scenes.schema import SECTIONS

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "src"
PAGE = ROOT / DEFAULT_OUTPUT
READER = SRC / "twoPhaseEuler/particlePhase/particleCoefficientReader.C"  # what both readers share
LITERAL = re.compile(r'"([A-Za-z_][A-Za-z0-9_]*)"')
# a dictionary read: dict_.found("x"), coeffs_.get<vector>("x"), dict.getOrDefault<scalar>("x", …), …
READ = re.compile(
    r"\b\w+\s*\.\s*(?:found|lookup|get|getOrDefault|lookupOrDefault|readIfPresent|getCheck"
    r"|getCheckOrDefault|readEntry|lookupOrAddDefault)\s*(?:<[^<>()]*>)?\s*\(\s*\"(\w+)\""
)
# what a patch field's or an fv::option's base class reads for it
GENERIC = {"type", "patchType", "active", "refValue", "refGradient", "valueFraction"}


def accepted_list(source: Path) -> set[str]:
    """The keyword list a particleCoefficientReader is constructed with (its allowed keywords)."""
    text = source.read_text()
    match = re.search(r"particleCoefficientReader\s*\(\s*dict\s*,\s*\{(.*?)\}", text, re.DOTALL)
    assert match is not None, f"{source}: no particleCoefficientReader(dict, {{...}}) keyword list"
    return set(LITERAL.findall(match.group(1)))


def read_literals(source: Path) -> set[str]:
    """Every keyword a C++ file reads from a dictionary by a string literal."""
    return set(READ.findall(source.read_text())) - GENERIC


def core_keywords() -> set[str]:
    """The closure keywords the core names (`const char* const …Keyword = "…";`)."""
    found = set()
    for header in (SRC / "compliantSpheres").rglob("*.H"):
        found.update(re.findall(r'const\s+char\s*\*\s*const\s+\w+Keyword\s*=\s*"(\w+)"', header.read_text()))
    return found


def sources_of(class_name: str) -> list[Path]:
    """The .C files of a C++ class under src/ (lnInclude's links excluded)."""
    return [p for p in SRC.rglob(f"{class_name}*.C") if "lnInclude" not in p.parts]


def names(dictionary: Dictionary) -> set[str]:
    """The keywords of a table."""
    return {keyword.name for keyword in dictionary.keywords}


def assert_same(dictionary: Dictionary, cpp: set[str]) -> None:
    """The table's keywords equal the C++'s, but for the ones being added (PENDING) not there yet."""
    pending = PENDING.get(dictionary.name, frozenset())
    table = names(dictionary)
    assert table - cpp <= pending, f"{dictionary.name}: in the table, not read by the C++: {table - cpp}"
    assert cpp - table == set(), f"{dictionary.name}: read by the C++, not in the table: {cpp - table}"


def test_compliant_spheres_coeffs_equal_the_cpp_keyword_list() -> None:
    """compliantSpheresCoeffs: the table = the reader's allowed list; everything the reader reads by
    name, and every closure keyword of the core, is in that list."""
    source = SRC / "twoPhaseEuler/compliantSpheresCoefficients/compliantSpheresCoefficients.C"
    accepted = accepted_list(source)
    assert {"sigma", "e", "mu", "effects", "closures", "pressureFlux", "Prt"} <= accepted
    assert_same(COMPLIANT_SPHERES_COEFFS, accepted)
    assert read_literals(source) <= accepted
    calls = set(re.findall(r'\b(?:optional|required|phaseProperty)\s*\(\s*"(\w+)"', source.read_text()))
    assert calls and calls <= accepted
    assert read_literals(READER) <= accepted
    assert core_keywords() <= accepted
    assert (core_keywords() & accepted) >= {"radialDistribution", "closures", "networkOnset"}


def test_mu_i_coeffs_equal_the_cpp_keyword_list() -> None:
    """muICoeffs: the table = the reader's allowed list, which holds every keyword it reads."""
    source = SRC / "twoPhaseEuler/muIModel/muICoefficients.C"
    accepted = accepted_list(source)
    assert_same(MU_I_COEFFS, accepted)
    assert read_literals(source) | read_literals(READER) <= accepted
    calls = set(re.findall(r'\b(?:optional|required|phaseProperty)\s*\(\s*"(\w+)"', source.read_text()))
    assert calls and calls <= accepted


def test_uniform_acceleration_source_equals_what_the_cpp_reads() -> None:
    """uniformAccelerationSource: the table = the keywords its .C reads from its coefficients."""
    (source,) = sources_of("uniformAccelerationSource")
    cpp = read_literals(source)
    assert cpp == {"fields", "acceleration"}
    assert_same(UNIFORM_ACCELERATION_SOURCE, cpp)


def test_bumpy_base_temperature_equals_what_the_cpp_reads() -> None:
    """bumpyBaseTemperature: the table = the keywords its .C reads (`value` included: the patch field
    reads it itself)."""
    sources = sources_of("bumpyBaseTemperature")
    cpp = set().union(*(read_literals(path) for path in sources))
    assert len(sources) == 1 and "restitution" in cpp
    assert_same(BUMPY_BASE_TEMPERATURE, cpp)


def test_pending_keywords_are_only_tolerated_where_absent() -> None:
    """PENDING names table keywords (a wrong name there would tolerate nothing)."""
    tables = {dictionary.name: dictionary for dictionary in DICTIONARIES}
    for name, pending in PENDING.items():
        assert pending <= names(tables[name]), name


def test_the_check_fails_when_the_cpp_gains_or_loses_a_keyword() -> None:
    """The comparison above fails both ways: a keyword the C++ gained, one it lost."""
    accepted = names(MU_I_COEFFS)
    with pytest.raises(AssertionError, match="not in the table"):
        assert_same(MU_I_COEFFS, accepted | {"newKeyword"})
    with pytest.raises(AssertionError, match="not read by the C"):
        assert_same(MU_I_COEFFS, accepted - {"I0"})


def test_every_keyword_has_a_default_a_range_and_a_meaning() -> None:
    """No empty cell in the keyword tables."""
    for dictionary in DICTIONARIES:
        for keyword in dictionary.keywords:
            assert keyword.default and keyword.admissible and keyword.meaning, (dictionary.name, keyword)


def test_the_page_is_what_the_generator_writes() -> None:
    """docs/reference.md is current: regenerate it with `compliant-spheres reference`."""
    assert PAGE.read_text() == render(), "docs/reference.md is stale: run `compliant-spheres reference`"


def test_the_page_names_every_keyword_closure_kind_and_section() -> None:
    """What the page is for: a user finds each of these in it."""
    page = render()
    for dictionary in DICTIONARIES:
        assert f"### `{dictionary.name}`" in page
        for keyword in dictionary.keywords:
            assert f"| `{keyword.name}` |" in page
    for name in (*RADIAL_DISTRIBUTIONS, *CONDUCTIVITIES, *PRESETS):
        assert f"`{name}`" in page
    for kind in SCENE_KINDS:
        assert f"### `{kind}`" in page
    for section in ("scene", "material", *SECTIONS, "plan", "dem"):
        assert f"### [{section}]" in page
    assert "| `max_courant` |" in page and "| `bed_depth` |" in page


def test_the_command_writes_and_checks_the_page(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    """`reference --output` writes it; `--check` passes on it and fails (exit 1) on a stale or a
    missing page, writing nothing."""
    page = tmp_path / "reference.md"
    assert main(["reference", "--check", "--output", str(page)]) == 1
    assert not page.exists() and "is missing" in capsys.readouterr().err
    assert main(["reference", "--output", str(page)]) == 0
    assert page.read_text() == render()
    assert main(["reference", "--check", "--output", str(page)]) == 0
    page.write_text(render().replace("| `nuMax` | 1e3 |", "| `nuMax` | 1e4 |"))
    assert main(["reference", "--check", "--output", str(page)]) == 1
    assert "differs from the code" in capsys.readouterr().err


@dataclass(frozen=True)
class Commented:
    """A dataclass whose fields carry their meanings as comments, as the scene sections do."""

    plain: int = 1
    beside: float = 2.0  # a comment beside
    # a comment above,
    # on two lines
    above: str = "x"  # and one beside
    after: int = 3


def test_field_meanings_are_the_comments_above_and_beside() -> None:
    """The comment beside a field, with the comment lines right above it; not the one of the field
    before."""
    assert field_comments(Commented) == {
        "plain": "",
        "beside": "a comment beside",
        "above": "a comment above, on two lines and one beside",
        "after": "",
    }
