"""The five effects of MODEL.md, each a switch a scene turns on or off, and the transport effect `conduction`.

The five are the local core's switches (MODEL.md "The effects"); `all` means those five. `conduction`
(issue 30, docs/model-notes.md "Conduction") is not one of them: it makes T obey its balance with a flux
instead of the local solve, so it is named on top of them, `all+conduction`, off by default. The local
model (CompliantSpheres.evaluate) ignores it; the OpenFOAM model and the 1-D chute with conduction act on it.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

from .errors import out_of_range

EFFECT_NAMES: tuple[str, ...] = (
    "pairDistribution",
    "friction",
    "correlation",
    "compliance",
    "contactNetwork",
)
TRANSPORT_EFFECTS: tuple[str, ...] = ("conduction",)  # on top of the local ones; never part of `all`


@dataclass(frozen=True)
class Effects:
    """Which effects of the theory are on (MODEL.md "The effects")."""

    pairDistribution: bool = True
    friction: bool = True
    correlation: bool = True
    compliance: bool = True
    contactNetwork: bool = True
    conduction: bool = False  # T transported with a flux (issue 30); not part of `all`

    def __post_init__(self) -> None:
        """Reject the one inconsistent combination."""
        if self.contactNetwork and not self.compliance:
            raise out_of_range("effects", self.spelling(), "contactNetwork only together with compliance")

    @classmethod
    def all(cls) -> Effects:
        """The full model."""
        return cls()

    @classmethod
    def none(cls) -> Effects:
        """The simplest kinetic theory of section 2."""
        return cls(False, False, False, False, False)

    @classmethod
    def parse(cls, spelling: str | Effects | None) -> Effects:
        """Read `all`, `none` or names joined by `+` (an empty string means all; `+` alone is an error)."""
        if isinstance(spelling, Effects):
            return spelling
        text = (spelling or "all").strip()
        names = [name.strip() for name in text.replace(",", "+").split("+") if name.strip()]
        conduction = "conduction" in names
        local = [name for name in names if name not in TRANSPORT_EFFECTS]
        if local == ["all"]:
            return replace(cls.all(), conduction=conduction)
        if local == ["none"]:
            return replace(cls.none(), conduction=conduction)
        unknown = [name for name in local if name not in EFFECT_NAMES]
        if unknown or not local:  # "+" alone, or conduction alone, names no local effect
            raise out_of_range(
                "effects",
                text,
                "all, none or names joined by + from " + ", ".join(EFFECT_NAMES) + ", each optionally "
                "with +conduction (e.g. all+conduction)",
            )
        return cls(**{name: name in local for name in EFFECT_NAMES}, conduction=conduction)

    def enabled(self) -> tuple[str, ...]:
        """Names of the effects that are on, in MODEL.md's order, then `conduction` if on."""
        return tuple(f.name for f in fields(self) if getattr(self, f.name))

    def local(self) -> Effects:
        """The same local effects without conduction (what the local core sees)."""
        return replace(self, conduction=False)

    def spelling(self) -> str:
        """The inverse of `parse`: `all`, `none` or names joined by `+`, then `+conduction` if on."""
        on = tuple(name for name in EFFECT_NAMES if getattr(self, name))
        text = "all" if len(on) == len(EFFECT_NAMES) else ("+".join(on) if on else "none")
        return text + "+conduction" if self.conduction else text

    def without(self, name: str) -> Effects:
        """The same set with one effect off (contactNetwork goes with compliance)."""
        if name not in EFFECT_NAMES + TRANSPORT_EFFECTS:
            raise out_of_range("effect", name, ", ".join(EFFECT_NAMES + TRANSPORT_EFFECTS))
        values = {n: getattr(self, n) for n in EFFECT_NAMES + TRANSPORT_EFFECTS}
        values[name] = False
        if name == "compliance":
            values["contactNetwork"] = False
        return Effects(**values)
