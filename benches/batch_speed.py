"""Batched calls from Python against the native single-thread evaluation.

- Sail.force_and_moment over 10^6 Sun directions in one call, per direction, with 1 and
  with 2 rayon threads (RAYON_NUM_THREADS, set in a fresh interpreter for each count);
- beside it the native single-thread time of `Sail::evaluate` (validity checked) on the same
  sail, from `cargo bench -p sail-core --bench tensors -- sail_evaluate_checked`;
- the cost per row of a small batch against the parallel threshold, for the cheapest and a
  typical row (`--threshold`), which is how `batch::PARALLEL_ROWS` was chosen.

    python benches/batch_speed.py                  # runs the cargo bench too (about 20 s)
    python benches/batch_speed.py --native-ns 55   # or give the native time per direction
    python benches/batch_speed.py --threshold      # per-row cost around the threshold
    python benches/batch_speed.py --seconds 60     # longer runs, on a busy machine

Nothing is asserted; the goal is 2-thread Python time <= 0.6 x native single-thread time.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import re
import subprocess
import sys
import timeit

ROOT = pathlib.Path(__file__).resolve().parents[1]
N = 1_000_000

# The Rust bench's sail: four_quadrant(100, 0.04) with these optics, default pressure.
SETUP = """
import numpy as np
import solarsail as ss
opt = ss.Optics(rho=0.9, s=1.0, b_front=0.8, b_back=0.5, eps_front=0.05, eps_back=0.3)
sail = ss.Sail(ss.SailTensors.four_quadrant(100.0, 0.04), opt)
rng = np.random.default_rng(1)
n = {n}
if {spread}:  # n distinct directions over the lit range, alpha < 1 rad
    r = ss.sun_direction(rng.uniform(0.0, 1.0, n), rng.uniform(0.0, 2 * np.pi, n))
else:  # the Rust bench's direction, n times
    r = np.tile(ss.sun_direction(0.3, 0.2), (n, 1))
"""

MEASURE = SETUP + """
import time
sail.force_and_moment(r, ss.AU_M)  # warm: the thread pool, the allocator
# calls for `seconds`: on a shared machine the best call is the one least held up by others
best, cpu, calls, end = float("inf"), 0.0, 0, time.time() + {seconds}
while calls < 5 or time.time() < end:
    w, c = time.perf_counter(), time.process_time()
    sail.force_and_moment(r, ss.AU_M)
    best = min(best, time.perf_counter() - w)
    cpu += time.process_time() - c
    calls += 1
print(best / n, cpu / calls / n)
"""


def python_per_direction(threads: int, spread: bool, seconds: float, n: int = N) -> tuple[float, float]:
    """(best wall time, mean CPU time of all threads) per direction, s."""
    env = dict(os.environ, RAYON_NUM_THREADS=str(threads))
    code = MEASURE.format(n=n, seconds=seconds, spread=spread)
    out = subprocess.run([sys.executable, "-c", code], env=env, check=True, capture_output=True, text=True)
    wall, cpu = out.stdout.split()
    return float(wall), float(cpu)


def native_per_direction() -> float:
    """Criterion's estimate for sail_evaluate_checked, in seconds."""
    cmd = ["cargo", "bench", "-p", "sail-core", "--bench", "tensors", "--", "sail_evaluate_checked",
           "--warm-up-time", "1", "--measurement-time", "3"]
    out = subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True).stdout
    m = re.search(r"sail_evaluate_checked\s+time:\s+\[\S+ \S+ (\S+) (\S+) \S+ \S+\]", out)
    if not m:
        raise RuntimeError("no sail_evaluate_checked estimate in:\n" + out)
    scale = {"ps": 1e-12, "ns": 1e-9, "µs": 1e-6, "us": 1e-6, "ms": 1e-3, "s": 1.0}[m.group(2)]
    return float(m.group(1)) * scale


def threshold_table() -> None:
    """Per-row time of batches around the parallel threshold (the default pool)."""
    import numpy as np
    import solarsail as ss

    ns = [256, 511, 512, 1024, 2047, 2048, 4096, 16384]
    cases = {
        "j2_acceleration (cheapest row)": lambda k: (lambda r=np.tile([7e6, 1e5, 2e5], (k, 1)): ss.j2_acceleration(r)),
        "ExponentialAtmosphere.density": lambda k: (
            lambda h=np.linspace(2e5, 8e5, k), a=ss.ExponentialAtmosphere(): a.density(h)),
        "Sail.force_and_moment": lambda k: (
            lambda s=ss.Sail(ss.SailTensors.four_quadrant(100.0, 0.04), ss.Optics.ideal()),
            r=ss.sun_direction(np.linspace(0, 1, k), 0.3): s.force_and_moment(r, ss.AU_M)),
    }
    print(f"parallel from {ss._native._PARALLEL_ROWS} rows (Sail methods: from 512); time per row in ns")
    print(f"{'rows':>6} " + " ".join(f"{c[:30]:>31}" for c in cases))
    for k in ns:
        cells = []
        for make in cases.values():
            f = make(k)
            number = max(1, 20_000 // k)
            # the minimum of many short runs: the machine is shared, the best run is the least disturbed
            cells.append(min(timeit.repeat(f, number=number, repeat=200)) / number / k * 1e9)
        print(f"{k:>6} " + " ".join(f"{c:31.1f}" for c in cells))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--native-ns", type=float, help="native Sail::evaluate time per direction, ns")
    ap.add_argument("--threshold", action="store_true", help="only the table around the threshold")
    ap.add_argument("--seconds", type=float, default=10.0, help="time spent on each measurement")
    args = ap.parse_args()
    if args.threshold:
        threshold_table()
        return
    native = args.native_ns * 1e-9 if args.native_ns else native_per_direction()
    print(f"Sail.force_and_moment, {N:.0e} Sun directions in one call, time per direction")
    print(f"native Sail::evaluate (checked), 1 thread, criterion: {native * 1e9:.1f} ns")
    for spread, label in ((False, "the bench's direction 10^6 times"), (True, "10^6 directions, alpha < 1 rad")):
        one, cpu1 = python_per_direction(1, spread, args.seconds)
        two, cpu2 = python_per_direction(2, spread, args.seconds)
        print(f"{label}:")
        print(f"  Python, 1 thread   {one * 1e9:7.1f} ns  {one / native:5.2f} x native   (CPU {cpu1 * 1e9:6.1f} ns)")
        print(f"  Python, 2 threads  {two * 1e9:7.1f} ns  {two / native:5.2f} x native   (CPU {cpu2 * 1e9:6.1f} ns,"
              f" both threads; 1 -> 2 threads: {one / two:.2f}x)")
    load = os.getloadavg()[0]
    print(f"load average {load:.1f} on {os.cpu_count()} cores; on a shared machine the wall times of 2 threads"
          " show a speed-up only when no other process competes for the cores")
    print("goal: 2 threads <= 0.60 x native")


if __name__ == "__main__":
    main()
