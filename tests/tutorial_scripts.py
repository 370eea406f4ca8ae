"""The tutorials' own comparison scripts (tutorials/<name>/compare.py), imported by path for tests."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType

TUTORIALS = Path(__file__).resolve().parent.parent / "tutorials"


def compare_script(tutorial: str) -> ModuleType:
    """tutorials/<tutorial>/compare.py as a module (loaded once)."""
    name = f"tutorial_{tutorial}_compare"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, TUTORIALS / tutorial / "compare.py")
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module  # before exec: dataclasses look their module up
        spec.loader.exec_module(module)
    return sys.modules[name]
