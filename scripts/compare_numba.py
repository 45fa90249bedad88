"""A numba peer of paper 001's locally optimal attitude and of its LEO mission, for speed
comparisons with ``ss.optimal_attitude`` / ``ss.optimal_attitudes`` and ``ss.Mission``.

Needs numba, which solarsail does not depend on:

    /tmp/nb-venv/bin/pip install numba numpy
    /tmp/nb-venv/bin/python scripts/compare_numba.py attitude [--cases 1000] [--seed 1] [--dense]
    /tmp/nb-venv/bin/python scripts/compare_numba.py mission [--altitude-km 700] [--a0 0.2] [--days 10] [--step-s 60]

Model (as compare_scipy.py's): in t, n, h with c = t.N, u = s.N >= 0, kq = rho v^2 A/m, SRP
-a0 u^2 N (eq 12) plus free-molecular flow -kq [sigma_t |c| t + (eps1 + eps2 |c|) c N] (eqs 4-10),
eps1 = sigma_n vb/v, eps2 = 2 - sigma_n - sigma_t, sigma_n = sigma_t = 0.8, vb/v = 0.05,
A/m = a0 / (2 eta P), eta = 0.85, P = 4.56e-6 N/m^2.

Solver (``solve``, @njit): maximize S a_h (S = sign cos theta) subject to a_t >= 0, u >= 0.
With drag c > 0 gives a_t < 0 and the seam c = 0 gives a_t = 0; at c = -w < 0,
a_t = w [a0 u^2 - kq g(w)], g = sigma_t + eps1 w + eps2 w^2, and S a_h = -S N_h [a0 u^2 -
kq (eps1 w + eps2 w^2)], a cubic in N (and nothing off the seam is feasible if a0 < kq sigma_t).
The optimum is the best of: (1) the seam, closed form: on N = (0, cos phi, sin phi), with
s_n + i s_h = p e^{i psi}, chi = phi - psi, S a_h = -S a0 p^2 sin(phi) cos^2(chi) is stationary
where 3 cos(2 chi + psi) = cos psi (every root with |chi| <= pi/2 compared: the no-drag
solution); (2) the boundary a_t = 0, c < 0, where S a_h = -S kq sigma_t N_h: at each w a circle
cut by the plane s.N = sqrt(kq g(w)/a0), whose better point has -S N_h = -S d s_h/p^2 +
|s_n| sqrt(D)/p (d = u_req + s_t w, D = 1 - w^2 - d^2/p^2), smooth in w: 48 samples, interval
edges and slivers as roots of D and D', each maximum a root of its analytic derivative (regula
falsi to 1e-15 in w); (3) interior stationary points: Newton ascents on the sphere (exact
gradient and Hessian of the cubic, stopped where a step would leave the feasible set) from the
discrete local maxima of an 8 x 32 grid over the back hemisphere (peaks over 0.1 scale below
the best seam/boundary value skipped), from each seam stationary point nudged to c < 0 and
from the boundary optimum nudged inwards (optima hugging the seam or the boundary, which a
grid misses at any density). ``--dense`` re-solves every case on a 192 x 768 grid with 4096
samples and no peak skipped; 20 000 cases (seeds 11-30) gave the same optimum (to 2.3e-14
relative) on grids from 4 x 16 to 16 x 64 as on 128 x 512 with 4096 samples.

Mission (section V with ss.Mission.leo_inclination's conventions): mu = 398600 km^3/s^2,
R_E = 6378.16 km, r0 = (R_E + h0, 0, 0), v0 = (0, sqrt(mu/r0), 0), Sun (cos L, cos eps sin L,
sin eps sin L), eps = 23.44 deg, L = 2 pi t / 365.25 d, Vallado's table (VALLADO_TABLE of
crates/sail-core/src/leo/atmosphere.rs), q from the inertial speed, no shadow, S from the node
vector z x h (+x while exactly equatorial). Fixed-step RK4 with the attitude solved at every
stage, either "law free" (the law's jumps fall inside steps) or "switches located" (S and the
branch, seam or off it, held over a step; a step where either changes is cut at the switch,
regula falsi to 1e-3 s, as an integrator with events does); gains are final minus initial
osculating elements; each run at the step, half and (located) a quarter of it.

Measured 2026-12-21 (UTC) on a 2-core machine shared with other jobs (cargo builds and tests
throughout, load 1.6-2.8: absolute times moved by up to 50 % between runs, ratios less), numba
0.68.1, the wheel of main at b8d5c31.

attitude --cases 1000 --seed 1 --dense, two runs (15:13, 15:16 UTC): numba per call (median
of 7, dispatch included) 7.18 / 6.26 us (mean 7.05 / 6.53, max 20.0 / 23.9), in one kernel
4.64 / 4.87 us a row; ss.optimal_attitude 20.69 / 19.02 us (mean 21.6 / 19.6, max 39.6 /
43.9); ratio numba/ss per call median 0.30 / 0.30 (0.11 to 1.03); at 15:07, a quieter minute
and before the a0 < kq sigma_t exit, 5.47 against 13.62 us (0.34). Batch (one plate, the
first case's, on all rows): ss.optimal_attitudes 7.32 / 4.24 us a row on rayon's 2 threads,
numba 4.57 / 5.12 us on 1 thread, 8.00 / 2.67 us with prange on 2. Objectives
(numba - ss)/max(|ss|, floor): median 3.8e-16, none beyond 1e-9 either way (per call or
batched); the largest, 1.7e-11, case 947 (sun [0.224847, 0.212007, -0.951051], 617.3 km,
a0 0.1696 mm/s^2, cos theta -4.53e-6), has the same normal and a_tnh from both: ss's
objective is 1.7e-11 off (r cos theta / h) a_h, its rate rounded at a tiny cos theta. The
branches agree case by case (seam/nds 735, boundary/full 13, interior/srp_dominated 252).
Dense check: -2.2e-15 to +1.4e-14.
Run again at 20:30 UTC (attitude --cases 1000 --seed 1, the wheel of the commit that made
the binding read the plate in place and fill the result's slots directly, a scipy run
starting beside it): numba per call 4.24 us median (max 13.8), one kernel 3.04 us a row;
ss.optimal_attitude 4.18 us (mean 4.35, max 6.94); ratio median 0.93 (0.37 to 2.84); batch
ss 1.86 us a row (2 threads), numba 3.02 (1 thread), 1.55 (prange); objectives as above.
Run again at 00:01 UTC 2026-12-22 (the same command; since the fast path remembers the last
problem it solved, each call is now timed with the previous case in turn and halved, for
both): numba per call 3.22 us median (max 8.01), one kernel 2.30 us a row; ss.optimal_attitude
3.19 us (max 4.92); ratio median 0.98 (0.52 to 2.21); batch ss 1.60 us a row (2 threads),
numba 2.32 (1 thread), 1.21 (prange); objectives as above.

mission again at 00:58 UTC 2026-12-22 (the wheel of the commit that remembers the fast path's
last candidates, with the table's rows stepped through): numba RK4 switches located 0.0517 s
a simulated day at 60 s, 0.0773 at 30 s, 0.1299 at 15 s (di 0.1993639 / 0.1993917 /
0.1993928 deg); ss full rtol 1e-10 0.0089 s a day (di 0.1994025 deg, da 28.0476 km), rtol
1e-12 0.0146 (0.1994035 deg), averaged 0.0057; ratios 5.84 (60 s) and 14.66 (15 s).

mission (700 km, 0.2 mm/s^2, 10 days, step 60 s; 15:26): switches located, 60 s: 0.1026 s a
simulated day (37.5 s a year), di 0.1993639 deg, da 27.7967 km; 30 s: 0.1303 s/day,
0.1993917 deg, 28.0381 km (step check: di -2.8e-5 deg, -1.4e-4 relative; da -241 m, RK4's
drift at ~98 steps an orbit); 15 s: 0.2227 s/day, 0.1993928 deg, 28.0469 km. Law free: 60 s
0.0512 s/day, 0.2100396 deg; 30 s 0.1967327 deg (step check +1.3e-2 deg, +6.8e-2: not
converged). ss full (rtol 1e-10): 0.1540 s/day (56.2 s a year), 0.1994580 deg, 28.0480 km;
rtol 1e-12: 0.2276 s/day, 0.1994033 deg, 28.0472 km; averaged: 0.0804 s/day, 0.1993924 deg,
27.9819 km. Time numba (located, 60 s)/ss: 0.67 (full), 0.45 (full at 1e-12), 1.28
(averaged). The located runs converge to 0.199393 deg; ss full lies 6.5e-5 deg (3.3e-4) above
at its default rtol, 1.0e-5 deg (5.2e-5) at 1e-12: ss's tolerance is the larger error over 10
days; da at 15 s is within 1.1 m of ss (0.3 m at 1e-12). Two earlier runs (15:11, 15:14, the
switches located to 1e-6 s): di the same to 1e-7 deg, 0.0974 / 0.0945 s/day against ss's
0.1227 / 0.1483.
The same for the whole year (--days 365.25; 15:27-15:34): located 60 s 20.3 s, di 9.2142819
deg, da 1472.658 km (step check -2.5e-2 deg, -2.7e-3; da -17.0 km); 30 s 32.9 s, 9.2396221
deg, 1489.700 km; 15 s 84.7 s, 9.2408386 deg, 1490.067 km; law free 60 s 11.7 s, 9.2214048
deg, 1494.344 km; 30 s 36.2 s, 9.2281962 deg, 1469.295 km. ss full 57.9 s, 9.2409992 deg,
1490.339 km (README's Table 1 cell: 9.2410, 1490.3); at rtol 1e-12 81.9 s, 9.2409370 deg,
1490.111 km; averaged 11.2 s, 9.2408252 deg, 1491.192 km. So a year at 60 s takes 0.35 of
ss's time but is 2.9e-3 low in di and 17.7 km in da; at 15 s it is within 1.7e-5 (di) and
272 m (da) of ss, 1.1e-5 and 44 m of ss at 1e-12, in 1.46 of ss's time. An earlier year run
(15:18, switches to 1e-6 s): located 39.9 / 47.5 / 62.5 s, ss 51.3 s (1e-12 83.9 s, averaged
13.2 s), di alike to 2e-5 deg.
mission (500 km, 0.3 mm/s^2, 3 days; 15:27): a0 < kq sigma_t throughout, only the seam is
feasible: located 60 s 0.0089 s/day (3.2 s a year), di 0.0957830 deg, da -70.4 m (30 s
-2.2 m, 15 s -0.1 m: RK4's drift; the no-drag solution keeps a), step check -7.5e-7 deg
(-7.8e-6); ss full 0.0177 s/day (6.5 s a year), 0.0957838 deg, da -0.0 km; time ratio 0.50
(0.36 against rtol 1e-12, 0.46 against averaged); a run at 15:15: 0.0076 against 0.0225 (0.33).
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

try:
    import numba
    from numba import njit, prange
except ImportError:  # the module still imports (pure Python, unusably slow); main() refuses
    numba = None
    prange = range

    def njit(*args, **kwargs):
        return args[0] if args and callable(args[0]) else (lambda f: f)

import solarsail as ss

SIGMA_N, SIGMA_T, VB = 0.8, 0.8, 0.05
EPS1, EPS2 = SIGMA_N * VB, 2.0 - SIGMA_N - SIGMA_T
ETA, P_SRP = 0.85, 4.56e-6
MU_PAPER, RE_PAPER = 398600e9, 6378.16e3
OBLIQUITY, YEAR_S = math.radians(23.44), 365.25 * 86400.0
FEAS = 1e-13  # a candidate's a_t / scale and s.N may fall this far below 0 (rounding)
VALLADO = np.array([  # (base altitude km, density kg/m^3, scale height km)
    (0, 1.225, 7.249), (25, 3.899e-2, 6.349), (30, 1.774e-2, 6.682), (40, 3.972e-3, 7.554),
    (50, 1.057e-3, 8.382), (60, 3.206e-4, 7.714), (70, 8.770e-5, 6.549), (80, 1.905e-5, 5.799),
    (90, 3.396e-6, 5.382), (100, 5.297e-7, 5.877), (110, 9.661e-8, 7.263), (120, 2.438e-8, 9.473),
    (130, 8.484e-9, 12.636), (140, 3.845e-9, 16.149), (150, 2.070e-9, 22.523), (180, 5.464e-10, 29.740),
    (200, 2.789e-10, 37.105), (250, 7.248e-11, 45.546), (300, 2.418e-11, 53.628), (350, 9.518e-12, 53.298),
    (400, 3.725e-12, 58.515), (450, 1.585e-12, 60.828), (500, 6.967e-13, 63.822), (600, 1.454e-13, 71.835),
    (700, 3.614e-14, 88.667), (800, 1.170e-14, 124.64), (900, 5.245e-15, 181.05), (1000, 3.019e-15, 268.00),
], dtype=np.float64)


def config(nxi: int = 8, nphi: int = 32, samples: int = 48, margin: float = 0.1) -> tuple:
    """The solver's settings (grid nodes (nxi, nphi, 3) over c < 0, boundary samples, margin)."""
    xi = (np.arange(nxi) + 0.5) * (0.5 * math.pi / nxi)  # polar angle from -t, cell centres
    X, P = np.meshgrid(xi, np.arange(nphi) * (2.0 * math.pi / nphi), indexing="ij")
    grid = np.stack([-np.cos(X), np.sin(X) * np.cos(P), np.sin(X) * np.sin(P)], axis=-1)
    return np.ascontiguousarray(grid), samples, float(margin)


