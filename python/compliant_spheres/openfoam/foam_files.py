"""Write OpenFOAM dictionaries and fields through PyFoam's dictionary writer."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from PyFoam.Basics.DataStructures import Dimension, Field, Vector
from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile

FIELD_CLASSES = {"scalar": "volScalarField", "vector": "volVectorField"}


def write_dictionary(
    path: Path, content: dict[str, Any], object_name: str | None = None, foam_class: str = "dictionary"
) -> Path:
    """Write one OpenFOAM dictionary file (FoamFile header + entries)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    dictionary = ParsedParameterFile(str(path), dontRead=True, createZipped=False)
    dictionary.header = {
        "version": "2.0",
        "format": "ascii",
        "class": foam_class,
        "location": f'"{path.parent.name}"',
        "object": object_name or path.name,
    }
    dictionary.content = content
    dictionary.writeFile()
    return path


def dimensions(mass: int = 0, length: int = 0, time: int = 0, temperature: int = 0) -> Dimension:
    """An OpenFOAM dimension set [kg m s K mol A cd]."""
    return Dimension(mass, length, time, temperature, 0, 0, 0)


def uniform(value: float | Sequence[float]) -> Field:
    """`uniform v` for a scalar or a vector."""
    if isinstance(value, int | float):
        return Field(float(value))
    return Field(Vector(*value))


def nonuniform_vectors(values: Sequence[Sequence[float]]) -> Field:
    """`nonuniform List<vector> N (...)`."""
    return Field([Vector(*v) for v in values], name="List<vector>")


def write_field(
    case: Path, name: str, kind: str, dims: Dimension, internal: Field, boundary: dict[str, dict[str, Any]]
) -> Path:
    """Write a volume field into 0/ of a case."""
    content = {"dimensions": dims, "internalField": internal, "boundaryField": boundary}
    return write_dictionary(
        Path(case) / "0" / name, content, object_name=name, foam_class=FIELD_CLASSES[kind]
    )
