#!/usr/bin/env bash
# Every test: formatting, lints, the API docs, the Rust workspace tests (unit, integration,
# property and doc tests), then the wheel built, installed into .venv and tested with pytest.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
cargo fmt --all --check
cargo clippy --workspace --all-targets -- -D warnings
# the API docs build without warnings (broken intra-doc links fail)
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps
cargo test --workspace
source "$ROOT/scripts/env.sh"
cd "$ROOT"
MPLBACKEND=Agg "$PY" -m pytest python/tests -q
