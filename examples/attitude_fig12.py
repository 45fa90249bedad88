"""Paper 001 Fig 12: the solution regions (NDS / full / SRP-dominated) of the constrained
attitude on circular orbits, against a0/(0.5 rho v^2 A/m) and alpha_sun in (pi, 3 pi/2).

A flat plate with a0 = 0.2 mm/s^2 (A/m from eq 13) at 700 km speed and radius; the ratio
K = a0/(0.5 rho v^2 A/m) is set through the density. Three cases as in the paper:
(a) beta_sun = 0, max a_h; (b) beta_sun = 23.5 deg, max a_h; (c) beta_sun = 23.5 deg,
min a_h. The region of each point is the ``branch`` of ``ss.optimal_attitudes``: "nds" (on
the seam t.N = 0), "full" (off the seam with a_t >= 0 active) and "srp_dominated" (off the
seam, a_t >= 0 not active: a stationary point of the combined acceleration).

    python examples/attitude_fig12.py --out out/attitude_fig12.png [--quick]

What the paper states (section IV, Fig 12) and what our run gives (K from 1 to 6, the full
grid of 121 x 46 points per case; no point infeasible):

* "where the atmospheric acceleration prevails, the solution is the NDS": the whole quadrant
  is NDS for K <= 2.00 in (a), K <= 2.625 in (b) and K <= 1.75 in (c). Agrees.
* "an intermediate region in which the solution is partly the NDS and partly the complete
  solution", the full region "limited to a narrow interval of altitudes": full solutions
  for K in [2.04, 3.25] in (a), [2.67, 4.67] in (b), [1.79, 2.50] in (c), beside the NDS
  at smaller alpha and the SRP-dominated solutions at larger K. Agrees; the ratios of the
  paper's Fig 13 (2.15 to 2.85) lie inside our band of (a).
* "As the atmospheric acceleration falls, the full solution becomes similar to the
  SRP-dominated solution": SRP-dominated solutions from K = 2.42 in (a), 3.58 in (b), 1.96 in
  (c); at K = 6 all 46 angles are SRP-dominated in each case. The paper notes that near
  alpha = 3 pi/2 the NDS and SRP-dominated solutions are similar: our labels there are
  SRP-dominated (off the seam), and Fig 13's curves meet at 3 pi/2, which agrees with
  "similar"; the label itself follows our seam tolerance.
* "the regions vary their size depending on beta_sun and the required direction of a_h":
  the bands above differ between the cases — the Sun 23.5 deg above the plane widens the
  full band for max a_h (b) and narrows it for min a_h (c). Agrees in kind; the paper's
  figure is not in our text, so its boundaries cannot be compared.
"""

from __future__ import annotations

import argparse
import pathlib

import numpy as np

import solarsail as ss

A0 = 2e-4
ALTITUDE_M = 700e3
CASES = [("(a) β⊙ = 0, max a_h", 0.0, 1.0), ("(b) β⊙ = 23.5°, max a_h", np.radians(23.5), 1.0),
         ("(c) β⊙ = 23.5°, min a_h", np.radians(23.5), -1.0)]
CODES = {"nds": 0, "full": 1, "srp_dominated": 2}


def regions(k_values: np.ndarray, alphas: np.ndarray, beta: float, sign: float) -> np.ndarray:
    """The region code of every (K, alpha): 0 NDS, 1 full, 2 SRP-dominated, -1 infeasible."""
    r = ss.R_EARTH_M + ALTITUDE_M
    v = float(np.sqrt(ss.MU_EARTH / r))
    am = ss.FlatPlate.area_to_mass_from_a0(A0)
    plate = ss.FlatPlate(A0, am)
    K, AL = np.meshgrid(k_values, alphas, indexing="ij")
    rho = 2.0 * A0 / (K * v * v * am)
    s = np.stack([np.cos(AL) * np.cos(beta), np.sin(AL) * np.cos(beta), np.full(AL.shape, np.sin(beta))], axis=-1)
    s = s.reshape(-1, 3)
    s /= np.linalg.norm(s, axis=1)[:, None]
    res = ss.optimal_attitudes(plate, s, density=rho.ravel(), speed=v, radius=r, cos_theta=sign)
    code = np.array([CODES[b] for b in res.branch])
    code[res.fallback] = -1
    return code.reshape(K.shape)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/attitude_fig12.png", help="PNG to write")
    parser.add_argument("--quick", action="store_true", help="a coarse grid (seconds)")
    args = parser.parse_args()
    nk, na = (21, 10) if args.quick else (121, 46)
    ks = np.linspace(1.0, 6.0, nk)
    alphas = np.linspace(np.pi, 1.5 * np.pi, na + 2)[1:-1]

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap

    fig, axs = plt.subplots(1, 3, figsize=(14, 4.8), subplot_kw={"projection": "polar"}, constrained_layout=True)
    cmap = ListedColormap(["#999999", "#1f77b4", "#ff7f0e", "#2ca02c"])
    for ax, (title, beta, sign) in zip(axs, CASES):
        code = regions(ks, alphas, beta, sign)
        counts = {n: int((code == c).sum()) for n, c in CODES.items()}
        full_k = ks[np.any(code == 1, axis=1)]
        srp_k = ks[np.any(code == 2, axis=1)]
        nds_only = ks[np.all(code == 0, axis=1)]
        print(f"{title}: points {counts}, infeasible {int((code == -1).sum())}")
        print(f"  all NDS for K <= {nds_only.max() if nds_only.size else float('nan'):.3f}; "
              f"full for K in [{full_k.min() if full_k.size else np.nan:.3f}, {full_k.max() if full_k.size else np.nan:.3f}]; "
              f"SRP-dominated from K = {srp_k.min() if srp_k.size else np.nan:.3f}")
        last = code[-1]
        print(f"  at K = {ks[-1]:.2f}: NDS at {int((last == 0).sum())}, full at {int((last == 1).sum())}, "
              f"SRP-dominated {int((last == 2).sum())} of {last.size} angles")
        AL, KK = np.meshgrid(alphas, ks)
        ax.pcolormesh(AL, KK, code, cmap=cmap, vmin=-1.5, vmax=2.5, shading="nearest")
        ax.set_thetamin(180)
        ax.set_thetamax(270)
        ax.set_rlim(ks[0], ks[-1])
        ax.set_title(title, fontsize=10, pad=24)
    handles = [plt.Rectangle((0, 0), 1, 1, color=cmap(i)) for i in range(4)]
    fig.legend(handles, ["infeasible (NDS)", "NDS", "full", "SRP-dominated"], loc="lower center", ncol=4)
    fig.suptitle("Fig 12: solution regions, radius a0/(½ρv²A/m), angle α⊙")
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
