"""DEM ground truth with LAMMPS: steady homogeneous shear of frictional, compliant spheres.

One job per module: settings.py ([dem] section), scene.py (DEM scene loader), contact.py
(spring–dashpot parameters from e, μ, κ*), lammps_input.py (the LAMMPS inputs), runner.py
(running LAMMPS with a progress bar, resumable), averaging.py (block averages), point.py (one
DEM point: write, run, average, keep together), collision.py (binary-collision check),
compare.py (DEM against the reference curves).
"""
