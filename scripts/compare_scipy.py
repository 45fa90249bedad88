"""The constrained attitude of paper 001 (section III-C: maximize di/dt subject to da/dt >= 0
and a sun-facing plate) solved by ``ss.optimal_attitudes`` against scipy's SLSQP from 100
random starts per case, as the paper's own multi-start fmincon search did (1000 starts).

Needs scipy, which solarsail does not depend on:

    .venv/bin/pip install scipy
    .venv/bin/python scripts/compare_scipy.py [--cases 1000] [--starts 100] [--workers 2] [--seed 1]

Cases: the Sun uniform over the sphere (t, n, h), circular orbits at 300-1000 km (exponential
atmosphere, flow along t at the circular speed), a0 in 0.05-0.5 mm/s^2 (A/m from eq 13), cos
theta uniform in [-1, 1] (both signs: maximum or minimum a_h). The SLSQP side builds its
objective independently of the solver, from the paper's equations re-implemented here in
numpy: eq 15 di/dt = (r cos theta / h) a_h, eq 17 da/dt = (2 a^2 v / mu) a_t, eq 12 (SRP,
-a0 (s.N)^2 N on the sun-facing side) and eqs 4-10 (free-molecular flow,
-rho v^2 A/m [sigma_t |c| t + (eps1 + eps2 |c|) c N], c = t.N, eps1 = sigma_n vb/v,
eps2 = 2 - sigma_n - sigma_t); the script checks this against ``FlatPlate.acceleration``
first. SLSQP works on N in R^3 with |N|^2 = 1 as an equality, a_t >= 0 and s.N >= 0 as
inequalities (the rates scaled by a0 + 2q(sigma_t + eps1 + eps2)), with exact gradients
(checked against finite differences), ftol 1e-14; a start's end counts when it is feasible to
1e-12 of that scale after normalising N (and the summary also counts with only the ends
feasible to 1e-15: SLSQP's ends may trade a violation of up to 1e-12 for objective, which
ours never does).

Printed: per case the time of one ``ss.optimal_attitude`` call and of the 100-start SLSQP
search (each on one core), their ratio, and the relative objective difference
(SLSQP best - ours) / |ours|; then the worst case and a summary, including how many cases
SLSQP's best beats ours by more than 1e-9 relative (relative to |ours|, floored at 1e-6 of
the largest possible |di/dt|, (r |cos theta| / h) times the scale, where the optimum is 0).

Measured 2026-12-21 (1000 cases, seed 1, --workers 2 on this project's 2-core machine, otherwise
idle; scipy 1.17.1 in a separate venv with the wheel of main): ours 0.007 ms a call (median; mean
0.008, max 0.061; the paper's law takes the fast path), 0.002 ms a row batched over the 1000
rows on both cores; SLSQP 0.557 s a case (median; mean 0.620); time ratio per call median
7.4e4 (smallest 5818, largest 3.2e5), per batched row about 2.8e5. SLSQP's best minus ours,
relative: median 9.9e-16, largest 2.0e-11 (case 163, where SLSQP's end violates a_t >= 0 by
1.5e-13 of the scale and ours by 0), none above 1e-9, with either feasibility count; ours is
never worse. An earlier run (200 cases, a loaded machine, an older build) had SLSQP at 1.5-2.4 s
a case and ratios of 1.3e5-1.7e5.
Run again 2026-12-21 20:33-20:40 UTC (1000 cases, seed 1, --workers 2, a cargo build beside it
part of the time), with the binding that reads the plate in place and fills the result's
slots directly: ours 0.004 ms a call (median; mean 0.005, max 0.075), 0.003 ms a row batched;
SLSQP 0.626 s a case (median; mean 0.744); ratio per call median 1.46e5 (5883 to 9.3e5).
Objectives as before: largest SLSQP edge 2.03e-11 (case 163, with a 1.5e-13 violation), none
above 1e-9 either way.
"""

