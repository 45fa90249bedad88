#!/usr/bin/env python
"""The long run of the generated-input suite (python/tests/test_generated_inputs.py).

    .venv/bin/python scripts/fuzz_python.py --calls 1000000 [--workers 2] [--seed 1]
        [--report fuzz-report.md] [--only 'Sail.'] [--timeout 10] [--hard-cap 25]

Draws calls for every entry of the strategy table (python/tests/fuzz_strategies.py) in rounds,
with a new hypothesis seed each round, runs them in the isolated worker pool of
python/tests/fuzz_harness.py (RLIMIT_AS 2 GiB, a time bound per call) and writes a report of
every distinct failure: function, kind (panic, crash, out of memory, timeout, wrong exception
type, message names no argument, non-finite result, ...), exception type, message head, how
often, and the shortest reproducer seen. The report is rewritten after every round, so an
interrupted run keeps what it found. Exit status 1 if anything was found.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python" / "tests"))

import fuzz_harness as h  # noqa: E402
from fuzz_strategies import ENTRIES, run_entry  # noqa: E402


def write_report(path: Path, book: h.FailureBook, stats: dict, made: int, started: float, args) -> None:
    rows = sorted(book.classes.values(), key=lambda c: (c["function"], c["kind"], c.get("exc_type", "")))
    lines = [
        "# solarsail generated-input report",
        "",
        f"{made} calls (seed {args.seed}, {args.workers} workers, {args.timeout:g} s per call, "
        f"RLIMIT_AS {args.memory_gib:g} GiB) in {time.time() - started:.0f} s; {len(rows)} distinct failure classes.",
        "",
        "Reproducers assume `import numpy as np, solarsail as ss` and `fuzz_harness` from python/tests on sys.path.",
        "",
        "| function | kind | exception | count | message head |",
        "| --- | --- | --- | ---: | --- |",
    ]
    for c in rows:
        msg = c.get("message", "").replace("|", "\\|").replace("\n", " ")[:120]
        lines.append(f"| `{c['function']}` | {c['kind']} | {c.get('exc_type', '')} | {c['count']} | {msg} |")
    lines += ["", "## Reproducers", ""]
    for i, c in enumerate(rows, 1):
        lines += [f"### {i}. `{c['function']}`: {c['kind']} {c.get('exc_type', '')}", "",
                  f"message: {c.get('message', '')[:500]}", ""]
        if c.get("detail"):
            lines += [c["detail"], ""]
        lines += ["```python", c["reproducer"], "```", ""]
    lines += ["## Calls per entry", "", "| entry | calls | returned | raised | crashes/timeouts |", "| --- | ---: | ---: | ---: | ---: |"]
    for name in sorted(stats):
        s = stats[name]
        lines.append(f"| `{name}` | {s['submitted']} | {s['returned']} | {s['raised']} | {s['hard']} |")
    path.write_text("\n".join(lines) + "\n")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--calls", type=int, default=100_000, help="total generated calls (default 1e5)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--report", type=Path, default=Path("fuzz-report.md"))
    ap.add_argument("--only", default="", help="run only the entries whose name contains this")
    ap.add_argument("--timeout", type=float, default=h.CALL_TIMEOUT_S, help="seconds per call")
    ap.add_argument("--memory-gib", type=float, default=h.MEMORY_CAP_BYTES / 2**30)
    ap.add_argument("--hard-cap", type=int, default=25, help="crashes/timeouts after which an entry is dropped")
    ap.add_argument("--round", type=int, default=200, help="examples per entry and round")
    args = ap.parse_args()

    names = [n for n in sorted(ENTRIES) if args.only in n]
    if not names:
        ap.error(f"no entry matches {args.only!r}")
    pool = h.Pool(workers=args.workers, timeout_s=args.timeout, mem=int(args.memory_gib * 2**30))
    book = h.FailureBook()
    stats = {n: dict(submitted=0, returned=0, raised=0, hard=0) for n in names}
    dropped: set = set()
    made, rnd, started = 0, 0, time.time()
    try:
        while made < args.calls and len(dropped) < len(names):
            for name in names:
                if name in dropped or made >= args.calls:
                    continue
                e = ENTRIES[name]
                n = max(5, min(round(args.round * e.weight), args.calls - made))
                cap = args.hard_cap - stats[name]["hard"]
                rec = run_entry(pool, e, n, book, derandomize=False, seed=args.seed * 1_000_003 + rnd, hard_cap=cap)
                s = stats[name]
                s["submitted"] += rec.submitted
                s["returned"] += rec.returned
                s["raised"] += rec.raised
                s["hard"] += rec.hard
                made += rec.submitted
                if s["hard"] >= args.hard_cap:
                    dropped.add(name)
            rnd += 1
            write_report(args.report, book, stats, made, started, args)
            print(f"round {rnd}: {made} calls, {len(book)} failure classes, {pool.restarts} worker restarts", flush=True)
    except KeyboardInterrupt:
        print("interrupted", flush=True)
    finally:
        pool.close()
        write_report(args.report, book, stats, made, started, args)
    print(f"{made} calls, {len(book)} distinct failure classes; report: {args.report}")
    return 1 if len(book) else 0


if __name__ == "__main__":
    sys.exit(main())
