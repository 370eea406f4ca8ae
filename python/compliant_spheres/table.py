"""The CSV contract shared with the C++ utility: states in, states + outputs out.

One contract, the same in both tools (compliantSpheresEvaluate.C): a header row naming known
columns, each once (a UTF-8 byte-order mark is skipped); one row per non-blank line with as many
fields as the header; quotes as RFC 4180 within a line. A bad file, header or row stops the tool
with `<input>: <what is wrong>` naming the row and column, exit status 2, and no output file.
An admissible state whose result overflows double precision is such an error too, never a NaN.
"""

from __future__ import annotations

import csv
import math
import os
import tempfile
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import TextIO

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
    "correlation",
    "critical",
    "preset",  # empty: the default closures (MODEL.md); it sets the closures above unless they are given
    "network",  # appended after preset: the columns before it keep their order and meaning
    "onset",  # appended after network, likewise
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
    "Gamma",  # appended last: the columns before it keep their order and meaning
)


CHUNK_ROWS = 50_000  # rows evaluated at a time: memory stays bounded for any table length
FINITE_COLUMNS: tuple[str, ...] = ("T", "p", "s", "ratio", "L", "collision_frequency", "pPrime", "Gamma")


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
        *(
            (row.get(name) or "").strip()
            for name in ("preset", "radial", "restitution", "correlation", "critical", "network", "onset")
        ),
    )


def model_from_key(key: tuple) -> CompliantSpheres:
    """Build (and so validate) the model of one parameter set."""
    kn, rho_p, sigma, e, mu, beta0, phic, effects, *names = key
    parsed = Effects.parse(effects)
    material = Material(sigma=sigma, rho_p=rho_p, e=e, mu=mu, beta0=beta0, kn=kn, phic=phic)
    return CompliantSpheres(material, parsed, Closures.of_preset(*names))


def format_value(value: object) -> str:
    """Full double precision (repr), `nan` for NaN."""
    if isinstance(value, str):
        return value
    number = float(value)
    return "nan" if math.isnan(number) else repr(number)


def split_record(line: str) -> list[str] | None:
    """One CSV record's fields (RFC 4180 quotes within the line); None on an unterminated quote."""
    if '"' not in line:  # no quotes: the fields are what lies between the commas (most tables)
        return line.split(",")
    fields, field, quoted, i = [], [], False, 0
    while i < len(line):
        c = line[i]
        if quoted:
            if c == '"' and line[i + 1 : i + 2] == '"':
                field.append('"')
                i += 1
            elif c == '"':
                quoted = False
            else:
                field.append(c)
        elif c == '"':
            quoted = True
        elif c == ",":
            fields.append("".join(field))
            field = []
        else:
            field.append(c)
        i += 1
    fields.append("".join(field))
    return None if quoted else fields


def _text_lines(path: Path) -> Iterator[str]:
    """The lines of a text file, without line ends or a byte-order mark; a NUL byte is an error."""
    with open(path, "rb") as handle:
        for number, raw in enumerate(handle, start=1):
            if b"\0" in raw:
                raise RowError(f"line {number} holds a NUL byte: not a text CSV file")
            line = raw.decode("utf-8", errors="replace").rstrip("\n").rstrip("\r")
            yield line.removeprefix("\ufeff") if number == 1 else line


def parse_header(line: str | None) -> list[str]:
    """The header's column names, checked: known, each once, the required ones present."""
    if line is None:
        raise RowError("the input is empty (a header row is needed)")
    fields = split_record(line)
    if fields is None:
        raise RowError("header: unterminated quote")
    names = [name.strip() for name in fields]
    unknown = [f"'{name}'" for name in names if name not in INPUT_COLUMNS]
    for name in names:
        if name in INPUT_COLUMNS and names.count(name) > 1:
            raise RowError(f"header: column {name} is given twice")
    if unknown:
        raise RowError(f"header: unknown column(s) {', '.join(unknown)}; known: {', '.join(INPUT_COLUMNS)}")
    missing = [name for name in REQUIRED_COLUMNS if name not in names]
    if missing:
        raise RowError(f"header: missing column(s) {', '.join(missing)}")
    return names


def read_rows(path: Path, chunk: int = CHUNK_ROWS) -> tuple[list[str], str, Iterator[list[tuple[str, dict]]]]:
    """The header names, the header line, and the data rows in chunks of (line, row) pairs."""
    lines = _text_lines(Path(path))
    header_line = next(lines, None)
    names = parse_header(header_line)

    def chunks() -> Iterator[list[tuple[str, dict]]]:
        batch: list[tuple[str, dict]] = []
        number = 0
        for line in lines:
            if not line:
                continue  # blank lines are not rows
            number += 1
            fields = split_record(line)
            if fields is None:
                raise RowError(f"row {number}: unterminated quote")
            if len(fields) != len(names):
                raise RowError(f"row {number}: has {len(fields)} fields, the header has {len(names)}")
            batch.append((line, dict(zip(names, fields, strict=True))))
            if len(batch) == chunk:
                yield batch
                batch = []
        if batch:
            yield batch

    return names, str(header_line), chunks()


