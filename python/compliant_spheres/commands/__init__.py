"""The subcommands of `compliant-spheres`, one module each (register + handle)."""
