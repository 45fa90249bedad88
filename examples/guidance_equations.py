"""Paper 000 section IV: the locally optimal sun angles of the billowed square sail (side 100 m,
4 % billow) from its tensors, against eqs 105, 109 and 110.

* Eq 105, the maximum-energy law of the four-quadrant sail: 0 = q(tan a)(1 + e cos f) +
  p(tan a) e sin f, cubics whose coefficients follow from J1-J3 (``ss.energy_law_cubic``),
  beside the ideal flat sail's eq 107.
* Eq 109, the largest force of the whole sail: d|F|^2/da proportional to
  (c0 + c2 cos 2a) cos a sin a, stationary only at a = 0 and pi/2 (c0/c2 from J3_333, J3_113).
* Eq 110, the largest force of one quadrant: a quartic in tan a (ideal optics), whose real
  roots are the maximum and the minimum of |F| (``ss.max_force_attitude``).

    python examples/guidance_equations.py --out out/guidance_equations.png

Printed and ours (this script's run): eq 105's coefficients 1.9201, -5.7604, -3.7804, -0.0599,
ours the same to 4 decimals (at e = 0: 35.477 deg, the ideal flat sail's eq 107 35.264 deg);
eq 109's ratio 3.3735/3.3040 = 1.0210, ours 1.0210, and the whole sail's largest force at 0
deg; eq 110's quartic -83.806, -759.262, 248.428, -27.134, 1 against ours from our own
tensors -83.817, -759.365, 248.451, -27.135, 1, its real roots printed -6.096 (a misprint:
the printed quartic's own root is -6.0856 deg, docs/errata.md) and 83.913 deg, ours -6.0856
and 83.9139 deg; ``ss.max_force_attitude`` finds the maximum directly at 6.0856 deg with
delta = pi (the clock angle carries the sign).
"""

from __future__ import annotations

import argparse
import pathlib

import numpy as np

import solarsail as ss


def quartic_roots_deg(j3: np.ndarray) -> tuple:
    """The coefficients (u^0..u^4) and real roots (deg) of eq 110's quartic from J3: |F|^2 = 4 P^2 cos^4 a |J3:ww|^2 with
    w = (tan a, 0, 1), stationary where P'(u)(1 + u^2) - 4 u P(u) = 0, u = tan a."""
    comp = [np.array([j3[i, 2, 2], 2 * j3[i, 0, 2], j3[i, 0, 0]]) for i in range(3)]  # in u^0..u^2
    pp = sum(np.convolve(c, c) for c in comp)  # |J3:ww|^2, u^0..u^4
    dp = np.polynomial.polynomial.polyder(pp)
    quartic = np.polynomial.polynomial.polymul(dp, [1, 0, 1])
    quartic = np.polynomial.polynomial.polysub(quartic, 4 * np.polynomial.polynomial.polymul([0, 1], pp))
    quartic = quartic[:5] / quartic[4]  # the u^5 terms cancel
    roots = np.polynomial.polynomial.polyroots(quartic)
    real = sorted(np.degrees(np.arctan(r.real)) for r in roots if abs(r.imag) < 1e-9)
    return quartic, real


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/guidance_equations.png", help="PNG to write")
    args = parser.parse_args()
    full = ss.SailTensors.four_quadrant(side=100.0, billow=0.04)
    one = ss.SailTensors.quadrant(side=100.0, billow=0.04)

    p, q = ss.energy_law_cubic(full)
    ours = [q[0], p[1], q[2], p[3]]
    print("eq 105: 0 = c0 (1 + e cos f) + c1 e sin f tan a + c2 (1 + e cos f) tan^2 a + c3 e sin f tan^3 a")
    for name, printed, x in zip(("c0", "c1", "c2", "c3"), (1.9201, -5.7604, -3.7804, -0.0599), ours):
        print(f"  {name}: printed {printed:+.4f}, ours {x:+.4f}")
    a105 = np.degrees(np.arctan(np.sqrt(-q[0] / q[2])))
    print(f"  circular orbit (e = 0): a = {a105:.3f} deg; the ideal flat sail (eq 107) {np.degrees(np.arctan(np.sqrt(0.5))):.3f} deg")

    j3 = np.asarray(full.j3)
    a, b = j3[2, 2, 2], j3[0, 0, 2]
    ratio = (2 * (b * b - a * a)) / (8 * b * b - 2 * (a - b) ** 2)
    print(f"eq 109: c0/c2 printed {3.3735 / 3.3040:.4f} (3.3735/3.3040), ours {ratio:.4f}; |c0/c2| > 1, so "
          f"the bracket has no real zero: {abs(ratio) > 1}")
    alpha_full, _ = ss.max_force_attitude(ss.Sail(full, ss.Optics.ideal()))
    print(f"  largest force of the whole sail at a = {np.degrees(alpha_full):.4f} deg (printed: 0)")

    quartic, roots = quartic_roots_deg(np.asarray(one.j3))
    printed = [-83.806, -759.262, 248.428, -27.134, 1.0]
    print("eq 110 (one quadrant): quartic coefficients u^0..u^4 printed "
          + ", ".join(f"{x:.3f}" for x in printed) + "; ours " + ", ".join(f"{x:.3f}" for x in quartic))
    print(f"  real roots: printed -6.096 and 83.913 deg; ours {roots[0]:.4f} and {roots[1]:.4f} deg")
    sail = ss.Sail(one, ss.Optics.ideal())
    alpha, delta = ss.max_force_attitude(sail, planar=True)
    print(f"  ss.max_force_attitude: a = {np.degrees(alpha):.4f} deg, delta = {delta:.4f} (the -6.09 deg side)")

    import matplotlib.pyplot as plt

    ang = np.radians(np.linspace(-89.0, 89.0, 713))
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    def force(s, x):  # |F| where the tensors hold (every facet lit), else NaN
        try:
            return np.linalg.norm(s.force(ss.sun_direction(abs(x), 0.0 if x >= 0 else np.pi), ss.AU_M))
        except ss.ModelValidityError:
            return np.nan

    for t, label in ((full, "four quadrants"), (one, "one quadrant")):
        s = ss.Sail(t, ss.Optics.ideal())
        f = np.array([force(s, x) for x in ang])
        ax1.plot(np.degrees(ang), f / np.nanmax(f), label=label)
    ax1.axvline(roots[0], color="k", ls=":", label=f"eq 110 root {roots[0]:.2f} deg")
    ax1.set_xlabel("sun angle a [deg] (negative: delta = pi)")
    ax1.set_ylabel("|F| / max")
    ax1.legend()
    ax1.set_title("Eqs 109-110: the force of the sail and of one quadrant")
    f_true = np.linspace(0, 2 * np.pi, 181)
    for e in (0.0, 0.1, 0.3):
        law = [np.degrees(ss.max_energy_alpha(ss.Sail(full, ss.Optics.ideal()), e * np.sin(x), 1 + e * np.cos(x))) for x in f_true]
        ax2.plot(np.degrees(f_true), law, label=f"e = {e}")
    ax2.set_xlabel("true anomaly f [deg]")
    ax2.set_ylabel("optimal a [deg]")
    ax2.set_title("Eq 105: the maximum-energy sun angle")
    ax2.legend()
    fig.tight_layout()
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
