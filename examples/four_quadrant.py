"""The four-quadrant billowed square sail of Rios-Reyes & Scheeres (side 100 m, billow 4%).

Prints its tensors (Appendix B, eqs 145-154), its generalized centres of pressure
(eqs 70-72, corrected), and the force and moment at 1 AU over a sweep of sun angles, and
saves a plot of |F| and the moment components against the sun angle.

    python examples/four_quadrant.py --out out/four_quadrant.png
"""

from __future__ import annotations

import argparse
import pathlib

import numpy as np

import solarsail as ss

OPTICS = ss.Optics(rho=0.9, s=1.0, b_front=0.8, b_back=0.5, eps_front=0.05, eps_back=0.3)


def show(name: str, a: np.ndarray) -> None:
    with np.printoptions(precision=5, suppress=True, linewidth=120):
        print(f"{name} =\n{np.where(np.abs(a) < 1e-9, 0.0, a)}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/four_quadrant.png", help="PNG to write")
    args = parser.parse_args()

    t = ss.SailTensors.four_quadrant(side=100.0, billow=0.04)
    print(f"four-quadrant sail: side 100 m, billow 4 %, surface area {t.area_m2:.3f} m^2")
    show("J1 [m^2]", t.j1)
    show("J2 [m^2]", t.j2)
    for k in range(3):
        show(f"J3_ij{k + 1} [m^2]", t.slice("j3", k))
    show("K2 [m^3]", t.k2)
    for k in range(3):
        show(f"K3_ij{k + 1} [m^3]", t.slice("k3", k))
    show("L [m^3]", t.l)

    c = t.centres_of_pressure()
    print("\ngeneralized centres of pressure [m] (fit residual, relative):")
    print(f"  R_L   = {np.round(c.r_l, 4)}   (eq 35; residual {c.residual_l:.2e})")
    print(f"  R_L'  = {np.round(c.r_l_iso, 4)} with lambda = {c.lambda_l:.4f} m^3 (residual {c.residual_l_iso:.1e})")
    print(f"  R_K2  = {np.round(c.r_k2, 4)}  (residual {c.residual_k2:.1e})")
    print(f"  R_K3  = {np.round(c.r_k3, 4)}  (residual {c.residual_k3:.1e})")

    sail = ss.Sail(t, OPTICS)
    reduced = sail.reduced()
    alpha = np.radians(np.linspace(-85.0, 85.0, 171))
    r_hat = ss.sun_direction(alpha)
    lit = t.is_lit(r_hat)
    force, moment = sail.force_and_moment(r_hat, ss.AU_M, validity="facet_sum")
    m_reduced = reduced.moment(r_hat[lit], ss.AU_M)
    err = np.max(np.linalg.norm(m_reduced - moment[lit], axis=1)) / np.max(np.linalg.norm(moment[lit], axis=1))
    edge = np.degrees(np.max(np.abs(alpha[lit])))
    print(f"\ntensor model valid (every facet lit) for |alpha| <= {edge:.0f} deg; beyond, the quadrature facet sum")
    print(f"reduced 9-constant moment vs full tensors over the valid sweep: max relative error {err:.1e}")
    print("\n alpha[deg]   |F| [N]        F_x [N]        F_z [N]        M_y [N m]")
    for i in range(0, alpha.size, 17):
        f, m = force[i], moment[i]
        print(f"{np.degrees(alpha[i]):10.1f} {np.linalg.norm(f):13.6e} {f[0]:14.6e} {f[2]:14.6e} {m[1]:14.6e}")
    i0 = np.argmin(np.abs(alpha))
    print(f"\nat alpha = 0: |F| = {np.linalg.norm(force[i0]):.6e} N (2PA would be {2 * ss.P_1AU_N_M2 * 1e4:.6e} N)")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    deg = np.degrees(alpha)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    ax1.plot(deg, np.linalg.norm(force, axis=1) * 1e3, "k-", label="|F|")
    ax1.plot(deg[~lit], np.linalg.norm(force[~lit], axis=1) * 1e3, "r.", ms=3, label="facet sum (back-lit facets)")
    ax1.set_ylabel("|F| [mN]")
    ax1.legend()
    ax1.grid(alpha=0.3)
    for j, name in enumerate("xyz"):
        ax2.plot(deg, moment[:, j] * 1e3, label=f"M_{name}")
    ax2.set_xlabel("sun angle alpha [deg] (delta = 0)")
    ax2.set_ylabel("moment about centre [mN m]")
    ax2.legend()
    ax2.grid(alpha=0.3)
    fig.suptitle("Four-quadrant sail, 100 m, 4 % billow, at 1 AU")
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    print(f"saved {out}")


if __name__ == "__main__":
    main()
