"""The one error type of the reference: bad input, named with its admissible range."""


def out_of_range(name: str, value: object, admissible: str, why: str = "") -> ValueError:
    """Build the ValueError for an argument outside its admissible range."""
    message = f"{name} = {value!r} is out of range; admissible: {admissible}"
    if why:
        message += f" ({why})"
    return ValueError(message)
