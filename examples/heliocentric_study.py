"""Figs 2-3 of Rios-Reyes & Scheeres: one year from a circular orbit at 1 AU, an 80 kg
four-quadrant sail (100 m, 4 % billow, rho = 0.9, s = 1, B_f = 0.8, B_b = 0.5, eps_f = 0.05,
eps_b = 0.3), steered by the generalized-model maximum-energy law and by the ideal flat-sail
law (eq 107) applied to the same sail. Finite-disk pressure, 4.56e-6 N/m^2 at 1 AU.

    python examples/heliocentric_study.py --out out/heliocentric_study.png
"""

from __future__ import annotations

import argparse
import pathlib

import numpy as np

import solarsail as ss


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/heliocentric_study.png")
    parser.add_argument("--days", type=float, default=365.25)
    args = parser.parse_args()

    opt = ss.Optics(rho=0.9, s=1.0, b_front=0.8, b_back=0.5, eps_front=0.05, eps_back=0.3)
    sail = ss.Sail(ss.SailTensors.four_quadrant(side=100.0, billow=0.04), opt, ss.SolarPressure.finite_disk())
    runs = {law: ss.heliocentric_run(sail, mass_kg=80.0, days=args.days, law=law) for law in ("max_energy", "flat_sail")}

    e0 = runs["max_energy"].energy_j_kg[0] / 1e6
    print(f"start: a = 1 AU, e = 0, energy = {e0:.4f} km^2/s^2; {args.days} days, 80 kg")
    print(f"{'law':<12} {'final a [AU]':>13} {'final e':>10} {'final energy [km^2/s^2]':>25} {'gain':>10}")
    for law, r in runs.items():
        s = r.summary
        gain = s["final_energy_km2_s2"] - e0
        print(f"{law:<12} {s['final_a_au']:13.6f} {s['final_e']:10.6f} {s['final_energy_km2_s2']:25.4f} {gain:10.4f}")
    d = runs["max_energy"].summary["final_energy_km2_s2"] - runs["flat_sail"].summary["final_energy_km2_s2"]
    g = runs["flat_sail"].summary["final_energy_km2_s2"] - e0
    print(f"generalized minus flat-sail law: {d:+.4f} km^2/s^2 ({100 * d / g:+.3f} % of the gain)")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(14, 5))
    ax1 = fig.add_subplot(1, 3, 1, projection="polar")
    ax2 = fig.add_subplot(1, 3, 2)
    ax3 = fig.add_subplot(1, 3, 3)
    for (law, r), style in zip(runs.items(), ("-", "--")):
        x, y = r.r_m[:, 0], r.r_m[:, 1]
        ax1.plot(np.arctan2(y, x), np.hypot(x, y) / ss.AU_M, style, label=law)
        ax2.plot(r.t_s / 86400.0, r.energy_j_kg / 1e6, style, label=law)
    me, fs = runs["max_energy"], runs["flat_sail"]
    n = min(len(me), len(fs))
    ax3.plot(me.t_s[:n] / 86400.0, (me.energy_j_kg[:n] - fs.energy_j_kg[:n]) / 1e6, "k-")
    ax1.set_title("trajectory [AU]", pad=18)
    ax1.legend(loc="lower left", fontsize=8)
    ax2.set_xlabel("time [days]")
    ax2.set_ylabel("specific energy [km²/s²]")
    ax2.grid(alpha=0.3)
    ax2.legend()
    ax3.set_xlabel("time [days]")
    ax3.set_ylabel("energy, max_energy − flat_sail [km²/s²]")
    ax3.grid(alpha=0.3)
    fig.suptitle("Four-quadrant sail, 80 kg, one year from 1 AU (paper 000, Figs 2–3)")
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    print(f"saved {out}")


if __name__ == "__main__":
    main()