from __future__ import annotations

import argparse
import math
import os
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np

try:
    from scipy.optimize import minimize
except ImportError as e:  # pragma: no cover - the message is the point
    raise SystemExit("scipy is needed: .venv/bin/pip install scipy") from e

import solarsail as ss

SIGMA_N, SIGMA_T, VB = 0.8, 0.8, 0.05
EPS1, EPS2 = SIGMA_N * VB, 2.0 - SIGMA_N - SIGMA_T
FEAS = 1e-12
STRICT = 1e-15


def cases(n: int, seed: int) -> list:
    rng = np.random.default_rng(seed)
    out = []
    atm = ss.ExponentialAtmosphere()
    for _ in range(n):
        s = rng.normal(size=3)
        s /= np.linalg.norm(s)
        h = rng.uniform(300e3, 1000e3)
        r = ss.R_EARTH_M + h
        a0 = rng.uniform(0.05e-3, 0.5e-3)
        c = rng.uniform(-1.0, 1.0)
        out.append(dict(sun=s, r=r, v=math.sqrt(ss.MU_EARTH / r), rho=atm.density(h), a0=a0,
                        am=ss.FlatPlate.area_to_mass_from_a0(a0), cos_theta=c))
    return out


def accel(N: np.ndarray, k: dict) -> np.ndarray:
    """SRP (eq 12, sun-facing side) + free-molecular flow (eqs 4-10), t, n, h [m/s^2]."""
    u = k["sun"] @ N
    c = N[0]
    q = 0.5 * k["rho"] * k["v"] ** 2 * k["am"]
    t = np.array([1.0, 0.0, 0.0])
    return -k["a0"] * u * abs(u) * N - 2.0 * q * (SIGMA_T * abs(c) * t + (EPS1 + EPS2 * abs(c)) * c * N)


def rates(a: np.ndarray, k: dict) -> tuple:
    """(di/dt, da/dt) on the circular orbit (eqs 15, 17)."""
    r, v, mu = k["r"], k["v"], ss.MU_EARTH
    return r * k["cos_theta"] / math.sqrt(mu * r) * a[2], 2.0 * r * r * v / mu * a[0]


def scale(k: dict) -> float:
    q = 0.5 * k["rho"] * k["v"] ** 2 * k["am"]
    return k["a0"] + 2.0 * q * (SIGMA_T + EPS1 + EPS2)


def accel_jacobian(N: np.ndarray, k: dict) -> tuple:
    """accel(N) for any N in R^3 (the model at |N| = 1) and its Jacobian d a / d N."""
    s = k["sun"]
    u = s @ N
    c = N[0]
    q = 0.5 * k["rho"] * k["v"] ** 2 * k["am"]
    a0, kq = k["a0"], 2.0 * q
    ex = np.array([1.0, 0.0, 0.0])
    ac, sc = abs(c), math.copysign(1.0, c) if c != 0.0 else 0.0
    a = -a0 * u * abs(u) * N - kq * (SIGMA_T * ac * ex + (EPS1 + EPS2 * ac) * c * N)
    jac = (-a0 * (2.0 * abs(u) * np.outer(N, s) + u * abs(u) * np.eye(3))
           - kq * (SIGMA_T * sc * np.outer(ex, ex) + (EPS1 * c + EPS2 * ac * c) * np.eye(3)
                   + (EPS1 + 2.0 * EPS2 * ac) * np.outer(N, ex)))
    return a, jac


