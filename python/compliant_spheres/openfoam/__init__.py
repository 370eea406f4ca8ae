"""OpenFOAM files and runs: writing dictionaries, reading fields at full precision, running
Debian's binaries in the project's environment, and the marked folders the project writes into."""
