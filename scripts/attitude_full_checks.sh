#!/usr/bin/env bash
# The full runs of the constrained-attitude checks that CI runs on small samples
# (crates/sail-core/tests/attitude_solver.rs), in release:
#   - the solver against a polished 720 x 360 grid over (alpha_N, beta_N) on 10^4 random
#     conditions (Sun over the sphere, 300-1000 km, a0 0.05-0.5 mm/s^2, both signs of
#     cos theta, both constraint sets); prints the worst shortfall;
#   - the fast path of the paper's law against the general Clarabel solve on 10^4 cases.
#   bash scripts/attitude_full_checks.sh [CASES]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
CASES="${1:-10000}"
ATTITUDE_GRID_CASES="$CASES" cargo test --release -p sail-core --test attitude_solver \
  solver_beats_the_polished_grid_on_random_conditions -- --nocapture
ATTITUDE_CASES="$CASES" cargo test --release -p sail-core --test attitude_solver \
  the_fast_path_agrees_with_the_general_solver -- --nocapture