def slsqp(k: dict, starts: int, seed: int) -> tuple:
    """The best feasible end of `starts` SLSQP runs from random normals: (di/dt, N, seconds,
    runs that ended with a failure status, the best end's constraint violation / scale, the
    best di/dt among ends feasible to STRICT)."""
    rng = np.random.default_rng(seed)
    sc = scale(k)
    sign = math.copysign(1.0, k["cos_theta"])
    sun = k["sun"]
    cons = [dict(type="ineq", fun=lambda N: accel_jacobian(N, k)[0][0] / sc,
                 jac=lambda N: accel_jacobian(N, k)[1][0] / sc),
            dict(type="ineq", fun=lambda N: sun @ N, jac=lambda N: sun),
            dict(type="eq", fun=lambda N: N @ N - 1.0, jac=lambda N: 2.0 * N)]

    def f(N):
        a, j = accel_jacobian(N, k)
        return -sign * a[2] / sc, -sign * j[2] / sc

    t0 = time.perf_counter()
    best, best_n, failed = -math.inf, None, 0
    strict, viol = -math.inf, 0.0
    for _ in range(starts):
        x0 = rng.normal(size=3)
        x0 /= np.linalg.norm(x0)
        res = minimize(f, x0, jac=True, method="SLSQP", constraints=cons, options=dict(ftol=1e-14, maxiter=200))
        failed += not res.success
        N = res.x / np.linalg.norm(res.x)
        a = accel(N, k)
        if not np.all(np.isfinite(a)) or a[0] / sc < -FEAS or sun @ N < -FEAS:
            continue
        di = rates(a, k)[0]
        v = max(0.0, -a[0] / sc, -(sun @ N))
        if di > best:
            best, best_n, viol = di, N, v
        if v <= STRICT and di > strict:
            strict = di
    return best, best_n, time.perf_counter() - t0, failed, viol, strict


def ours(k: dict) -> tuple:
    plate = ss.FlatPlate(k["a0"], k["am"], SIGMA_N, SIGMA_T, VB)
    t0 = time.perf_counter()
    res = ss.optimal_attitude(plate, k["sun"], density=k["rho"], speed=k["v"], radius=k["r"], cos_theta=k["cos_theta"])
    dt = time.perf_counter() - t0
    return res, dt


def _slsqp_job(args):
    k, starts, seed = args
    # a run that diverges (|N| overflowing) ends infeasible and is not counted
    with np.errstate(all="ignore"):
        return slsqp(k, starts, seed)


