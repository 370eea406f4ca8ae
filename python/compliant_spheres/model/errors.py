"""The one error type of the reference: bad input, named with its admissible range."""

from collections.abc import Mapping


def out_of_range(name: str, value: object, admissible: str, why: str = "") -> ValueError:
    """Build the ValueError for an argument outside its admissible range."""
    message = f"{name} = {value!r} is out of range; admissible: {admissible}"
    if why:
        message += f" ({why})"
    return ValueError(message)


def check_name(keyword: str, name: str, table: Mapping[str, object]) -> str:
    """name if it is a key of a closure table; else the ValueError listing the table's names."""
    if name not in table:
        raise out_of_range(keyword, name, " or ".join(table))
    return name