@njit
def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@njit
def accel(n0, n1, n2, s, a0, kq):
    """SRP (eq 12) + free-molecular flow (eqs 4-10) in t, n, h, either side of the plate."""
    u, ac = s[0] * n0 + s[1] * n1 + s[2] * n2, abs(n0)
    f = -a0 * u * abs(u) - kq * (EPS1 + EPS2 * ac) * n0
    return f * n0 - kq * SIGMA_T * ac, f * n1, f * n2


@njit
def seam(s, k0, sg):
    """The no-drag solution (the best N with t.N = 0, s.N >= 0) and the seam's stationary points."""
    p, psi = math.hypot(s[1], s[2]), math.atan2(s[2], s[1])
    bv, bphi = 0.0, psi + 0.5 * math.pi  # u = 0: a_h = 0
    ac = math.acos(math.cos(psi) / 3.0)
    roots, m = np.empty((6, 3)), 0
    for sgn in (-1.0, 1.0):
        for k in (-1.0, 0.0, 1.0):
            chi = 0.5 * (sgn * ac - psi) + k * math.pi
            if abs(chi) <= 0.5 * math.pi:
                phi = chi + psi
                roots[m, 0], roots[m, 1], roots[m, 2] = 0.0, math.cos(phi), math.sin(phi)
                m += 1
                v = -sg * math.sin(phi) * k0 * (p * math.cos(chi)) ** 2
                if v > bv:
                    bv, bphi = v, phi
    return np.array([0.0, math.cos(bphi), math.sin(bphi)]), roots[:m]


