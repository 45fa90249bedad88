"""Fig 16 of paper 001: perigee altitude over one year under the paper's law, a0 = 0.3
mm/s^2, from circular equatorial orbits at 500, 600 and 700 km. The paper's 500 km orbit
impacts the Earth after about 100-110 days; see the printed summary for ours (the run ends
at the surface if the altitude reaches it).

    python examples/fig16_perigee.py --out out/fig16_perigee.png
"""

from __future__ import annotations

import argparse
import pathlib
from concurrent.futures import ThreadPoolExecutor

import solarsail as ss


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/fig16_perigee.png")
    parser.add_argument("--days", type=float, default=365.25)
    parser.add_argument("--a0", type=float, default=3e-4, help="characteristic acceleration, m/s^2")
    parser.add_argument("--sample-days", type=float, default=0.25)
    args = parser.parse_args()

    altitudes_km = (500, 600, 700)
    missions = [ss.Mission.leo_inclination(h * 1e3, args.a0, args.days, sample_days=args.sample_days) for h in altitudes_km]
    with ThreadPoolExecutor() as pool:  # each run releases the GIL
        runs = list(pool.map(lambda m: m.run(), missions))

    print(f"a0 = {args.a0 * 1e3:g} mm/s^2, {args.days:g} days")
    print(f"{'h0 km':>6} {'min perigee km':>15} {'on day':>7} {'end':>10} {'impact day':>11}")
    for h, r in zip(altitudes_km, runs):
        s = r.summary
        impact = "-" if s["impact_t_s"] is None else f"{s['impact_t_s'] / 86400:.1f}"
        print(f"{h:6d} {s['min_perigee_altitude_m'] / 1e3:15.1f} {s['min_perigee_t_s'] / 86400:7.1f} {s['end']:>10} {impact:>11}")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for h, r in zip(altitudes_km, runs):
        ax.plot(r.t / 86400.0, r.perigee_altitude / 1e3, label=f"{h} km")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel("time [days]")
    ax.set_ylabel("perigee altitude [km]")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    ax.set_title(f"Fig 16 of paper 001: perigee altitude, a0 = {args.a0 * 1e3:g} mm/s²")
    fig.tight_layout()
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    print(f"saved {out}")


if __name__ == "__main__":
    main()
