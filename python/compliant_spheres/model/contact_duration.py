"""Duration of a compliant contact (MODEL.md, paper eq. 38)."""

import math


def contact_duration(sigma: float, rho_p: float, youngs_modulus: float | None) -> float:
    """τc = (σ/5)(ρp/E)^½; zero for rigid spheres (youngs_modulus None)."""
    if youngs_modulus is None:
        return 0.0
    # MODEL.md [choice]: kept as printed, the paper's calibration.
    return sigma / 5.0 * math.sqrt(rho_p / youngs_modulus)