@njit
def _bnd(w, s, p2, k0, kq, sg):
    """On a_t = 0 at c = -w: (D (>= 0 where the boundary exists), dD/dw, phi = the better
    point's -S N_h, dphi/dw)."""
    ureq = math.sqrt(kq * (SIGMA_T + EPS1 * w + EPS2 * w * w) / k0)
    d = ureq + s[0] * w
    dd = kq * (EPS1 + 2.0 * EPS2 * w) / (2.0 * k0 * ureq) + s[0]
    D, p = 1.0 - w * w - d * d / p2, math.sqrt(p2)
    sq = math.sqrt(D) if D > 0.0 else 0.0
    Dp = -2.0 * w - 2.0 * d * dd / p2
    dphi = -sg * s[2] * dd / p2 + abs(s[1]) / p * Dp / (2.0 * sq) if sq > 0.0 else (math.inf if Dp > 0.0 else -math.inf)
    return D, Dp, -sg * d * s[2] / p2 + abs(s[1]) / p * sq, dphi


@njit
def _bnd_point(w, s, p2, k0, kq, sg):
    d = math.sqrt(kq * (SIGMA_T + EPS1 * w + EPS2 * w * w) / k0) + s[0] * w
    sq, p = math.sqrt(max(1.0 - w * w - d * d / p2, 0.0)), math.sqrt(p2)
    sig = -sg * (1.0 if s[1] >= 0.0 else -1.0)
    y, z = d * s[1] / p2 - sig * sq * s[2] / p, d * s[2] / p2 + sig * sq * s[1] / p
    m = math.sqrt(w * w + y * y + z * z)
    return np.array([-w / m, y / m, z / m])


@njit
def _root(a, b, which, s, p2, k0, kq, sg):
    """A zero of _bnd(...)[which] between a (positive side) and b by regula falsi (Illinois;
    bisection where a value is infinite); returns the end on a's side."""
    fa, fb = _bnd(a, s, p2, k0, kq, sg)[which], _bnd(b, s, p2, k0, kq, sg)[which]
    side = 0
    for _ in range(100):
        m = 0.5 * (a + b)
        if math.isfinite(fa) and math.isfinite(fb) and fa != fb:
            m = a + (b - a) * min(max(fa / (fa - fb), 1e-3), 1.0 - 1e-3)
        if abs(b - a) <= 1e-15 or m == a or m == b:
            break
        fm = _bnd(m, s, p2, k0, kq, sg)[which]
        if fm > 0.0:
            a, fa, fb, side = m, fm, (0.5 * fb if side == 1 else fb), 1
        else:
            b, fb, fa, side = m, fm, (0.5 * fa if side == -1 else fa), -1
    return a


