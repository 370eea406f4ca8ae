"""The five effects of MODEL.md, each a switch a scene turns on or off."""

from __future__ import annotations

from dataclasses import dataclass, fields

from .errors import out_of_range

EFFECT_NAMES: tuple[str, ...] = (
    "pairDistribution",
    "friction",
    "correlation",
    "compliance",
    "contactNetwork",
)


@dataclass(frozen=True)
class Effects:
    """Which effects of the theory are on (MODEL.md "The effects")."""

    pairDistribution: bool = True
    friction: bool = True
    correlation: bool = True
    compliance: bool = True
    contactNetwork: bool = True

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
        if text == "all":
            return cls.all()
        if text == "none":
            return cls.none()
        names = [name.strip() for name in text.replace(",", "+").split("+") if name.strip()]
        unknown = [name for name in names if name not in EFFECT_NAMES]
        if unknown or not names:  # "+" alone names no effect: neither all nor none
            raise out_of_range(
                "effects", text, "all, none or names joined by + from " + ", ".join(EFFECT_NAMES)
            )
        return cls(**{name: name in names for name in EFFECT_NAMES})

    def enabled(self) -> tuple[str, ...]:
        """Names of the effects that are on, in MODEL.md's order."""
        return tuple(f.name for f in fields(self) if getattr(self, f.name))

    def spelling(self) -> str:
        """The inverse of `parse`: `all`, `none` or names joined by `+`."""
        on = self.enabled()
        if len(on) == len(EFFECT_NAMES):
            return "all"
        return "+".join(on) if on else "none"

    def without(self, name: str) -> Effects:
        """The same set with one effect off (contactNetwork goes with compliance)."""
        if name not in EFFECT_NAMES:
            raise out_of_range("effect", name, ", ".join(EFFECT_NAMES))
        values = {n: getattr(self, n) for n in EFFECT_NAMES}
        values[name] = False
        if name == "compliance":
            values["contactNetwork"] = False
        return Effects(**values)
