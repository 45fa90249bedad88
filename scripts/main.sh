#!/usr/bin/env bash
# The main job: the four-quadrant sail of paper 000 — tensors, generalized centres of
# pressure, force and moment over a sweep of sun angles — printed, and plotted to
# out/four_quadrant.png; then every reproduction script of both papers at the papers'
# settings (Table 1 and Figs 14-16 over a year; about 4 minutes on this project's 2-core
# machine), each figure and its printed values in out/reproduce/REPORT.md. With --quick the
# reproductions take their smoke settings (coarse grids, 10-day missions; under a minute).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$ROOT"
MPLBACKEND=Agg "$PY" examples/four_quadrant.py --out out/four_quadrant.png
MPLBACKEND=Agg "$PY" -m solarsail reproduce ${1:+"$1"} --out out/reproduce