@njit
def boundary(s, k0, kq, sg, M):
    """The best w on the boundary a_t = 0, c = -w < 0 (-1.0 if none): a scan, then roots."""
    p2 = s[1] * s[1] + s[2] * s[2]
    best_v, best_w = -math.inf, -1.0
    if p2 < 1e-24 or kq <= 0.0 or k0 <= 0.0:
        return best_w
    prev = _bnd(0.0, s, p2, k0, kq, sg)
    pw, psign = 0.0, prev[3]  # the last point inside an interval and phi' there
    for i in range(1, M + 1):
        w, lo, hi = i / M, -1.0, -1.0
        cur = _bnd(w, s, p2, k0, kq, sg)
        if prev[0] < 0.0 and cur[0] >= 0.0:  # entering: phi' = +inf at the edge
            pw, psign = _root(w, w - 1.0 / M, 0, s, p2, k0, kq, sg), math.inf
        elif prev[0] < 0.0 and cur[0] < 0.0:  # a sliver between samples, at a maximum of D
            if prev[1] > 0.0 and cur[1] < 0.0:
                wm = _root(w - 1.0 / M, w, 1, s, p2, k0, kq, sg)
                if _bnd(wm, s, p2, k0, kq, sg)[0] >= 0.0:
                    lo, hi = _root(wm, w - 1.0 / M, 0, s, p2, k0, kq, sg), _root(wm, w, 0, s, p2, k0, kq, sg)
        elif cur[0] >= 0.0:
            if psign > 0.0 and cur[3] <= 0.0:
                lo, hi = pw, w
            pw, psign = w, cur[3]
        elif psign > 0.0:  # leaving: phi' = -inf at the edge
            lo, hi = pw, _root(w - 1.0 / M, w, 0, s, p2, k0, kq, sg)
        if lo >= 0.0:
            wc = _root(lo, hi, 3, s, p2, k0, kq, sg)
            v = _bnd(wc, s, p2, k0, kq, sg)[2]
            if v > best_v:
                best_v, best_w = v, wc
        prev = cur
    return best_w


@njit
def _fback(n0, n1, n2, s, k0, kq, sg):
    """S a_h / scale on the back branch c < 0, and whether a_t >= 0 and s.N >= 0 hold."""
    w, u = -n0, s[0] * n0 + s[1] * n1 + s[2] * n2
    ok = w > 0.0 and u >= 0.0 and k0 * u * u >= kq * (SIGMA_T + EPS1 * w + EPS2 * w * w)
    return -sg * n2 * (k0 * u * u - kq * (EPS1 * w + EPS2 * w * w)), ok


@njit
def ascent(n, s, k0, kq, sg):
    """Feasible Newton ascent of f = S a_h / scale = -S N_h B(N) on the sphere from n (exact
    gradient and Hessian); it stops where a step would leave the feasible set."""
    x, y, z = n[0], n[1], n[2]
    f = _fback(x, y, z, s, k0, kq, sg)[0]
    s0, s1, s2 = s[0], s[1], s[2]
    for _ in range(50):
        u = s0 * x + s1 * y + s2 * z
        B = k0 * u * u + kq * EPS1 * x - kq * EPS2 * x * x
        q0, q1, q2 = 2.0 * k0 * u * s0 + kq * EPS1 - 2.0 * kq * EPS2 * x, 2.0 * k0 * u * s1, 2.0 * k0 * u * s2
        g0, g1, g2 = -sg * z * q0, -sg * z * q1, -sg * (z * q2 + B)  # q = grad B
        c, hx = -sg * z * 2.0 * k0, 2.0 * sg * z * kq * EPS2  # H = c ss' + hx e0e0' - S(e2q' + qe2')
        if abs(x) < 0.9:  # a tangent basis b, e at N
            b0, b1, b2 = 1.0 - x * x, -x * y, -x * z
        else:
            b0, b1, b2 = -y * x, 1.0 - y * y, -y * z
        m = math.sqrt(b0 * b0 + b1 * b1 + b2 * b2)
        b0, b1, b2 = b0 / m, b1 / m, b2 / m
        e0, e1, e2 = y * b2 - z * b1, z * b0 - x * b2, x * b1 - y * b0
        lam = g0 * x + g1 * y + g2 * z
        gb, ge = g0 * b0 + g1 * b1 + g2 * b2, g0 * e0 + g1 * e1 + g2 * e2
        sb, se = s0 * b0 + s1 * b1 + s2 * b2, s0 * e0 + s1 * e1 + s2 * e2
        qb, qe = q0 * b0 + q1 * b1 + q2 * b2, q0 * e0 + q1 * e1 + q2 * e2
        h11 = c * sb * sb + hx * b0 * b0 - 2.0 * sg * b2 * qb - lam
        h12 = c * sb * se + hx * b0 * e0 - sg * (b2 * qe + e2 * qb)
        h22 = c * se * se + hx * e0 * e0 - 2.0 * sg * e2 * qe - lam
        if math.hypot(gb, ge) < 1e-14:
            break
        det = h11 * h22 - h12 * h12
        if h11 < 0.0 and det > 0.0:
            p1, p2 = -(h22 * gb - h12 * ge) / det, -(h11 * ge - h12 * gb) / det
        else:
            p1, p2 = gb, ge
        moved = False
        for _ in range(40):
            pl = math.hypot(p1, p2)
            if pl > 0.3:
                p1, p2 = 0.3 * p1 / pl, 0.3 * p2 / pl
            tx, ty, tz = x + p1 * b0 + p2 * e0, y + p1 * b1 + p2 * e1, z + p1 * b2 + p2 * e2
            m = math.sqrt(tx * tx + ty * ty + tz * tz)
            ft, okt = _fback(tx / m, ty / m, tz / m, s, k0, kq, sg)
            if not okt:  # the path meets a_t = 0 or s.N = 0: that side is the boundary's
                break
            if ft >= f:
                moved = ft > f and pl > 1e-13  # else converged: no progress left in floats
                x, y, z, f = tx / m, ty / m, tz / m, ft
                break
            p1, p2 = 0.5 * p1, 0.5 * p2
        if not moved:
            break
    return np.array([x, y, z])


