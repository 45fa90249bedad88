"""Paper 001 Fig 8: the maximum attainable a_h and the matching a_t over the Sun angles.

A flat plate with a0 = 0.2 mm/s^2 (A/m from eq 13) on a 700 km circular orbit, exponential
atmosphere, flow along t; the paper's law (maximize a_h subject to a_t >= 0 and a sun-facing
plate, eqs 11 and 18) solved by ``ss.optimal_attitudes`` for every Sun direction
s = (cos a cos b, sin a cos b, sin b) in t, n, h over alpha_sun in [0, 2 pi), beta_sun in
[-pi/2, pi/2].

    python examples/attitude_fig8.py --out out/attitude_fig8.png [--quick]

What the paper states (section III-C, Fig 8 and its discussion) and what our run gives (the
full grid of 73 x 37 points):

* "there will always be a sail orientation which will have a_t >= 0 and a_h >= 0": every
  point has a feasible optimum (no fallback; all 2701 "optimal"), with min a_h = 0 and
  min a_t = -5.4e-20 m/s^2 (rounding). Agrees.
* Worst case for a_t with the Sun ahead (alpha = beta = 0): any edge-on normal gives
  a_t = 0. Ours: the NDS with a_t = 0 there. Agrees.
* The largest a_h with the Sun directly below (beta = -pi/2), decreasing as beta grows
  "until a_h ~ 0 for most values of alpha at beta >= pi/4". Ours: max a_h = 2.0000e-4 m/s^2
  (= a0, the plate facing the Sun straight down) at beta = -pi/2; at beta = pi/4 the mean
  over alpha of max a_h is 4.0 % of that. Agrees.
* The region a_t > 0 lies "largely around the alpha = pi line" (Sun behind); elsewhere the
  a_t plot "is flat at 0". Ours: a_t > 1e-12 m/s^2 only for alpha in [1.635, 4.648] rad
  (about pi/2 to 3 pi/2), 0 elsewhere; its largest value, 7.25e-5 m/s^2, is at
  alpha = 3.10, beta = -0.44 (Sun behind and below). Agrees.

The paper's figure itself is not in the text we have, so contour levels cannot be compared;
the script prints the numbers above.
"""

from __future__ import annotations

import argparse
import pathlib

import numpy as np

import solarsail as ss

ALTITUDE_M = 700e3
A0 = 2e-4


def conditions():
    r = ss.R_EARTH_M + ALTITUDE_M
    v = float(np.sqrt(ss.MU_EARTH / r))
    rho = ss.ExponentialAtmosphere().density(ALTITUDE_M)
    plate = ss.FlatPlate(A0, ss.FlatPlate.area_to_mass_from_a0(A0))
    return plate, rho, v, r


def solve(n_alpha: int, n_beta: int):
    plate, rho, v, r = conditions()
    al = np.linspace(0.0, 2 * np.pi, n_alpha, endpoint=False)
    be = np.linspace(-np.pi / 2, np.pi / 2, n_beta)
    A, B = np.meshgrid(al, be)
    s = np.stack([np.cos(A) * np.cos(B), np.sin(A) * np.cos(B), np.sin(B)], axis=-1).reshape(-1, 3)
    s /= np.linalg.norm(s, axis=1)[:, None]
    res = ss.optimal_attitudes(plate, s, density=rho, speed=v, radius=r, cos_theta=1.0)
    return al, be, res.a_tnh[:, 2].reshape(A.shape), res.a_tnh[:, 0].reshape(A.shape), res


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/attitude_fig8.png", help="PNG to write")
    parser.add_argument("--quick", action="store_true", help="a coarse grid (seconds)")
    args = parser.parse_args()
    n_alpha, n_beta = (25, 13) if args.quick else (73, 37)
    al, be, ah, at, res = solve(n_alpha, n_beta)
    plate, rho, v, r = conditions()
    q = 0.5 * rho * v * v * plate.area_to_mass
    print(f"700 km, a0 = {A0 * 1e3:.2f} mm/s^2, A/m = {plate.area_to_mass:.4f} m^2/kg, "
          f"0.5 rho v^2 A/m = {q * 1e3:.4e} mm/s^2, a0/(0.5 rho v^2 A/m) = {A0 / q:.4f}")
    print(f"grid {n_alpha} x {n_beta}: fallback {int(res.fallback.sum())}, "
          f"status {dict(zip(*np.unique(res.status, return_counts=True)))}")
    print(f"min a_h = {ah.min():.3e} m/s^2, min a_t = {at.min():.3e} m/s^2")
    i, j = np.unravel_index(np.argmax(ah), ah.shape)
    print(f"max a_h = {ah.max():.4e} m/s^2 at alpha = {al[j]:.4f}, beta = {be[i]:.4f}")
    k = np.argmin(np.abs(be - np.pi / 4))
    print(f"mean max a_h over alpha at beta = {be[k]:.4f}: {ah[k].mean():.4e} m/s^2 "
          f"({ah[k].mean() / ah.max() * 100:.2f} % of the largest)")
    i0, j0 = np.argmin(np.abs(be)), 0
    print(f"Sun ahead (alpha = 0, beta = {be[i0]:.3f}): a_t = {at[i0, j0]:.3e} m/s^2, branch {res.branch.reshape(ah.shape)[i0, j0]}")
    i, j = np.unravel_index(np.argmax(at), at.shape)
    print(f"max a_t = {at.max():.4e} m/s^2 at alpha = {al[j]:.4f}, beta = {be[i]:.4f}")
    pos = at > 1e-12
    cols = np.any(pos, axis=0)
    print(f"a_t > 1e-12 m/s^2 for alpha in [{al[cols].min():.4f}, {al[cols].max():.4f}] rad")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    for ax, z, title in ((axs[0], ah, "(a) max a_h [mm/s²]"), (axs[1], at, "(b) a_t [mm/s²]")):
        # rounding below 0 (|a| < 1e-19 m/s^2) is drawn as 0
        zz = np.maximum(z * 1e3, 0.0)
        c = ax.contourf(al, be, zz, levels=np.linspace(0.0, zz.max(), 21), cmap="viridis")
        fig.colorbar(c, ax=ax)
        ax.set_xlabel("α⊙ [rad]")
        ax.set_ylabel("β⊙ [rad]")
        ax.set_title(title)
    fig.suptitle("Fig 8: 700 km circular orbit, a0 = 0.2 mm/s², a_t ≥ 0 and sun-facing")
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
