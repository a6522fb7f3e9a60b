#!/usr/bin/env bash
# The README's install of the Python client works without network: a venv that sees
# Debian's packages (python3-wheel, setuptools), pip without an index or build isolation.
set -euo pipefail
src="$(cd "$(dirname "$0")/../.." && pwd)/clients/python"
python=${PYTHON:-/usr/bin/python3}
venv=$(mktemp -d /tmp/cogddn-venv-XXXXXX)
trap 'rm -rf "$venv"' EXIT
"$python" -m venv --system-site-packages "$venv"
# From a copy: pip's setuptools build writes build/ and *.egg-info beside the sources.
cp -r "$src" "$venv/src"
"$venv/bin/pip" install -q --no-index --no-build-isolation "$venv/src"
cd "$venv"
"$venv/bin/python" -c 'import cogddn, sys; assert cogddn.Env.ACTIONS[-1] == "Done"; print("installed cogddn", cogddn.__version__, "from", cogddn.__file__)'