@njit
def _value(n, s, k0, kn, sg):
    """S a_h / scale of a candidate, -inf unless a_t >= 0 and s.N >= 0 (to FEAS)."""
    at, an, ah = accel(n[0], n[1], n[2], s, k0, kn)
    return sg * ah if at >= -FEAS and dot(s, n) >= -FEAS else -math.inf


@njit
def candidates(s, k0, kn, sg, cfg):
    """(best seam normal, its S a_h / scale, best normal off the seam, its value (-inf if
    none), its kind: 1 boundary, 2 interior); k0 = a0 / scale, kn = kq / scale."""
    grid, M, margin = cfg
    n_seam, roots = seam(s, k0, sg)
    v_seam = _value(n_seam, s, k0, kn, sg)
    n_off, v_off, kind = n_seam, -math.inf, 0
    if k0 <= 0.0 or k0 < kn * SIGMA_T:  # off the seam a_t >= 0 needs a0 >= a0 u^2 >= kq sigma_t
        return n_seam, v_seam, n_off, v_off, kind
    ns = roots.shape[0]
    seeds = np.empty((ns + 1, 3))
    seeds[:ns] = roots
    seeds[:ns, 0] = -1e-7  # seam points nudged to c < 0
    w = boundary(s, k0, kn, sg, M)
    if w >= 0.0:
        n = _bnd_point(w, s, s[1] ** 2 + s[2] ** 2, k0, kn, sg)
        n_off, v_off, kind = n, _value(n, s, k0, kn, sg), 1
        G = 2.0 * k0 * dot(s, n) * s  # inwards: up the gradient of a0 u^2 - kq g(w)
        G[0] += kn * (EPS1 + 2.0 * EPS2 * w)
        G -= dot(G, n) * n
        seeds[ns] = n + 1e-9 * G / math.sqrt(dot(G, G))
        ns += 1
    for r in range(ns):
        n = seeds[r] / math.sqrt(dot(seeds[r], seeds[r]))
        if _fback(n[0], n[1], n[2], s, k0, kn, sg)[1]:
            n = ascent(n, s, k0, kn, sg)
            v = _value(n, s, k0, kn, sg)
            if v > v_off:
                n_off, v_off, kind = n, v, 2
    nxi, nphi = grid.shape[0], grid.shape[1]
    val = np.full((nxi, nphi), -math.inf)
    for i in range(nxi):
        for j in range(nphi):
            f, ok = _fback(grid[i, j, 0], grid[i, j, 1], grid[i, j, 2], s, k0, kn, sg)
            if ok:
                val[i, j] = f
    floor = max(v_seam, v_off) - margin
    for i in range(nxi):
        for j in range(nphi):
            v, peak = val[i, j], True
            if v < floor or v == -math.inf:
                continue
            for di in (-1, 0, 1):
                for dj in (-1, 0, 1):
                    ii, jj = (i + di, j + dj) if i + di >= 0 else (0, j + dj + nphi // 2)  # over the pole
                    if ii < nxi and (di != 0 or dj != 0) and val[ii, jj % nphi] > v:
                        peak = False
            if peak:
                n = ascent(grid[i, j].copy(), s, k0, kn, sg)
                v = _value(n, s, k0, kn, sg)
                if v > v_off:
                    n_off, v_off, kind = n, v, 2
    return n_seam, v_seam, n_off, v_off, kind


@njit
def solve(s, a0, kq, sg, cfg, cls=-1):
    """Paper 001's law: the best N (cls = -1), or the best on the seam (0) or off it (1; the
    seam if nothing is feasible there). Returns N, a_tnh [m/s^2], the branch (0 seam,
    1 boundary, 2 interior) and (best off the seam - seam) / scale."""
    scale = a0 + kq * (SIGMA_T + EPS1 + EPS2)
    n_seam, v_seam, n_off, v_off, kind = candidates(s, a0 / scale, kq / scale, sg, cfg)
    off = v_off > v_seam if cls < 0 else (cls == 1 and v_off > -math.inf)
    n, br = (n_off, kind) if off else (n_seam, 0)
    at, an, ah = accel(n[0], n[1], n[2], s, a0, kq)
    return n, np.array([at, an, ah]), br, v_off - v_seam


@njit(parallel=True)
def solve_rows(sun, a0, kq, sg, cfg):
    """a_tnh of each row (threads: numba.set_num_threads)."""
    out = np.empty((sun.shape[0], 3))
    for i in prange(sun.shape[0]):
        out[i] = solve(sun[i], a0[i], kq[i], sg[i], cfg)[1]
    return out


def cases(n: int, seed: int) -> list:
    """compare_scipy.py's cases (the same draws for the same seed)."""
    rng, atm, out = np.random.default_rng(seed), ss.ExponentialAtmosphere(), []
    for _ in range(n):
        s = rng.normal(size=3)
        s /= np.linalg.norm(s)
        h = rng.uniform(300e3, 1000e3)
        a0 = rng.uniform(0.05e-3, 0.5e-3)
        c = rng.uniform(-1.0, 1.0)
        r = ss.R_EARTH_M + h
        v, am, rho = math.sqrt(ss.MU_EARTH / r), ss.FlatPlate.area_to_mass_from_a0(a0), float(atm.density(h))
        out.append(dict(sun=s, r=r, v=v, rho=rho, a0=a0, am=am, cos_theta=c, kq=rho * v * v * am,
                        sg=1.0 if c >= 0.0 else -1.0, h_km=h / 1e3,
                        rate=r * c / math.sqrt(ss.MU_EARTH * r),  # di/dt per unit a_h (eq 15)
                        scale=a0 + rho * v * v * am * (SIGMA_T + EPS1 + EPS2)))
    return out


def median_time(fn, repeats: int) -> float:
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts))


