#!/usr/bin/env bash
# Runs every cargo-fuzz target of fuzz/ (the OBJ and STL mesh readers, the sail JSON
# documents and the mission TOML file of sail-core) for SECONDS each (default 150), on the
# committed seed corpus.
# Needs a nightly toolchain and cargo-fuzz (`cargo install cargo-fuzz`); not part of CI.
# A crash leaves its input in fuzz/artifacts/TARGET/ and stops the script with its status.
#   usage: scripts/fuzz_rust.sh [SECONDS] [TARGET...]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SECONDS_EACH="${1:-150}"
shift || true
cd "$ROOT/fuzz"
if [ "$#" -gt 0 ]; then
  TARGETS=("$@")
else
  mapfile -t TARGETS < <(cargo +nightly fuzz list)
fi
for t in "${TARGETS[@]}"; do
  echo "== $t: ${SECONDS_EACH}s"
  # the corpus is fuzz/corpus/$t: its seed_* files are committed, what a run adds is not
  cargo +nightly fuzz run "$t" -- -max_total_time="$SECONDS_EACH" -max_len=65536
done
