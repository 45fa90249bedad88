"""Fig 14 of paper 001: semi-major axis, eccentricity and inclination over one year under the
paper's law, a0 = 0.2 mm/s^2, from circular equatorial orbits at 500, 600 and 700 km (the
conventions of ``ss.Mission.leo_inclination``; one sample every ``--sample-days``).

    python examples/fig14_elements.py --out out/fig14_elements.png
"""

from __future__ import annotations

import argparse
import math
import pathlib
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import solarsail as ss

R_EARTH_KM = 6378.16  # the study's Earth radius


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/fig14_elements.png")
    parser.add_argument("--days", type=float, default=365.25)
    parser.add_argument("--a0", type=float, default=2e-4, help="characteristic acceleration, m/s^2")
    parser.add_argument("--sample-days", type=float, default=0.5)
    args = parser.parse_args()

    altitudes_km = (500, 600, 700)
    missions = [ss.Mission.leo_inclination(h * 1e3, args.a0, args.days, sample_days=args.sample_days) for h in altitudes_km]
    with ThreadPoolExecutor() as pool:  # each run releases the GIL
        runs = list(pool.map(lambda m: m.run(), missions))

    print(f"a0 = {args.a0 * 1e3:g} mm/s^2, {args.days:g} days")
    print(f"{'h0 km':>6} {'di deg':>8} {'da km':>8} {'max e':>8} {'final e':>8} end")
    for h, r in zip(altitudes_km, runs):
        s = r.summary
        print(f"{h:6d} {math.degrees(s['delta_i_rad']):8.4f} {s['delta_a_m'] / 1e3:8.1f} "
              f"{r.e.max():8.5f} {s['final_e']:8.5f} {s['end']}")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    for h, r in zip(altitudes_km, runs):
        d = r.t / 86400.0
        axes[0].plot(d, r.a / 1e3 - R_EARTH_KM, label=f"{h} km")
        axes[1].plot(d, r.e)
        axes[2].plot(d, np.degrees(r.i))
    axes[0].set_ylabel("a − R_E [km]")
    axes[1].set_ylabel("e")
    axes[2].set_ylabel("i [deg]")
    axes[2].set_xlabel("time [days]")
    axes[0].legend(fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(f"Fig 14 of paper 001: a, e, i under the paper's law, a0 = {args.a0 * 1e3:g} mm/s²")
    fig.tight_layout()
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    print(f"saved {out}")


if __name__ == "__main__":
    main()