def check_model(ks: list) -> float:
    """The largest difference between this script's acceleration and FlatPlate.acceleration,
    relative to the scale, over random normals."""
    rng = np.random.default_rng(5)
    worst = 0.0
    for k in ks[:50]:
        plate = ss.FlatPlate(k["a0"], k["am"], SIGMA_N, SIGMA_T, VB)
        for _ in range(4):
            N = rng.normal(size=3)
            N /= np.linalg.norm(N)
            if k["sun"] @ N < 0:
                N = -N
            d = np.abs(accel(N, k) - plate.acceleration(N, k["sun"], k["rho"], k["v"])).max() / scale(k)
            worst = max(worst, d)
    return worst


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=1000)
    parser.add_argument("--starts", type=int, default=100)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--quiet", action="store_true", help="summary only")
    args = parser.parse_args()
    ks = cases(args.cases, args.seed)
    print(f"model check: max |a_script - FlatPlate.acceleration| / scale = {check_model(ks):.2e}")

    # ours, one call at a time on this core (and the batch for its throughput)
    mine = [ours(k) for k in ks]
    # the batch: every case's Sun, flow and orbit with the first case's plate (one plate a call)
    sun = np.array([k["sun"] for k in ks])
    col = {name: np.array([k[name] for k in ks]) for name in ("rho", "v", "r", "cos_theta")}
    plate0 = ss.FlatPlate(ks[0]["a0"], ks[0]["am"], SIGMA_N, SIGMA_T, VB)
    t0 = time.perf_counter()
    ss.optimal_attitudes(plate0, sun, density=col["rho"], speed=col["v"], radius=col["r"], cos_theta=col["cos_theta"])
    batch_s = time.perf_counter() - t0

    jobs = [(k, args.starts, args.seed * 100_003 + i) for i, k in enumerate(ks)]
    t0 = time.perf_counter()
    if args.workers > 1:
        with ProcessPoolExecutor(args.workers) as pool:
            theirs = list(pool.map(_slsqp_job, jobs, chunksize=1))
    else:
        theirs = [_slsqp_job(j) for j in jobs]
    wall = time.perf_counter() - t0

    rel, ratio, t_ours, t_sl, viols = [], [], [], [], []
    worse, worse_strict = [], []
    for i, ((res, dt), (best, best_n, ts, failed, viol, strict)) in enumerate(zip(mine, theirs)):
        o = res.objective
        k = ks[i]
        # relative to |ours|, floored at 1e-6 of the largest possible |di/dt| (r|cos theta|/h) * scale
        floor = 1e-6 * abs(k["r"] * k["cos_theta"] / math.sqrt(ss.MU_EARTH * k["r"])) * scale(k)
        d = (best - o) / max(abs(o), floor) if best_n is not None else -math.inf
        rel.append(d)
        viols.append(viol)
        if (strict - o) / max(abs(o), floor) > 1e-9:
            worse_strict.append(i)
        ratio.append(ts / dt)
        t_ours.append(dt)
        t_sl.append(ts)
        if not args.quiet:
            print(f"case {i:4d}: ours {dt * 1e3:8.3f} ms ({res.status}, {res.branch}), SLSQP {ts:7.3f} s, "
                  f"ratio {ts / dt:9.0f}, (SLSQP - ours)/|ours| = {d: .3e} (its violation {viol:.1e}), "
                  f"SLSQP runs not converged {failed}")
        if d > 1e-9:
            worse.append(i)
    rel = np.array(rel)
    ratio = np.array(ratio)
    w = int(np.argmax(rel))
    feasible = np.isfinite(rel)
    print()
    print(f"cases {len(ks)}, {args.starts} SLSQP starts each, {args.workers} workers ({wall:.1f} s wall)")
    print(f"ours per call: mean {np.mean(t_ours) * 1e3:.3f} ms, median {np.median(t_ours) * 1e3:.3f} ms, "
          f"max {np.max(t_ours) * 1e3:.3f} ms; batched (one plate, {len(ks)} rows, all cores) "
          f"{batch_s / len(ks) * 1e3:.3f} ms a row")
    print(f"SLSQP per case: mean {np.mean(t_sl):.3f} s, median {np.median(t_sl):.3f} s")
    print(f"time ratio SLSQP/ours: median {np.median(ratio):.0f}, min {np.min(ratio):.0f}, max {np.max(ratio):.0f}")
    print(f"SLSQP found no feasible end in {int((~feasible).sum())} cases")
    print(f"relative difference (SLSQP - ours)/|ours|: max {rel[feasible].max():.3e} (case {w}), "
          f"median {np.median(rel[feasible]):.3e}, min {rel[feasible].min():.3e}")
    kw = ks[w]
    print(f"worst case {w}: sun {np.round(kw['sun'], 6).tolist()}, altitude {(kw['r'] - ss.R_EARTH_M) / 1e3:.1f} km, "
          f"a0 {kw['a0'] * 1e3:.4f} mm/s^2, cos theta {kw['cos_theta']:.4f}, ours {mine[w][0].objective:.6e} rad/s "
          f"({mine[w][0].status}, {mine[w][0].branch}); SLSQP's best there violates its constraints by "
          f"{viols[w]:.2e} of the scale, ours by {mine[w][0].max_violation:.2e} (normalised)")
    print(f"cases where SLSQP's best beats ours by more than 1e-9 relative: {len(worse)} {worse[:20]}")
    print(f"  counting only SLSQP ends feasible to {STRICT:g} of the scale: {len(worse_strict)} {worse_strict[:20]}")
    print(f"cases where ours beats SLSQP's best by more than 1e-9 relative: {int((rel[feasible] < -1e-9).sum())}")


if __name__ == "__main__":
    main()
