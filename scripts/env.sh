# Sourced by main.sh and test.sh: a virtual environment in .venv with the build and test
# tools, and the solarsail wheel built from this checkout and installed into it.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="$ROOT/.venv"
PY="$VENV/bin/python"
if [ ! -x "$PY" ]; then
  python3 -m venv "$VENV"
fi
"$PY" -m pip install --quiet --disable-pip-version-check "maturin>=1.16,<2" "numpy>=1.24" "matplotlib>=3.7" "pytest>=8" "pymsis>=0.10" "hypothesis>=6.100" "dask[distributed]>=2024.1" "pyarrow>=14" "tqdm>=4.60" "mypy>=1.10"
WHEELS="$ROOT/target/wheels-local"
rm -rf "$WHEELS"
(cd "$ROOT" && "$VENV/bin/maturin" build --release --quiet --out "$WHEELS" --interpreter "$PY")
"$PY" -m pip install --quiet --disable-pip-version-check --force-reinstall --no-deps "$WHEELS"/solarsail-*.whl
