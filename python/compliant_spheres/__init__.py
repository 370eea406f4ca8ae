"""compliant_spheres: the Jenkins & Berzi compliant-sphere rheology, its reference and its harness."""

__version__ = "0.1.0"
