"""Duration of a compliant contact (MODEL.md, paper eq. 38)."""

import math


def contact_duration(sigma: float, rho_p: float, youngs_modulus: float | None, divisor: float = 5.0) -> float:
    """τc = (σ/d)(ρp/E)^½, d = 5 by default; zero for rigid spheres (youngs_modulus None)."""
    if youngs_modulus is None:
        return 0.0
    # MODEL.md [choice]: d = 5 as printed, the paper's calibration (ClosureConstants).
    return sigma / divisor * math.sqrt(rho_p / youngs_modulus)
