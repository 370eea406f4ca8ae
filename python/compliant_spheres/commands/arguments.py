"""Argument types shared by the commands."""


def floats(text: str) -> list[float]:
    """Parse a comma-separated list of numbers."""
    return [float(item) for item in text.split(",") if item.strip()]
