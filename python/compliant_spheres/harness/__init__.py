"""The harness: scene → plan → OpenFOAM case → run → fields → check → report."""
