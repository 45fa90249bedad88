"""Fig 15 of paper 001: eccentricity against the Sun-perigee angle (the angle between the
Sun direction and the perigee direction), with the perigee altitude, over one year under the
paper's law, a0 = 0.2 mm/s^2, from circular equatorial orbits at 500, 600 and 700 km.

The Sun is the study's: s = (cos L, cos eps sin L, sin eps sin L), eps = 23.44 deg,
L = 2 pi t / 365.25 d; the perigee direction is that of the osculating elements (i, raan, argp).

    python examples/fig15_eccentricity.py --out out/fig15_eccentricity.png
"""

from __future__ import annotations

import argparse
import pathlib
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import solarsail as ss

OBLIQUITY = np.radians(23.44)
YEAR_S = 365.25 * 86400.0


def sun_perigee_angle(r) -> np.ndarray:
    """The angle between the Sun direction and the perigee direction at each sample, rad."""
    lon = 2 * np.pi * r.t / YEAR_S
    sun = np.stack([np.cos(lon), np.cos(OBLIQUITY) * np.sin(lon), np.sin(OBLIQUITY) * np.sin(lon)], axis=-1)
    co, so = np.cos(r.raan), np.sin(r.raan)
    cw, sw = np.cos(r.argp), np.sin(r.argp)
    ci, si = np.cos(r.i), np.sin(r.i)
    perigee = np.stack([co * cw - so * sw * ci, so * cw + co * sw * ci, sw * si], axis=-1)
    return np.arccos(np.clip(np.sum(sun * perigee, axis=-1), -1.0, 1.0))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/fig15_eccentricity.png")
    parser.add_argument("--days", type=float, default=365.25)
    parser.add_argument("--a0", type=float, default=2e-4, help="characteristic acceleration, m/s^2")
    parser.add_argument("--sample-days", type=float, default=0.5)
    args = parser.parse_args()

    altitudes_km = (500, 600, 700)
    missions = [ss.Mission.leo_inclination(h * 1e3, args.a0, args.days, sample_days=args.sample_days) for h in altitudes_km]
    with ThreadPoolExecutor() as pool:  # each run releases the GIL
        runs = list(pool.map(lambda m: m.run(), missions))

    print(f"a0 = {args.a0 * 1e3:g} mm/s^2, {args.days:g} days")
    print(f"{'h0 km':>6} {'max e':>8} {'Sun-perigee angle at max e, deg':>32} {'min perigee km':>15}")
    for h, r in zip(altitudes_km, runs):
        k = int(np.argmax(r.e))
        print(f"{h:6d} {r.e[k]:8.5f} {np.degrees(sun_perigee_angle(r)[k]):32.1f} {r.perigee_altitude.min() / 1e3:15.1f}")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for h, r in zip(altitudes_km, runs):
        ang = np.degrees(sun_perigee_angle(r))
        axes[0].plot(ang, r.e, ".", ms=2, label=f"{h} km")
        axes[1].plot(ang, r.perigee_altitude / 1e3, ".", ms=2)
    axes[0].set_xlabel("Sun-perigee angle [deg]")
    axes[0].set_ylabel("e")
    axes[1].set_xlabel("Sun-perigee angle [deg]")
    axes[1].set_ylabel("perigee altitude [km]")
    axes[0].legend(fontsize=8, markerscale=4)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(f"Fig 15 of paper 001: eccentricity and Sun-perigee angle, a0 = {args.a0 * 1e3:g} mm/s²")
    fig.tight_layout()
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    print(f"saved {out}")


if __name__ == "__main__":
    main()
