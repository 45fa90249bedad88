#!/usr/bin/env bash
# The main job: the four-quadrant sail of paper 000 — tensors, generalized centres of
# pressure, force and moment over a sweep of sun angles — printed, and plotted to
# out/four_quadrant.png; then every reproduction script of both papers in its quick form
# (coarse grids, 10-day missions; under a minute here), each figure and its printed values
# in out/reproduce/REPORT.md. `solarsail reproduce --out DIR` without --quick runs the
# papers' settings (the one-year missions: several minutes).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$ROOT"
MPLBACKEND=Agg "$PY" examples/four_quadrant.py --out out/four_quadrant.png
MPLBACKEND=Agg "$PY" -m solarsail reproduce --quick --out out/reproduce
