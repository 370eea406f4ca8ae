#!/bin/bash
# Create or update the project's Python environment (.venv in the checkout, ignored by git).
# Idempotent and quiet when done before: the install is redone only when
# python/pyproject.toml changes (its hash is the stamp).
# Usage: etc/python-env.sh        (prints nothing when the environment is current)
set -eu
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
venv="$top/.venv"
python=/usr/bin/python3
[ -x "$python" ] || python=$(command -v python3)
# The checkout the package's runs use (compliant_spheres.openfoam.environment reads it)
record="$venv/compliant-spheres-checkout"
if [ -x "$venv/bin/python" ] && [ "$(cat "$record" 2>/dev/null)" != "$top" ]; then
    echo "$top" > "$record"
fi
stamp="$venv/.installed-$(sha256sum "$top/python/pyproject.toml" | cut -c1-16)"
[ -f "$stamp" ] && exit 0
echo "python-env: setting up $venv (once; about a minute)"
[ -x "$venv/bin/python" ] || "$python" -m venv "$venv"
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check -e "$top/python[test]" \
    > "$venv/pip-install.log" 2>&1 || { tail -20 "$venv/pip-install.log"; exit 1; }
echo "$top" > "$record"
rm -f "$venv"/.installed-*
touch "$stamp"
