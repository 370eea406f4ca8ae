"""The CSV contract shared with the C++ utility: states in, states + outputs out."""

from __future__ import annotations

import csv
import math
import os
import tempfile
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .model import Closures, CompliantSpheres, Effects, Material
from .model.rheology import check_state

INPUT_COLUMNS: tuple[str, ...] = (
    "phi",
    "shear_rate",
    "div_u",
    "kn",
    "rho_p",
    "sigma",
    "e",
    "mu",
    "beta0",
    "phic",
    "effects",
    "radial",
    "restitution",
)
REQUIRED_COLUMNS: tuple[str, ...] = ("phi", "shear_rate", "rho_p", "sigma", "e", "mu")
OUTPUT_COLUMNS: tuple[str, ...] = (
    "T",
    "p",
    "s",
    "ratio",
    "L",
    "regime",
    "collision_frequency",
    "pPrime",
)


class RowError(ValueError):
    """A bad row of an input table, named by its 1-based data row number."""


def _number(row: dict[str, str], name: str, default: float | None) -> float | None:
    """Read a float column; absent or empty gives the default."""
    text = (row.get(name) or "").strip()
    if not text:
        return default
    try:
        return float(text)
    except ValueError:
        raise ValueError(f"{name} = {text!r} is not a number") from None


def _model_key(row: dict[str, str]) -> tuple:
    """The parameters that define one model (rows sharing them are evaluated together)."""
    return (
        _number(row, "kn", None),
        _number(row, "rho_p", None),
        _number(row, "sigma", None),
        _number(row, "e", None),
        _number(row, "mu", None),
        _number(row, "beta0", 0.0),
        _number(row, "phic", None),
        (row.get("effects") or "all").strip() or "all",
        (row.get("radial") or "seed").strip() or "seed",
        (row.get("restitution") or "JenkinsZhang2002").strip() or "JenkinsZhang2002",
    )


def model_from_key(key: tuple) -> CompliantSpheres:
    """Build (and so validate) the model of one parameter set."""
    kn, rho_p, sigma, e, mu, beta0, phic, effects, radial, restitution = key
    parsed = Effects.parse(effects)
    material = Material(sigma=sigma, rho_p=rho_p, e=e, mu=mu, beta0=beta0, kn=kn, phic=phic)
    return CompliantSpheres(material, parsed, Closures(radial=radial, restitution=restitution))


def format_value(value: object) -> str:
    """Full double precision (repr), `nan` for NaN."""
    if isinstance(value, str):
        return value
    number = float(value)
    return "nan" if math.isnan(number) else repr(number)


def evaluate_rows(rows: Sequence[dict[str, str]]) -> list[dict[str, str]]:
    """Evaluate every row; raise RowError naming the first bad row."""
    groups: dict[tuple, list[int]] = {}
    states = np.zeros((len(rows), 3))
    for index, row in enumerate(rows):
        try:
            missing = [name for name in REQUIRED_COLUMNS if not (row.get(name) or "").strip()]
            if missing:
                raise ValueError(f"missing value for {', '.join(missing)}")
            key = _model_key(row)
            states[index] = (
                _number(row, "phi", None),
                _number(row, "shear_rate", None),
                _number(row, "div_u", 0.0),
            )
            groups.setdefault(key, []).append(index)
            # Validate the state alone now, so the row number is exact.
            check_state(*states[index])
        except ValueError as error:
            raise RowError(f"row {index + 1}: {error}") from None
    results: list[dict[str, str]] = [dict(row) for row in rows]
    for key, members in groups.items():
        try:
            model = model_from_key(key)
        except ValueError as error:
            raise RowError(f"row {members[0] + 1}: {error}") from None
        batch = states[members]
        out = model.evaluate(batch[:, 0], batch[:, 1], batch[:, 2])
        columns = {
            "T": out.T,
            "p": out.p,
            "s": out.s,
            "ratio": out.ratio,
            "L": out.L,
            "regime": out.regime,
            "collision_frequency": out.collision_frequency,
            "pPrime": out.p_prime,
        }
        for position, index in enumerate(members):
            for name in OUTPUT_COLUMNS:
                results[index][name] = format_value(columns[name][position])
    return results


def read_table(path: Path) -> tuple[list[str], list[dict[str, str]]]:
    """Read the input CSV: its header and rows."""
    with open(path, newline="") as handle:
        reader = csv.DictReader(handle)
        header = list(reader.fieldnames or [])
        unknown = [name for name in header if name not in INPUT_COLUMNS]
        if unknown:
            raise ValueError(f"unknown column(s) {', '.join(unknown)}; known: {', '.join(INPUT_COLUMNS)}")
        return header, list(reader)


def write_table_atomically(path: Path, header: Sequence[str], rows: Sequence[dict[str, str]]) -> None:
    """Write a CSV via a temporary file and rename, so no half-written output remains."""
    path = Path(path)
    handle = tempfile.NamedTemporaryFile(
        "w", newline="", dir=path.parent or ".", delete=False, prefix=f".{path.name}.", suffix=".tmp"
    )
    try:
        with handle:
            writer = csv.DictWriter(handle, fieldnames=list(header))
            writer.writeheader()
            writer.writerows(rows)
        os.replace(handle.name, path)
    except BaseException:
        Path(handle.name).unlink(missing_ok=True)
        raise


def evaluate_table(input_path: Path, output_path: Path) -> int:
    """Evaluate an input table into an output table; return the number of rows."""
    header, rows = read_table(Path(input_path))
    results = evaluate_rows(rows)
    write_table_atomically(Path(output_path), [*header, *OUTPUT_COLUMNS], results)
    return len(results)
