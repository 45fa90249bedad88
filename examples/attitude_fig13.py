"""Paper 001 Fig 13: a_h/a0 against alpha_sun for a0/(0.5 rho v^2 A/m) = 2.1482, 2.3872,
2.6527 and 2.846 (beta_sun = 0, max a_h): the NDS, the full constrained solution and the
SRP-only optimum, the SRP-only points with a_t < 0 (infeasible) marked with crosses.

A flat plate with a0 = 0.2 mm/s^2 (A/m from eq 13) at 700 km speed and radius; the ratio is
set through the density. The full solution is ``ss.optimal_attitudes`` (the paper's law,
cos theta = 1); the NDS is ``ss.no_drag_solution`` and the SRP-only optimum (eq 24)
``ss.srp_only_optimum``, each evaluated with SRP and drag by ``FlatPlate.acceleration``.

    python examples/attitude_fig13.py --out out/attitude_fig13.png [--quick]

What the paper states (section IV, Fig 13) and what our run gives (181 points over alpha in
(pi, 3 pi/2); no fallback):

* "the full solution always represents the highest value of acceleration that can be
  achieved, satisfying the constraints": ours is >= the NDS at every point (smallest margin
  0: equal where the solution is the NDS) and above the SRP-only optimum wherever that is
  feasible (smallest margin 9.4e-5 a0). Agrees.
* The curve "transforms, starting from NDS to SRP-dominated" as the ratio grows: the
  fractions of the quadrant per region are NDS 0.56 / full 0.44 at 2.1482, 0.19 / 0.81 at
  2.3872, 0.01 / 0.61 / SRP-dominated 0.38 at 2.6527 and 0.01 / 0.46 / 0.54 at 2.846. Agrees.
* "the SRP-dominated solution is infeasible in some fractions of the orbit, due to a_t < 0":
  the SRP-only optimum has a_t < 0 at 181, 181, 120 and 94 of the 181 points. Agrees; at the
  two smaller ratios it is infeasible over the whole quadrant, which the figure's crosses
  may or may not show (the figure is not in our text).
* All four full curves reach a_h/a0 = 0.3849 at alpha -> 3 pi/2, where they meet the NDS and
  SRP-only curves.
"""

from __future__ import annotations

import argparse
import pathlib

import numpy as np

import solarsail as ss

A0 = 2e-4
ALTITUDE_M = 700e3
RATIOS = (2.1482, 2.3872, 2.6527, 2.846)


def curves(ratio: float, alphas: np.ndarray) -> dict:
    r = ss.R_EARTH_M + ALTITUDE_M
    v = float(np.sqrt(ss.MU_EARTH / r))
    am = ss.FlatPlate.area_to_mass_from_a0(A0)
    plate = ss.FlatPlate(A0, am)
    rho = 2.0 * A0 / (ratio * v * v * am)
    s = np.stack([np.cos(alphas), np.sin(alphas), np.zeros_like(alphas)], axis=-1)
    s /= np.linalg.norm(s, axis=1)[:, None]
    full = ss.optimal_attitudes(plate, s, density=rho, speed=v, radius=r, cos_theta=1.0)
    a_nds = np.array([plate.acceleration(ss.no_drag_solution(x, 1), x, rho, v) for x in s])
    a_srp = np.array([plate.acceleration(ss.srp_only_optimum(x, 1), x, rho, v) for x in s])
    return dict(full=full, nds=a_nds[:, 2] / A0, srp=a_srp[:, 2] / A0, srp_ok=a_srp[:, 0] >= 0.0,
                ah=full.a_tnh[:, 2] / A0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/attitude_fig13.png", help="PNG to write")
    parser.add_argument("--quick", action="store_true", help="a coarse grid (seconds)")
    args = parser.parse_args()
    n = 31 if args.quick else 181
    alphas = np.linspace(np.pi, 1.5 * np.pi, n + 2)[1:-1]

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(2, 2, figsize=(11, 7.5), constrained_layout=True, sharex=True)
    for ax, ratio, tag in zip(axs.ravel(), RATIOS, "abcd"):
        c = curves(ratio, alphas)
        b = c["full"].branch
        frac = {k: float(np.mean(b == k)) for k in ("nds", "full", "srp_dominated")}
        vs_nds = np.min(c["ah"] - c["nds"])
        ok = c["srp_ok"]
        vs_srp = np.min(c["ah"][ok] - c["srp"][ok]) if ok.any() else np.nan
        print(f"ratio {ratio}: regions {', '.join(f'{k} {v:.2f}' for k, v in frac.items())}; "
              f"min(full - NDS) = {vs_nds:.3e}, min(full - SRP feasible) = {vs_srp:.3e} (a_h/a0); "
              f"SRP-only infeasible at {int((~ok).sum())} of {ok.size}; "
              f"max full a_h/a0 = {c['ah'].max():.4f}, fallback {int(c['full'].fallback.sum())}")
        ax.plot(alphas, c["nds"], "--", label="NDS")
        ax.plot(alphas, c["ah"], "-", lw=2, label="full")
        ax.plot(alphas, c["srp"], ":", label="SRP-only")
        ax.plot(alphas[~ok], c["srp"][~ok], "x", color="C2", ms=4, label="SRP-only, a_t < 0")
        ax.set_title(f"({tag}) a0/(½ρv²A/m) = {ratio}")
        ax.set_ylabel("a_h / a0")
        ax.grid(alpha=0.3)
    for ax in axs[-1]:
        ax.set_xlabel("α⊙ [rad]")
    axs[0, 0].legend(fontsize=8)
    fig.suptitle("Fig 13: β⊙ = 0, max a_h, 700 km, a0 = 0.2 mm/s²")
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
