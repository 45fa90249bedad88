"""Paper 001 Figs 3-7: the plate's accelerations over the attitude (alpha_N, beta_N).

Fig 3: a_SRP,h / a0 and Fig 4: a_SRP,t / a0 with the Sun at alpha_sun = pi/4, beta_sun = pi/6
(eq 12; the sun-facing constraint s.N >= 0, eq 11, shaded); Figs 5-6: a_aero,h and a_aero,t
over 0.5 rho v^2 A/m (eqs 4-10, flow along t); Fig 7: the total a_h and a_t of a plate with
a0 = 0.2 mm/s^2 (A/m from eq 13) on a 700 km circular orbit (exponential atmosphere), the
Sun as in Fig 3. The stars are the closed-form optima: the SRP-only optimum (eq 24,
``ss.srp_only_optimum``) and the atmosphere-only optimum (eqs 30/51, ``ss.aero_only_optimum``).

    python examples/attitude_fig3_7.py --out out/attitude_fig3_7.png [--quick]

What the paper states (section III) and what our run gives (the 721 x 361 grid):

* Fig 3 (and eq 19's discussion): with the Sun above the orbit plane the largest downward
  a_SRP,h exceeds the largest upward one, and alpha_N = alpha_sun at both optima: ours
  min a_SRP,h / a0 = -0.6775 and max 0.1420, both at alpha_N = 0.7854 (pi/4); the grid's
  extremes are within 5e-6 of the closed forms. Agrees.
* Fig 5: a_aero,h is symmetric about alpha_N = 0 and antisymmetric about beta_N = 0 (ours to
  3.9e-16 on the grid), largest in magnitude at an angle of attack of "about +-54 deg": ours
  53.97 deg (beta_N = -36.03 deg at alpha_N = 0, the same plate as +36.03 deg at pi), where
  a_aero,h = 0.3458 of 0.5 rho v^2 A/m. Agrees.
* Fig 6: a_aero,t is drag only, from 0 (edge-on) to -2.48 = -2 (sigma_t + eps1 + eps2)
  face-on.
* Fig 7: A/m = 25.79 m^2/kg and 0.5 rho v^2 A/m = 2.63e-2 mm/s^2 (printed): ours 25.7998 and
  2.6254e-2. Agrees. The region a_t > 0, which the paper marks with arrows, is inside the red
  contour of the a_t panel: 11.3 % of the sun-facing grid points.
"""

from __future__ import annotations

import argparse
import pathlib

import numpy as np

import solarsail as ss

A0 = 2e-4
ALTITUDE_M = 700e3
SUN = ss.normal_from_angles(np.pi / 4, np.pi / 6)