def evaluate_rows(rows: Sequence[dict[str, str]], first_row: int = 1) -> list[dict[str, str]]:
    """Evaluate every row; raise RowError naming the first bad row (numbered from first_row)."""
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
        except ValueError as error:
            raise RowError(f"row {index + first_row}: {error}") from None
    _check_states(states, first_row)
    results: list[dict[str, str]] = [dict(row) for row in rows]
    for key, members in groups.items():
        try:
            model = model_from_key(key)
        except ValueError as error:
            raise RowError(f"row {members[0] + first_row}: {error}") from None
        batch = states[members]
        with np.errstate(all="ignore"):  # overflow is reported below, by row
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
            "Gamma": out.Gamma,
        }
        _check_finite(columns, [rows[m] for m in members], [m + first_row for m in members])
        for position, index in enumerate(members):
            for name in OUTPUT_COLUMNS:
                results[index][name] = format_value(columns[name][position])
    return results


def _check_states(states: np.ndarray, first_row: int) -> None:
    """Every state within MODEL.md's ranges; the first bad one is named by its row."""
    phi, rate, div = states.T
    bad = ~((phi >= 0) & (phi < 1) & (rate >= 0) & np.isfinite(rate) & np.isfinite(div))
    if np.any(bad):
        index = int(np.argmax(bad))
        try:
            check_state(*states[index])
        except ValueError as error:
            raise RowError(f"row {index + first_row}: {error}") from None


def overflow_message(columns: Mapping[str, np.ndarray], row: Mapping[str, str], position: int) -> str | None:
    """Why an admissible state's result is not a finite number (None when it is finite); the state
    is quoted as written (row's texts), as the C++ tool does."""
    if str(columns["regime"][position]) == "inadmissible":
        return None  # NaN is the documented answer there (MODEL.md)
    for name in FINITE_COLUMNS:
        value = float(columns[name][position])
        if not math.isfinite(value):
            rate, div = (row.get("shear_rate") or "").strip(), (row.get("div_u") or "").strip() or "0"
            return (
                f"{name} = {format_value(value)} at shear_rate = {rate}, div_u = {div}: "
                "the state is beyond what the model can represent in double precision; admissible: "
                "states whose stresses stay finite (|shear_rate|, |div_u| far below 1e150/sigma 1/s)"
            )
    return None


def _check_finite(
    columns: Mapping[str, np.ndarray], rows: Sequence[Mapping[str, str]], numbers: Sequence[int]
) -> None:
    """An admissible state whose result overflows is an error naming its row (never a NaN result)."""
    finite = np.ones(len(numbers), dtype=bool)
    for name in FINITE_COLUMNS:
        finite &= np.isfinite(np.asarray(columns[name], dtype=float))
    for position in np.flatnonzero(~finite):
        message = overflow_message(columns, rows[position], int(position))
        if message is not None:
            raise RowError(f"row {numbers[position]}: {message}")


@contextmanager
def atomic_text_file(path: Path) -> Iterator[TextIO]:
    """A file to write that appears at `path` only once the block ends without error (temporary + rename)."""
    path = Path(path)
    handle = tempfile.NamedTemporaryFile(
        "w", newline="", dir=path.parent or ".", delete=False, prefix=f".{path.name}.", suffix=".tmp"
    )
    try:
        with handle:
            yield handle
        os.replace(handle.name, path)
    except BaseException:
        Path(handle.name).unlink(missing_ok=True)
        raise


def write_table_atomically(path: Path, header: Sequence[str], rows: Sequence[dict[str, str]]) -> None:
    """Write a CSV via a temporary file and rename, so no half-written output remains."""
    with atomic_text_file(path) as handle:
        writer = csv.DictWriter(handle, fieldnames=list(header))
        writer.writeheader()
        writer.writerows(rows)


def evaluate_table(input_path: Path, output_path: Path) -> int:
    """Evaluate an input table into an output table, chunk by chunk; return the number of rows.

    The output is written through a temporary file and renamed at the end: a bad row leaves no
    output at all (the same contract as the C++ compliantSpheresEvaluate).
    """
    try:
        return _evaluate_table(Path(input_path), Path(output_path))
    except RowError as error:
        raise RowError(f"{input_path}: {error}") from None
    except OSError as error:
        if error.filename is not None and Path(error.filename) == Path(input_path):
            raise RowError(f"{input_path}: cannot read: {error.strerror}") from None
        raise RowError(f"cannot write {output_path}: {error.strerror}") from None


def _evaluate_table(input_path: Path, output_path: Path) -> int:
    """evaluate_table's work (errors not yet named by the input)."""
    _, header_line, chunks = read_rows(input_path)
    count = 0
    with atomic_text_file(output_path) as handle:
        handle.write(",".join([header_line, *OUTPUT_COLUMNS]) + "\n")
        for batch in chunks:
            results = evaluate_rows([row for _, row in batch], first_row=count + 1)
            handle.writelines(
                line + "," + ",".join(result[name] for name in OUTPUT_COLUMNS) + "\n"
                for (line, _), result in zip(batch, results, strict=True)
            )
            count += len(batch)
    return count