def attitude(args) -> None:
    ks, cfg, R = cases(args.cases, args.seed), config(), args.repeats
    sun, a0s, kqs, sgs, rate, scale = (np.array([k[f] for k in ks]) for f in ("sun", "a0", "kq", "sg", "rate", "scale"))
    t0 = time.perf_counter()
    solve(sun[0], a0s[0], kqs[0], sgs[0], cfg)
    solve_rows(sun[:2], a0s[:2], kqs[:2], sgs[:2], cfg)
    print(f"JIT compile (solve, solve_rows): {time.perf_counter() - t0:.1f} s")
    rng, worst = np.random.default_rng(5), 0.0
    for k in ks[:50]:
        plate = ss.FlatPlate(k["a0"], k["am"], SIGMA_N, SIGMA_T, VB)
        for N in rng.normal(size=(4, 3)):
            N = N / np.linalg.norm(N) * (1.0 if k["sun"] @ N >= 0 else -1.0)
            d = np.array(accel(*N, k["sun"], k["a0"], k["kq"])) - plate.acceleration(N, k["sun"], k["rho"], k["v"])
            worst = max(worst, np.abs(d).max() / k["a0"])
    print(f"model check: max |a_numba - FlatPlate.acceleration| / a0 = {worst:.2e}")
    rows, names = [], ("seam", "boundary", "interior")
    for i, k in enumerate(ks):
        s, a0, kq, sg = k["sun"], k["a0"], k["kq"], k["sg"]
        plate = ss.FlatPlate(a0, k["am"], SIGMA_N, SIGMA_T, VB)
        kw = dict(density=k["rho"], speed=k["v"], radius=k["r"], cos_theta=k["cos_theta"])
        # each timed with the previous case in turn, halved: the fast path remembers the last
        # problem it solved, so the same call repeated would time that memory, not a solve
        p = ks[i - 1]
        plate_p = ss.FlatPlate(p["a0"], p["am"], SIGMA_N, SIGMA_T, VB)
        kw_p = dict(density=p["rho"], speed=p["v"], radius=p["r"], cos_theta=p["cos_theta"])
        tn = median_time(lambda: (solve(s, a0, kq, sg, cfg), solve(p["sun"], p["a0"], p["kq"], p["sg"], cfg)), R) / 2
        to = median_time(lambda: (ss.optimal_attitude(plate, s, **kw),
                                  ss.optimal_attitude(plate_p, p["sun"], **kw_p)), R) / 2
        n, a, br, _ = solve(s, a0, kq, sg, cfg)
        res = ss.optimal_attitude(plate, s, **kw)
        # (numba - ss) / |ss|, floored as compare_scipy does at 1e-6 of the largest |di/dt|
        rel = (k["rate"] * a[2] - res.objective) / max(abs(res.objective), 1e-6 * abs(k["rate"]) * k["scale"])
        rows.append((tn, to, rel, br, res, k["rate"] * a[2], n))
        if not args.quiet:
            print(f"case {i:4d}: numba {tn * 1e6:7.2f} us ({names[br]:8s}), ss {to * 1e6:7.2f} us ({res.branch}, "
                  f"{res.status}), ratio {tn / to:5.2f}, (numba - ss)/|ss| = {rel: .2e}")
    tn, to, rel = (np.array([r[j] for r in rows]) for j in range(3))
    ratio = tn / to
    # the batch: ss.optimal_attitudes takes one plate, so every row gets the first case's
    k0 = ks[0]
    plate0 = ss.FlatPlate(k0["a0"], k0["am"], SIGMA_N, SIGMA_T, VB)
    col = {f: np.array([k[f] for k in ks]) for f in ("rho", "v", "r", "cos_theta")}
    kq0, a00 = col["rho"] * col["v"] ** 2 * k0["am"], np.full(len(ks), k0["a0"])
    batch = lambda: ss.optimal_attitudes(plate0, sun, density=col["rho"], speed=col["v"], radius=col["r"],  # noqa: E731
                                         cos_theta=col["cos_theta"])
    ss_batch = median_time(batch, 5)
    threads = numba.get_num_threads()
    numba.set_num_threads(1)
    loop = median_time(lambda: solve_rows(sun, a0s, kqs, sgs, cfg), 5)
    nb_batch = median_time(lambda: solve_rows(sun, a00, kq0, sgs, cfg), 5)
    numba.set_num_threads(threads)
    nb_par = median_time(lambda: solve_rows(sun, a00, kq0, sgs, cfg), 5)
    sc0 = a00 + kq0 * (SIGMA_T + EPS1 + EPS2)
    ob, mb = batch().objective, solve_rows(sun, a00, kq0, sgs, cfg)[:, 2] * rate
    relb = (mb - ob) / np.maximum(np.abs(ob), 1e-6 * np.abs(rate) * sc0)
    n, us = len(ks), 1e6
    print(f"\ncases {n}, seed {args.seed}, each call timed {R} times (median)")
    print(f"numba per call (Python dispatch): median {np.median(tn) * us:.2f} us, mean {tn.mean() * us:.2f} us, "
          f"max {tn.max() * us:.2f} us; in one kernel (1 thread) {loop / n * us:.2f} us a row")
    print(f"ss.optimal_attitude per call:     median {np.median(to) * us:.2f} us, mean {to.mean() * us:.2f} us, "
          f"max {to.max() * us:.2f} us")
    print(f"ratio numba/ss per call: median {np.median(ratio):.2f}, min {ratio.min():.2f}, max {ratio.max():.2f}; "
          f"of the means {tn.mean() / to.mean():.2f}")
    print(f"batch, the first case's plate on every row ({n} rows): ss.optimal_attitudes {ss_batch / n * us:.2f} us "
          f"a row (rayon, {threads} threads); numba 1 thread {nb_batch / n * us:.2f} us a row (ratio "
          f"{nb_batch / ss_batch:.2f}), numba prange {threads} threads {nb_par / n * us:.2f} us (ratio {nb_par / ss_batch:.2f})")
    for name, r in (("per-call", rel), ("batch", relb)):
        print(f"{name} objectives (numba - ss)/max(|ss|, floor): max |.| {np.abs(r).max():.2e} (case "
              f"{int(np.argmax(np.abs(r)))}), median |.| {np.median(np.abs(r)):.2e}; numba better by > 1e-9: "
              f"{int((r > 1e-9).sum())} {np.flatnonzero(r > 1e-9)[:10].tolist()}, ss better by > 1e-9: "
              f"{int((r < -1e-9).sum())} {np.flatnonzero(r < -1e-9)[:10].tolist()}")
    w = int(np.argmax(np.abs(rel)))
    kw_, rw = ks[w], rows[w]
    print(f"worst case {w}: sun {np.round(kw_['sun'], 6).tolist()}, altitude {kw_['h_km']:.1f} km, a0 "
          f"{kw_['a0'] * 1e3:.4f} mm/s^2, cos theta {kw_['cos_theta']:.6g}: numba {rw[5]:.12e} rad/s ({names[rw[3]]}, "
          f"N {np.round(rw[6], 8).tolist()}), ss {rw[4].objective:.12e} ({rw[4].branch}, {rw[4].status}, N "
          f"{np.round(rw[4].normal_tnh, 8).tolist()}, its a_t/a0 in this model "
          f"{accel(*rw[4].normal_tnh, kw_['sun'], kw_['a0'], kw_['kq'])[0] / kw_['a0']:.1e})")
    br = np.array([r[3] for r in rows])
    print("numba branches: " + ", ".join(f"{nm} {int((br == j).sum())}" for j, nm in enumerate(names)) +
          "; ss branches: " + ", ".join(f"{b} {sum(r[4].branch == b for r in rows)}" for b in ("nds", "full", "srp_dominated")))
    if args.dense:
        t0 = time.perf_counter()
        dense = solve_rows(sun, a0s, kqs, sgs, config(192, 768, 4096, math.inf))[:, 2]
        d = (solve_rows(sun, a0s, kqs, sgs, cfg)[:, 2] - dense) * sgs / np.maximum(np.abs(dense), 1e-6 * scale)
        print(f"dense check (192 x 768 grid, 4096 samples, every peak polished; {time.perf_counter() - t0:.1f} s, "
              f"{threads} threads): (default - dense) S a_h relative: min {d.min():.2e}, max {d.max():.2e}")


