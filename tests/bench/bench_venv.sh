#!/usr/bin/env bash
# Makes sure VENV (argument 1) exists and holds bench/requirements.txt, as bench/run.sh leaves it: the
# scale-out tests run there. Needs python3 with venv and access to PyPI (or a pip cache) the first time;
# if either is missing this fails, and ctest does not run the tests that need the venv.
set -euo pipefail
venv=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv" || { echo "bench venv: cannot create $venv with python3 -m venv" >&2; exit 1; }
fi
"$venv/bin/pip" install -q --disable-pip-version-check -r "$root/bench/requirements.txt" ||
  { echo "bench venv: pip could not install bench/requirements.txt into $venv" >&2; exit 1; }
"$venv/bin/python" -c "import dask, distributed" ||
  { echo "bench venv: $venv has no dask/distributed after installing the requirements" >&2; exit 1; }
