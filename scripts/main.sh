#!/usr/bin/env bash
# The main job: the four-quadrant sail of paper 000 — tensors, generalized centres of
# pressure, force and moment over a sweep of sun angles — printed, and plotted to
# out/four_quadrant.png.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$ROOT"
MPLBACKEND=Agg "$PY" examples/four_quadrant.py --out out/four_quadrant.png