@njit
def density(alt_m):
    """Vallado's exponential atmosphere [kg/m^3] (the last row above 1000 km)."""
    hk, k = alt_m / 1e3, 0
    while k + 1 < VALLADO.shape[0] and VALLADO[k + 1, 0] <= hk:
        k += 1
    return VALLADO[k, 1] * math.exp(-(hk - VALLADO[k, 0]) / VALLADO[k, 2])


@njit
def rhs(t, y, a0, am, cfg, sg, cls):
    """d(r, v)/dt with the law's attitude solved here, and two switching functions:
    r.(z x h)/|r| (the sign of cos theta) and (best off the seam - seam) / scale for the sign
    used. sg = 0: the sign at y, else held; cls: -1 the best branch, else held (solve)."""
    r, v = y[:3], y[3:]
    rn, vn = math.sqrt(dot(r, r)), math.sqrt(dot(v, v))
    th, hh = v / vn, np.cross(r, v)
    hh /= math.sqrt(dot(hh, hh))
    nh = np.cross(hh, th)
    L = 2.0 * math.pi * t / YEAR_S
    sun = np.array([math.cos(L), math.cos(OBLIQUITY) * math.sin(L), math.sin(OBLIQUITY) * math.sin(L)])
    node = np.array([-hh[1], hh[0], 0.0])  # z x h
    gs = dot(r, node) / rn if math.sqrt(dot(node, node)) > 1e-12 else r[0] / rn
    sg = sg if sg != 0.0 else (1.0 if gs >= 0.0 else -1.0)
    kq = density(rn - RE_PAPER) * vn * vn * am
    _, a, _, gc = solve(np.array([dot(sun, th), dot(sun, nh), dot(sun, hh)]), a0, kq, sg, cfg, cls)
    out = np.empty(6)
    out[:3] = v
    out[3:] = -MU_PAPER / rn ** 3 * r + a[0] * th + a[1] * nh + a[2] * hh
    return out, gs, gc


@njit
def _step(t, y, h, k1, a0, am, cfg, sg, cls):
    k2 = rhs(t + 0.5 * h, y + 0.5 * h * k1, a0, am, cfg, sg, cls)[0]
    k3 = rhs(t + 0.5 * h, y + 0.5 * h * k2, a0, am, cfg, sg, cls)[0]
    k4 = rhs(t + h, y + h * k3, a0, am, cfg, sg, cls)[0]
    return y + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


@njit
def rk4(y0, dt, days, a0, am, cfg, located):
    """Fixed-step RK4 to `days`, stopping at an impact; the law free at every stage, or
    (located) S and the branch held over a step and a step where either changes cut at the
    switch. Returns the final state, time, lowest altitude [m], steps, switches located."""
    y, t, low, steps, switches, T = y0.copy(), 0.0, math.inf, 0, 0, days * 86400.0
    k1, gs, gc = rhs(t, y, a0, am, cfg, 0.0, -1)
    while t < T - 1e-9 and low > 0.0:
        h = min(dt, T - t)
        if not located:
            y, t = _step(t, y, h, k1, a0, am, cfg, 0.0, -1), t + h
            k1 = rhs(t, y, a0, am, cfg, 0.0, -1)[0]
        else:
            sg, cls = (1.0 if gs >= 0.0 else -1.0), (1 if gc > 0.0 else 0)
            y1 = _step(t, y, h, k1, a0, am, cfg, sg, cls)
            k1n, gs1, gc1 = rhs(t + h, y1, a0, am, cfg, 0.0, -1)
            which = 0 if (gs1 >= 0.0) != (sg > 0.0) else (1 if (gc1 > 0.0) != (cls == 1) else -1)
            if which >= 0:  # the switch in (0, h]: g > 0 (>= 0 for S = +1) while the held mode holds
                switches += 1
                lo, hi, side = 0.0, h, 0
                flo = sg * gs if which == 0 else (gc if cls == 1 else -gc)
                fhi = sg * gs1 if which == 0 else (gc1 if cls == 1 else -gc1)
                for _ in range(60):
                    if hi - lo <= 1e-3:  # s: 1e-6 moved di by 4e-8 relative over 10 days
                        break
                    m = 0.5 * (lo + hi)
                    if math.isfinite(flo) and math.isfinite(fhi) and flo != fhi:
                        m = lo + (hi - lo) * min(max(flo / (flo - fhi), 1e-3), 1.0 - 1e-3)
                    _, gsm, gcm = rhs(t + m, _step(t, y, m, k1, a0, am, cfg, sg, cls), a0, am, cfg, sg, -1)
                    fm = sg * gsm if which == 0 else (gcm if cls == 1 else -gcm)
                    if fm > 0.0 or (fm == 0.0 and which == 0 and sg > 0.0):
                        lo, flo, fhi, side = m, fm, (0.5 * fhi if side == -1 else fhi), -1
                    else:
                        hi, fhi, flo, side = m, fm, (0.5 * flo if side == 1 else flo), 1
                h = hi
                y1 = _step(t, y, h, k1, a0, am, cfg, sg, cls)
                k1n, gs1, gc1 = rhs(t + h, y1, a0, am, cfg, 0.0, -1)
            y, t, k1, gs, gc = y1, t + h, k1n, gs1, gc1
        steps += 1
        low = min(low, math.sqrt(dot(y, y)) - RE_PAPER)
    return y, t, low, steps, switches