def grid(n_alpha: int, n_beta: int):
    al, be = np.meshgrid(np.linspace(0.0, 2 * np.pi, n_alpha), np.linspace(-np.pi / 2, np.pi / 2, n_beta))
    return al, be, ss.normal_from_angles(al.ravel(), be.ravel())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/attitude_fig3_7.png", help="PNG to write")
    parser.add_argument("--quick", action="store_true", help="a 145 x 73 grid")
    args = parser.parse_args()
    n_alpha, n_beta = (145, 73) if args.quick else (721, 361)
    al, be, n = grid(n_alpha, n_beta)
    shape = al.shape
    r = ss.R_EARTH_M + ALTITUDE_M
    v = float(np.sqrt(ss.MU_EARTH / r))
    am = ss.FlatPlate.area_to_mass_from_a0(A0)
    plate = ss.FlatPlate(A0, am)
    rho = ss.ExponentialAtmosphere().density(ALTITUDE_M)
    q = 0.5 * rho * v * v * am
    lit = (n @ SUN >= 0.0).reshape(shape)

    srp = plate.srp_acceleration(n, SUN) / A0
    srp_h, srp_t = srp[:, 2].reshape(shape), srp[:, 0].reshape(shape)
    hi, lo = ss.srp_only_optimum(SUN, 1), ss.srp_only_optimum(SUN, -1)
    f_hi, f_lo = plate.srp_acceleration(hi, SUN)[2] / A0, plate.srp_acceleration(lo, SUN)[2] / A0
    g_hi, g_lo = srp_h[lit].max(), srp_h[lit].min()
    print(f"Fig 3: max a_SRP,h/a0 = {f_hi:.4f} at alpha_N = {ss.angles_from_normal(hi)[0]:.4f} "
          f"(grid {g_hi:.4f}); min {f_lo:.4f} at alpha_N = {ss.angles_from_normal(lo)[0]:.4f} (grid {g_lo:.4f})")
    print(f"  downward exceeds upward (Sun above the plane): {abs(f_lo) > abs(f_hi)}; "
          f"closed form minus grid {max(f_hi - g_hi, g_lo - f_lo):.1e}")
    print(f"Fig 4: a_SRP,t/a0 in [{srp_t[lit].min():.4f}, {srp_t[lit].max():.4f}] on the sun-facing side")

    aero = plate.aero_acceleration(n, rho, v) / q
    aero_h, aero_t = aero[:, 2].reshape(shape), aero[:, 0].reshape(shape)
    mirror_alpha = np.abs(aero_h - aero_h[:, ::-1]).max()  # alpha -> 2 pi - alpha: symmetric
    mirror_beta = np.abs(aero_h + aero_h[::-1, :]).max()  # beta -> -beta: antisymmetric
    a_opt, b_opt = ss.aero_only_optimum(sign=1)
    best = plate.aero_acceleration(ss.normal_from_angles(a_opt, b_opt), rho, v)[2] / q
    print(f"Fig 5: a_aero,h symmetric about alpha_N = 0 to {mirror_alpha:.1e}, antisymmetric about "
          f"beta_N = 0 to {mirror_beta:.1e}; max {best:.4f} (grid {aero_h.max():.4f}) at alpha_N = {a_opt:.4f}, "
          f"beta_N = {np.degrees(b_opt):.2f} deg: angle of attack {90 - abs(np.degrees(b_opt)):.2f} deg")
    print(f"Fig 6: a_aero,t / (0.5 rho v^2 A/m) in [{aero_t.min():.4f}, {aero_t.max():.4f}] (never positive: drag)")

    total = plate.srp_acceleration(n, SUN) + plate.aero_acceleration(n, rho, v)
    some = range(0, len(n), max(1, len(n) // 500))  # the sum is FlatPlate.acceleration
    gap = max(np.abs(plate.acceleration(n[k], SUN, rho, v) - total[k]).max() for k in some)
    a_h, a_t = total[:, 2].reshape(shape), total[:, 0].reshape(shape)
    print(f"Fig 7: A/m = {am:.4f} m^2/kg, 0.5 rho v^2 A/m = {q * 1e3:.4e} mm/s^2; "
          f"a_t > 0 on {100 * np.mean(a_t[lit] > 0):.1f} % of the sun-facing grid points; max a_h = {a_h[lit].max():.3e} m/s^2 "
          f"(SRP + aero against FlatPlate.acceleration: {gap:.1e} m/s^2)")

    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 2, figsize=(11, 11), sharex=True, sharey=True)
    panels = [(srp_h, "Fig 3: $a_{SRP,h}/a_0$", lit), (srp_t, "Fig 4: $a_{SRP,t}/a_0$", lit),
              (aero_h, r"Fig 5: $a_{aero,h}/(\frac{1}{2}\rho v^2 A/m)$", None),
              (aero_t, r"Fig 6: $a_{aero,t}/(\frac{1}{2}\rho v^2 A/m)$", None),
              (a_h * 1e3, "Fig 7: $a_h$ [mm/s$^2$]", lit), (a_t * 1e3, "Fig 7: $a_t$ [mm/s$^2$]", lit)]
    for ax, (z, title, mask) in zip(axes.ravel(), panels):
        c = ax.contourf(al, be, z, levels=24, cmap="viridis")
        fig.colorbar(c, ax=ax)
        if mask is not None:
            ax.contourf(al, be, (~mask).astype(float), levels=[0.5, 1.5], colors="white", alpha=0.75)
        ax.set_title(title)
    for x, mark in ((hi, "r*"), (lo, "w*")):
        a, b = ss.angles_from_normal(x)
        axes[0, 0].plot(a % (2 * np.pi), b, mark, ms=14)
    for sign in (1, -1):
        a, b = ss.aero_only_optimum(sign=sign)
        for aa in (a, a + np.pi):  # the same plate with its normal reversed
            axes[1, 0].plot(aa % (2 * np.pi), b if aa == a else -b, "r*" if sign > 0 else "w*", ms=14)
    axes[2, 1].contour(al, be, a_t, levels=[0.0], colors="red")
    for ax in axes[-1]:
        ax.set_xlabel(r"$\alpha_N$ [rad]")
    for ax in axes[:, 0]:
        ax.set_ylabel(r"$\beta_N$ [rad]")
    fig.tight_layout()
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
