"""A sweep of LEO missions: the inclination gain of the paper's law over a grid of starting
altitudes and characteristic accelerations, as a map (paper 001's study conventions, the
orbit-averaged mode, one mission per grid point, all run by ``ss.sweep``).

    python examples/sweep_map.py --out out/sweep_map.png                  # 7 x 6 grid, one year
    python examples/sweep_map.py --days 30 --altitudes 500,900,5 --a0 0.1,0.5,5
    python examples/sweep_map.py --scheduler tcp://host:8786              # on a Dask cluster

The orbit-averaged mode is the one to sweep with: on the nine Table 1 cells it is within
0.003 deg of the full run's inclination gain (docs/leo_studies.md). A mission that reaches its
100 km mean-perigee floor ends there as an impact; its cell is hatched.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

import solarsail as ss


def grid(text: str) -> np.ndarray:
    lo, hi, n = text.split(",")
    return np.linspace(float(lo), float(hi), int(n))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/sweep_map.png")
    parser.add_argument("--days", type=float, default=365.25)
    parser.add_argument("--altitudes", default="400,1000,7", help="first,last,count in km")
    parser.add_argument("--a0", default="0.05,0.3,6", help="first,last,count in mm/s^2")
    parser.add_argument("--mode", default="averaged", help="averaged or full")
    parser.add_argument("--scheduler", help="a Dask scheduler address (default: this process, every core)")
    args = parser.parse_args()

    heights, accels = grid(args.altitudes), grid(args.a0)
    missions = [ss.Mission.leo_inclination(altitude_m=h * 1e3, a0=a * 1e-3, days=args.days, mode=args.mode)
                for h in heights for a in accels]
    executor = None
    if args.scheduler:
        from dask.distributed import Client

        executor = Client(args.scheduler)
    start = time.perf_counter()
    results = ss.sweep(missions, executor=executor)
    wall = time.perf_counter() - start
    di = np.array([math.degrees(r.summary["delta_i_rad"]) for r in results]).reshape(len(heights), len(accels))
    impact = np.array([r.summary["end"] == "impact" for r in results]).reshape(di.shape)
    print(f"{len(missions)} missions of {args.days:g} days ({args.mode}) in {wall:.1f} s wall")
    print("h0 km  " + " ".join(f"{a:7.3f}" for a in accels) + "   (a0 mm/s^2; di deg, * impact)")
    for k, h in enumerate(heights):
        print(f"{h:6.0f} " + " ".join(f"{d:6.3f}{'*' if i else ' '}" for d, i in zip(di[k], impact[k])))

    import matplotlib

    matplotlib.use("Agg")
    import pathlib

    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.8))
    mesh = ax.pcolormesh(accels, heights, di, shading="nearest", cmap="viridis")
    fig.colorbar(mesh, ax=ax, label="Δi [deg]")
    if impact.any():
        ax.contourf(accels, heights, impact.astype(float), levels=[0.5, 1.5], hatches=["//"], colors="none")
    ax.set_xlabel("a0 [mm/s²]")
    ax.set_ylabel("starting altitude [km]")
    ax.set_title(f"Δi after {args.days:g} days under the paper's law ({args.mode})")
    pathlib.Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=110, bbox_inches="tight")
    print(f"saved {args.out}")


if __name__ == "__main__":
    main()