def elements(y: np.ndarray) -> tuple:
    """(a [m], i [rad]) of the osculating orbit."""
    r, v = y[:3], y[3:]
    h = np.cross(r, v)
    return 1.0 / (2.0 / np.linalg.norm(r) - v @ v / MU_PAPER), math.acos(max(-1.0, min(1.0, h[2] / np.linalg.norm(h))))


def mission(args) -> None:
    h0, a0, days, dt = args.altitude_km * 1e3, args.a0 * 1e-3, args.days, args.step_s
    am, r0, cfg = a0 / (2.0 * ETA * P_SRP), RE_PAPER + h0, config()
    y0 = np.array([r0, 0.0, 0.0, 0.0, math.sqrt(MU_PAPER / r0), 0.0])
    t0 = time.perf_counter()
    for located in (False, True):
        rk4(y0, 60.0, 60.0 / 86400.0, a0, am, cfg, located)
    print(f"JIT compile (rk4 with the solver inlined): {time.perf_counter() - t0:.1f} s")
    print(f"mission: {args.altitude_km:g} km, a0 {args.a0:g} mm/s^2, {days:g} days")
    a_start, i_start = elements(y0)
    runs = {}
    for located, step in [(True, dt), (True, dt / 2), (True, dt / 4), (False, dt), (False, dt / 2)]:
        t0 = time.perf_counter()
        y, t, low, steps, sw = rk4(y0, step, days, a0, am, cfg, located)
        wall, sim = time.perf_counter() - t0, t / 86400.0
        a, i = elements(y)
        name = f"numba RK4 {'switches located' if located else 'law free'}, step {step:g} s"
        runs[name] = (math.degrees(i - i_start), (a - a_start) / 1e3, wall / sim)
        print(f"{name}: {wall:.2f} s ({wall / sim:.4f} s a simulated day, {wall / sim * 365.25:.1f} s a year), "
              f"{steps} steps, {sw} switches; to day {sim:.3f}: di {runs[name][0]:.7f} deg, da {runs[name][1]:.4f} km, "
              f"lowest altitude {low / 1e3:.1f} km")
        if step == dt / 2:
            (d1, a1, _), (d2, a2, _) = runs[name.replace(f"step {step:g}", f"step {dt:g}")], runs[name]
            print(f"  step check: di({dt:g} s) - di({step:g} s) = {d1 - d2:+.2e} deg ({(d1 - d2) / d2:+.1e} "
                  f"relative), da {(a1 - a2) * 1e3:+.1f} m")
    refs = {}
    for mode, rtol in (("full", 1e-10), ("full", 1e-12), ("averaged", 1e-10)):
        m = ss.Mission.leo_inclination(altitude_m=h0, a0=a0, days=days, mode=mode, rtol=rtol)
        t0 = time.perf_counter()
        sm = m.run().summary
        wall, sim = time.perf_counter() - t0, sm["final_t_s"] / 86400.0
        refs[mode, rtol] = di, da, per = math.degrees(sm["delta_i_rad"]), sm["delta_a_m"] / 1e3, wall / sim
        print(f"ss {mode} rtol {rtol:g}: {wall:.2f} s ({per:.4f} s a simulated day, {per * 365.25:.1f} s a year), "
              f"{sm['end']} at day {sim:.3f}, {sm['evaluations']} evaluations, {sm['switches']} switches: "
              f"di {di:.7f} deg, da {da:.4f} km")
    for name, (ndi, nda, per) in runs.items():
        print(f"{name} vs ss: " + "; ".join(
            f"{mode} {rtol:g}: di {ndi - di:+.2e} deg ({(ndi - di) / di:+.1e}), da {(nda - da) * 1e3:+.1f} m, "
            f"time {per / p:.2f}" for (mode, rtol), (di, da, p) in refs.items()))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("attitude", help="the constrained attitude, case by case, against ss")
    p.add_argument("--cases", type=int, default=1000)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--repeats", type=int, default=7, help="timings of each call (median)")
    p.add_argument("--dense", action="store_true", help="also re-solve every case on a dense grid")
    p.add_argument("--quiet", action="store_true", help="summary only")
    p = sub.add_parser("mission", help="paper 001's LEO mission, RK4 in numba, against ss.Mission")
    p.add_argument("--altitude-km", type=float, default=700.0)
    p.add_argument("--a0", type=float, default=0.2, help="mm/s^2")
    p.add_argument("--days", type=float, default=10.0)
    p.add_argument("--step-s", type=float, default=60.0)
    args = parser.parse_args()
    if numba is None:
        raise SystemExit("numba is needed for this comparison: pip install numba "
                         "(e.g. /tmp/nb-venv/bin/pip install numba numpy)")
    attitude(args) if args.command == "attitude" else mission(args)


if __name__ == "__main__":
    main()
