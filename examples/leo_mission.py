"""One LEO mission of paper 001 with a progress bar: a 0.2 mm/s^2 plate from a circular
equatorial orbit at 700 km under the paper's law (maximum di/dt with da/dt >= 0), plotted.
Ctrl-C stops the run early; what was run is kept and plotted, marked "interrupted".

    python examples/leo_mission.py --days 30 --out out/leo_mission.png
"""

from __future__ import annotations

import argparse
import math
import pathlib

import numpy as np

import solarsail as ss


def progress_bar(total_days: float):
    """A callable for ``Mission.run(progress=...)``: tqdm when installed, else a line per 10%."""
    try:
        from tqdm import tqdm
    except ImportError:
        tqdm = None
    if tqdm is not None:
        bar = tqdm(total=total_days, unit="day", bar_format="{l_bar}{bar}| {n:.1f}/{total:.1f} days [{elapsed}<{remaining}]")

        def update(t_days: float) -> bool:
            bar.update(t_days - bar.n)
            if t_days >= total_days:
                bar.close()
            return True

        return update
    marks = iter(np.linspace(0.1, 1.0, 10) * total_days)
    state = {"next": next(marks)}

    def report(t_days: float) -> bool:
        while state["next"] is not None and t_days >= state["next"] - 1e-9:
            print(f"  {t_days:8.1f} / {total_days:g} days", flush=True)
            state["next"] = next(marks, None)
        return True

    return report


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/leo_mission.png")
    parser.add_argument("--days", type=float, default=30.0)
    parser.add_argument("--altitude-km", type=float, default=700.0)
    parser.add_argument("--a0", type=float, default=2e-4, help="characteristic acceleration, m/s^2")
    args = parser.parse_args()

    m = ss.Mission.leo_inclination(args.altitude_km * 1e3, args.a0, args.days, sample_days=0.1)
    r = m.run(progress=progress_bar(args.days))
    s = r.summary
    print(f"{s['end']} after {s['final_t_s'] / 86400:.2f} days: di = {math.degrees(s['delta_i_rad']):.4f} deg, "
          f"da = {s['delta_a_m'] / 1e3:.2f} km, e = {s['final_e']:.5f}, "
          f"lowest perigee {s['min_perigee_altitude_m'] / 1e3:.1f} km")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True)
    d = r.t / 86400.0
    axes[0, 0].plot(d, np.degrees(r.i))
    axes[0, 0].set_ylabel("i [deg]")
    axes[0, 1].plot(d, r.a / 1e3 - 6378.16)
    axes[0, 1].set_ylabel("a − R_E [km]")
    axes[1, 0].plot(d, r.e)
    axes[1, 0].set_ylabel("e")
    axes[1, 1].plot(d, np.degrees(r.normal_beta), ".", ms=2)
    axes[1, 1].set_ylabel("β_N of the plate normal [deg]")
    for ax in axes.flat:
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("time [days]")
    fig.suptitle(f"{args.altitude_km:g} km, a0 = {args.a0 * 1e3:g} mm/s², paper's law")
    fig.tight_layout()
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    print(f"saved {out}")


if __name__ == "__main__":
    main()
