"""`python -m compliant_spheres` is the `compliant-spheres` command."""

from .cli import main

raise SystemExit(main())
