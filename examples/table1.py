"""Table 1 of paper 001: inclination and semi-major-axis gains of one-year missions under the
paper's law (maximum di/dt with da/dt >= 0 and a sun-facing plate) from circular equatorial
orbits at 500, 600 and 700 km with a0 = 0.1, 0.2 and 0.3 mm/s^2, beside the printed values.

The conventions are the paper's study (see ``ss.Mission.leo_inclination``): mu = 398600
km^3/s^2, R_E = 6378.16 km, sigma_n = sigma_t = 0.8, v_b/v = 0.05, eta = 0.85, the exponential
(Vallado) table, a non-rotating atmosphere, no shadow, the Sun starting at L = 0, the attitude
recomputed at every evaluation, gains as final minus initial osculating elements.

    python examples/table1.py --out out/table1.png            # one year, all nine cells
    python examples/table1.py --days 30 --mode averaged       # other settings
"""

from __future__ import annotations

import argparse
import json
import pathlib
import time

import solarsail as ss


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/table1.png")
    parser.add_argument("--days", type=float, default=365.25)
    parser.add_argument("--law", default="paper", help="paper, paper_perigee, no_drag, srp_only")
    parser.add_argument("--mode", default="full", help="full or averaged")
    parser.add_argument("--shadow", default="off", help="off, cylindrical or conical")
    parser.add_argument("--atmosphere", default="exponential", help="exponential or none")
    parser.add_argument("--json", help="also write the cells to this JSON file")
    args = parser.parse_args()

    start = time.perf_counter()
    cells = ss.table1(args.days, law=args.law, mode=args.mode, shadow=args.shadow, atmosphere=args.atmosphere)
    wall = time.perf_counter() - start
    print(f"Table 1, {args.days} days, law {args.law}, mode {args.mode}, shadow {args.shadow}: {wall:.1f} s wall")
    print(f"{'h0 km':>6} {'a0':>4} | {'di ours':>8} {'printed':>8} {'diff %':>7} | "
          f"{'da ours km':>10} {'printed':>8} {'diff %':>7} | {'min perigee km (day)':>21} end")
    for c in cells:
        ddi = 100 * (c["di_deg"] / c["printed_di_deg"] - 1)
        dda = 100 * (c["da_km"] / c["printed_da_km"] - 1)
        mark = "*" if c["printed_impact"] else " "
        print(f"{c['altitude_km']:6.0f} {c['a0_mm_s2']:4.1f} | {c['di_deg']:8.4f} {c['printed_di_deg']:7.4f}{mark} "
              f"{ddi:+7.1f} | {c['da_km']:10.1f} {c['printed_da_km']:7.1f}{mark} {dda:+7.1f} | "
              f"{c['min_perigee_km']:11.1f} ({c['min_perigee_day']:6.1f}) {c['end']}")
    print("* printed at Earth impact")
    if args.json:
        pathlib.Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        pathlib.Path(args.json).write_text(json.dumps(cells, indent=1))

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    labels = [f"{c['altitude_km']:.0f} km\n{c['a0_mm_s2']:.1f}" for c in cells]
    x = np.arange(len(cells))
    for ax, key, unit in ((axes[0], "di", "deg"), (axes[1], "da", "km")):
        ax.bar(x - 0.2, [c[f"printed_{key}_{unit}"] for c in cells], 0.4, label="printed (Table 1)", color="0.6")
        ax.bar(x + 0.2, [c[f"{key}_{unit}"] for c in cells], 0.4, label="solarsail", color="C0")
        ax.set_xticks(x, labels, fontsize=7)
        ax.set_ylabel(f"{'inclination' if key == 'di' else 'semi-major-axis'} gain [{unit}]")
        ax.grid(axis="y", alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"Table 1 of paper 001: {args.days:g} days, law {args.law}, mode {args.mode}, shadow {args.shadow}")
    fig.tight_layout()
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    print(f"saved {out}")


if __name__ == "__main__":
    main()
