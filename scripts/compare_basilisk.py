"""solarsail against Basilisk's faceted solar-radiation-pressure model
(``Basilisk.simulation.facetSRPDynamicEffector``, bsk 2.12.1 from PyPI) on the same facets:
agreement of force and torque, then the cost of one evaluation in each.

Needs Basilisk, which solarsail does not depend on (its wheel pulls in matplotlib, pandas,
bokeh...), so use a separate environment:

    python3 -m venv /tmp/bsk-venv
    /tmp/bsk-venv/bin/pip install bsk numpy /path/to/solarsail-*.whl
    /tmp/bsk-venv/bin/python scripts/compare_basilisk.py [--directions 2000] [--repeat 15]
        [--threads 1] [--seed 1]

``--threads`` sets RAYON_NUM_THREADS for solarsail's batched calls (default 1: Basilisk's
effector is single-threaded). Prints the conventions it checks, a table of relative
differences and a table of times; it exits non-zero if a check that should agree to rounding
does not (1e-12 relative).

The sails
---------
Two triangle meshes in the body frame B, both offset from B by (0.4, -0.25, 1.5) m so the torque
about B is not small: the billowed circular sail of paper 000 eq 124, z = -a r^2/(2R) + aR/2,
R = 50 m, rim slope a = -0.1 (concave seen from the Sun), 30 rings x 96 sectors = 5664 facets;
and a flat disk of 50 m radius, 24 x 64 = 3008 facets. solarsail gets the mesh through
``SailTensors.from_mesh``; Basilisk gets one ``addFacet`` per triangle: its area, its unit
normal (the mesh winding's, which is solarsail's sun-facing n), and its centroid as the centre
of pressure (exact for a flat triangle under uniform pressure, which is what the tensors
integrate). The hub is at the inertial origin with a fixed attitude sigma_BN = (0.1, -0.2,
0.3); for each body-frame Sun direction s_B the Sun message holds r_SN_N = AU [BN]^T s_B, so
the effector's own rotation is exercised and the distance is 1 AU (Basilisk's AU,
149597870700 m, is solarsail's AU_M).

Conventions, checked by the script
----------------------------------
- Sun direction: Basilisk's s_hat points from B to the Sun; solarsail's r_hat from the Sun to
  the sail: r_hat = -s_hat.
- Pressure: Basilisk uses 1368 W/m^2 / c = 4.5632e-6 N/m^2 at 1 AU (hard-coded in
  facetSRPDynamicEffector.cpp; the script measures it from a 1 m^2 black facet facing the Sun);
  solarsail's default P_1AU_N_M2 is 4.56e-6 (McInnes), Basilisk's is 6.9e-4 larger. The comparison builds
  the solarsail sails with ``SolarPressure.point_source(1368/c)``; the default is shown once.
- Force per facet. Basilisk (module doc and source):
      F = -P A cos(t) [(1 - d) s_hat + 2 (r_d/3 + d cos(t)) n],   only if A cos(t) > 0,
  d the specular and r_d the diffuse coefficient. solarsail (paper 000 eqs 1-2, c = -n.r_hat):
      F = P A c [a3 r_hat - (2 rho s c + a2) n],  a3 = 1 - rho s,
      a2 = B_f (1 - s) rho + (1 - rho)(eps_f B_f - eps_b B_b)/(eps_f + eps_b).
  With r_hat = -s_hat these are the same expression when d = rho s and 2 r_d/3 = a2. Basilisk's
  diffuse term is Lambertian (B = 2/3) and it has no thermal-emission term, so physical
  coefficients (r_d = rho (1 - s)) reproduce solarsail exactly when B_f = 2/3 and
  eps_f B_f = eps_b B_b (the emission term zero). The main comparison uses rho = 0.9, s = 0.9,
  B_f = B_b = 2/3, eps_f = eps_b = 0.2 (d = 0.81, r_d = 0.09). With the paper's optics
  (rho = 0.9, s = 1, B_f = 0.8, B_b = 0.5, eps_f = 0.05, eps_b = 0.3; a2 = -0.0314, all of it
  emission) the physical map (d = 0.9, r_d = 0) misses the emission term: the script shows that
  difference, and that an effective r_d = 3 a2 / 2 (negative; Basilisk does not check its
  coefficients) removes it.
- Back side: Basilisk drops a facet with A cos(t) <= 0 (a facet is one-sided; a flat sail lit
  from behind gets exactly zero). solarsail's tensor route refuses such a direction
  (``ModelValidityError``) and its ``validity="facet_sum"`` route lights the back of the film
  with the front and back optics swapped. Giving Basilisk every facet twice, the second with
  the normal reversed and the back side's coefficients, reproduces that: the script checks it
  on Sun directions over the whole sphere.

What solarsail models that Basilisk's facet SRP does not: thermal re-emission and the
diffuse B of each side as physical inputs (Basilisk's force is linear in the same three
combinations, so any front-side optics maps onto an effective (d, r_d), emission included, as
the check shows; a negative r_d is the price); the lit back side of a film (above; emulated by
doubled facets); the finite solar disk (eq 3, ``SolarPressure.finite_disk``; not used here:
point source in both, and solarsail normalises the disk model to the same P at 1 AU, so it
would change nothing at this distance); curved surfaces from closed
forms or quadrature (Basilisk needs facets); and the tensor route itself. Neither models
self-shadowing; for these two sails nothing shadows while every facet is front-lit (along the
Sun's azimuth the bowl rises by at most its rim slope, 0.1, slower than the ray's cot of the
sun angle whenever every facet is lit). Basilisk has what solarsail has not: articulated facets
and an eclipse factor (``sunEclipseInMsg``). The formula and constants were read in
src/simulation/dynamics/facetSRPDynamicEffector/facetSRPDynamicEffector.{cpp,rst} of
AVSLab/basilisk as stored at its development head (the stored copy has no v2.12.1 tag to
check out); the installed 2.12.1 reproduces them to rounding, which is what is checked.

What is timed
-------------
Basilisk, per Sun direction: writing the Sun message from a prepared list, the effector's
``computeForceTorque`` called directly from Python through SWIG on the initialized simulation
(it reads the message, turns the hub MRP into [BN], forms s_hat and P, and loops over the facets
in C++), and reading ``forceExternal_B`` and ``torqueExternalPntB_B`` back. Also
``computeForceTorque`` alone (Sun fixed, every facet lit), the same with a 1-facet effector (the
fixed cost of a call), and one RK4 step of the minimal simulation (hub + effector, Sun fixed
46 deg off the sail's axis, every facet lit) with the 5664- or 3008-facet effector, a 1-facet
one and none, giving the effector's cost inside the integrator as (step - step without) /
(calls a step), the calls a step measured as (step - 1-facet step) / (call - 1-facet call):
about 4 (Spacecraft::equationsOfMotion calls each dynamic effector once, RK4 evaluates it 4
times). solarsail: ``Sail.force_and_moment`` on the (N, 3) array in one call (the ratio
column's base), the same call ten times back to back (rayon's worker thread, woken once, stays
busy; a lone batch after other work pays its wake-up), one call per direction from a Python
loop, and, for what a facet loop costs in solarsail's own Rust, the batch with the Sun behind
the sail under ``validity="facet_sum"`` (every facet back-lit, so every facet is summed, force
and moment). Each row runs ``--repeat`` times, the runs of all rows interleaved so that they
share the machine's quiet and busy spells; the best and the median are printed.

Measured
--------
2026-12-21, 14:57 and 14:58 UTC, two runs of the defaults (2000 directions, 15 runs a row,
RAYON_NUM_THREADS=1), bsk 2.12.1, numpy 2.4.6, Python 3.11, on a 2-core machine shared with
other jobs (load average 2.2-2.5 during the runs: another engineer's build on the other core).

Agreement (identical in both runs; seed 1): with matched optics and P = 1368/c, force within
1.4e-14 (billowed) and 4.3e-14 (flat) of solarsail's, relative, over 2000 directions up to
80 deg; torque about B within 2.0e-14 and 1.9e-13 (medians 8e-15 force, 1.5e-15 / 5.8e-15
torque). Against the paper's optics: 2.9e-2 median, up to 9.2e-2 (billowed) / 1.0e-1 (flat)
force difference with the physical map r_d = rho(1 - s) = 0, which is exactly the emission term
Basilisk lacks (a2 = -0.0314); 1.6e-14 / 4.0e-14 with r_d = 3 a2 / 2 = -0.0471. Over the whole
sphere (1067 and 1027 of 2000 directions light facets from behind), a two-sided Basilisk film
against ``validity="facet_sum"``: 1.5e-14 / 1.6e-12 relative (the 1.6e-12 at 89.99 deg, where
|F| -> 0; 9.0e-14 of P A); the one-sided effector returns exactly zero where every facet is
back-lit, where solarsail's back side gives up to 0.069 N. solarsail's default P (4.56e-6)
against Basilisk's: 6.9e-4 everywhere, as the constants say.

Time per direction, best of 15 (the two runs):

| | billowed, 5664 facets | flat, 3008 facets |
|---|---|---|
| Basilisk: write Sun msg + computeForceTorque + read F, T | 43.6, 46.8 us | 26.4, 26.3 us |
| Basilisk: computeForceTorque alone | 33.2, 34.8 us | 17.9, 18.2 us |
| Basilisk: computeForceTorque, 1 facet (fixed cost) | 0.60, 0.61 us | 0.61, 0.60 us |
| Basilisk: inside an RK4 step (4.10, 3.96 calls a step) | 32.8, 34.3 us | 17.5, 17.7 us |
| Basilisk: its facet loop, per facet | 5.8, 6.0 ns | 5.8, 5.9 ns |
| solarsail: force_and_moment, batch of 2000 | 0.092, 0.098 us | 0.084, 0.083 us |
| solarsail: the batch 10 times back to back | 0.060, 0.062 us | 0.057, 0.057 us |
| solarsail: one direction a call | 0.98, 1.01 us | 0.97, 1.01 us |
| solarsail: facet_sum route, every facet summed | 63.0, 64.1 us | 33.2, 32.6 us |

Ratios to solarsail's batch: Basilisk's computeForceTorque alone 361x and 356x (billowed),
215x and 220x (flat); with the message write and the read-back 474x and 479x, 316x and 317x;
against solarsail called once per direction from Python, computeForceTorque alone is 34x
(billowed) and 18x (flat) slower. The gap grows with the facet count (Basilisk's cost is
0.6 us + 5.9 ns a facet; solarsail's does not depend on it). The speed is the tensors', not
the language's: solarsail's own Rust facet sum costs 11 ns a facet (it first counts the
back-lit facets, then picks each facet's lit side and its optics), about twice Basilisk's C++
loop.

Not measured: solarsail on two threads (``--threads 2``; the second core was busy), and any
Basilisk configuration other than the ones above.
"""

from __future__ import annotations

import argparse
import datetime
import os
import sys
import time

_parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
_parser.add_argument("--directions", type=int, default=2000, help="Sun directions per check and per timing")
_parser.add_argument("--repeat", type=int, default=15, help="timing runs; the best is kept")
_parser.add_argument("--threads", type=int, default=1, help="RAYON_NUM_THREADS for solarsail's batched calls")
_parser.add_argument("--seed", type=int, default=1)

if __name__ == "__main__":
    ARGS = _parser.parse_args()
    # rayon reads it when its pool is first built, so before solarsail is used
    os.environ["RAYON_NUM_THREADS"] = str(ARGS.threads)

import numpy as np

import solarsail as ss

try:
    from Basilisk import __version__ as BSK_VERSION
    from Basilisk.architecture import messaging
    from Basilisk.simulation import facetSRPDynamicEffector, spacecraft
    from Basilisk.utilities import RigidBodyKinematics as rbk
    from Basilisk.utilities import SimulationBaseClass, macros
except ImportError as e:  # pragma: no cover - the message is the point
    raise SystemExit("Basilisk is needed: pip install bsk (in a separate venv, see the docstring)") from e

C_LIGHT = 299792458.0
BSK_P_1AU = 1368.0 / C_LIGHT  # facetSRPDynamicEffector.cpp: solarRadFlux / speedLight
BSK_AU_M = 149597870700.0  # facetSRPDynamicEffector.cpp: AstU
SIGMA_BN = (0.1, -0.2, 0.3)  # the hub's fixed attitude (MRP)
OFFSET = np.array([0.4, -0.25, 1.5])  # the sail's rim centre in B, m
AGREE = 1e-12  # relative; what "agrees to rounding" means here


# ----------------------------------------------------------------------------------------------
# meshes and facets


def polar_mesh(radius: float, alpha_max: float, rings: int, sectors: int):
    """z = -a r^2/(2R) + aR/2 over r <= R (paper 000 eq 124; a = 0 is a flat disk), triangles
    wound counter-clockwise seen from +z, so the mesh normal is the sun-facing one at zero sun
    angle. Returns (vertices (V, 3), triangles (T, 3)); T = sectors (2 rings - 1)."""
    z = lambda r: -alpha_max * r * r / (2 * radius) + alpha_max * radius / 2
    verts = [(0.0, 0.0, z(0.0))]
    for i in range(1, rings + 1):
        r = radius * i / rings
        for j in range(sectors):
            th = 2 * np.pi * j / sectors
            verts.append((r * np.cos(th), r * np.sin(th), z(r)))
    v = np.array(verts) + OFFSET
    at = lambda i, j: 1 + (i - 1) * sectors + j % sectors
    tris = [(0, at(1, j), at(1, j + 1)) for j in range(sectors)]
    for i in range(1, rings):
        for j in range(sectors):
            a, b, c, d = at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)
            tris += [(a, b, c), (a, c, d)]
    return v, np.array(tris)


def facets(v, f):
    """Unit normals (the winding's), areas and centroids of the triangles."""
    tri = v[f]
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    twice = np.linalg.norm(cross, axis=1)
    return cross / twice[:, None], 0.5 * twice, tri.mean(axis=1)


def basilisk_coefficients(opt) -> tuple[float, float]:
    """(diffuse r_d, specular d) for Basilisk that give solarsail's force for ``opt``:
    d = rho s, r_d = 3 a2 / 2 (= rho (1 - s) when B_f = 2/3 and the emission term is zero)."""
    return 1.5 * opt.a2, opt.rho * opt.s


# ----------------------------------------------------------------------------------------------
# Basilisk


class BasiliskSail:
    """A minimal Basilisk simulation: one spacecraft hub at the inertial origin (attitude
    SIGMA_BN, at rest), a facetSRPDynamicEffector with the given facets
    attached to it, and a stand-alone Sun message. Every object the simulation points into is
    kept on ``self`` (Basilisk messages must outlive their subscribers)."""

    def __init__(self, normals, areas, centroids, diffuse, specular, effector=True):
        self.sim = SimulationBaseClass.SimBaseClass()
        self.dt_ns = macros.sec2nano(1.0)
        self.proc = self.sim.CreateNewProcess("proc")
        self.proc.addTask(self.sim.CreateNewTask("task", self.dt_ns))
        self.sc = spacecraft.Spacecraft()
        self.sc.ModelTag = "sail"
        # heavy enough that the SRP torque leaves the attitude (and so the lit facets) unchanged
        # over a timing run
        self.sc.hub.mHub = 1e6
        self.sc.hub.IHubPntBc_B = (np.eye(3) * 1e15).tolist()
        self.sc.hub.r_CN_NInit = [0.0, 0.0, 0.0]
        self.sc.hub.v_CN_NInit = [0.0, 0.0, 0.0]
        self.sc.hub.sigma_BNInit = list(SIGMA_BN)
        self.sc.hub.omega_BN_BInit = [0.0, 0.0, 0.0]
        self.sim.AddModelToTask("task", self.sc)
        self.payload = messaging.SpicePlanetStateMsgPayload()
        self.payload.PositionVector = [0.0, 0.0, BSK_AU_M]
        self.sun_msg = messaging.SpicePlanetStateMsg().write(self.payload)
        self.dcm_BN = np.array(rbk.MRP2C(list(SIGMA_BN)))
        self.srp = None
        if effector:
            srp = facetSRPDynamicEffector.FacetSRPDynamicEffector()
            srp.ModelTag = "facetSRP"
            srp.setNumFacets(len(areas))
            srp.setNumArticulatedFacets(0)
            eye = np.eye(3).tolist()
            diffuse = np.broadcast_to(diffuse, areas.shape)
            specular = np.broadcast_to(specular, areas.shape)
            for n, a, c, rd, d in zip(normals, areas, centroids, diffuse, specular):
                # static facet: F0 = B, the articulation axis unused
                srp.addFacet(float(a), eye, n.tolist(), [1.0, 0.0, 0.0], c.tolist(), float(rd), float(d))
            srp.sunInMsg.subscribeTo(self.sun_msg)
            self.sc.addDynamicEffector(srp)
            self.sim.AddModelToTask("task", srp)
            self.srp = srp
        self.sim.InitializeSimulation()
        self.steps = 0

    def sun_positions(self, s_hat_b):
        """The Sun message's inertial positions (lists) that put the Sun along ``s_hat_b`` (B
        frame, (N, 3)) at 1 AU from the hub: r_SN_N = AU [BN]^T s_B."""
        s = s_hat_b / np.linalg.norm(s_hat_b, axis=1)[:, None]
        return (BSK_AU_M * s @ self.dcm_BN).tolist()

    def evaluate(self, positions):
        """Force and torque about B (B frame) for each Sun position: (N, 3), (N, 3)."""
        f = np.empty((len(positions), 3))
        m = np.empty((len(positions), 3))
        payload, msg, srp = self.payload, self.sun_msg, self.srp
        for k, pos in enumerate(positions):
            payload.PositionVector = pos
            msg.write(payload)
            srp.computeForceTorque(0.0, 0.0)
            f[k] = np.ravel(srp.forceExternal_B)
            m[k] = np.ravel(srp.torqueExternalPntB_B)
        return f, m

    def step(self, n):
        """n more integration steps (RK4, 1 s) of the simulation."""
        self.steps += n
        self.sim.ConfigureStopTime(self.steps * self.dt_ns)
        self.sim.ExecuteSimulation()


# ----------------------------------------------------------------------------------------------
# checks


def rel(a, b):
    """|a - b| / |b| row by row."""
    return np.linalg.norm(a - b, axis=1) / np.linalg.norm(b, axis=1)


def directions(rng, n, max_sun_angle=None):
    """n Sun-to-sail directions r_hat: uniform over the sphere, or over the cap of sun angle
    <= max_sun_angle around -z (where the Sun is on +z)."""
    lo = -1.0 if max_sun_angle is None else np.cos(max_sun_angle)
    alpha = np.arccos(rng.uniform(lo, 1.0, n))
    return ss.sun_direction(alpha, rng.uniform(0.0, 2 * np.pi, n))


FAILED: list[str] = []


def report(label, fb, mb, fs, ms, scale_f, scale_m, expect_agree=True):
    """Relative differences of Basilisk's (fb, mb) from solarsail's (fs, ms): to |F| and |T|
    direction by direction (median, max), and the largest to the sail's scales (P A and P A l,
    l the largest moment arm), which is what the pass/fail uses: near grazing incidence |F| -> 0
    and the first measure grows as 1/cos of the sun angle."""
    df, dm = rel(fb, fs), rel(mb, ms)
    sf = np.linalg.norm(fb - fs, axis=1).max() / scale_f
    sm = np.linalg.norm(mb - ms, axis=1).max() / scale_m
    flag = ""
    if expect_agree and max(sf, sm) > AGREE:
        FAILED.append(label)
        flag = "  <-- FAILS"
    print(f"  {label:<66} {np.median(df):8.1e} {df.max():8.1e} {sf:8.1e} | {np.median(dm):8.1e} {dm.max():8.1e} "
          f"{sm:8.1e}{flag}")


def main(args) -> int:
    rng = np.random.default_rng(args.seed)
    n_dir = args.directions
    print(f"solarsail {ss.__version__}, Basilisk {BSK_VERSION}, numpy {np.__version__}; "
          f"{datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC; RAYON_NUM_THREADS={args.threads}; "
          f"{os.cpu_count()} cores")
    point = ss.SolarPressure.point_source(BSK_P_1AU)
    matched = ss.Optics(rho=0.9, s=0.9, b_front=2 / 3, b_back=2 / 3, eps_front=0.2, eps_back=0.2)
    paper = ss.Optics(rho=0.9, s=1.0, b_front=0.8, b_back=0.5, eps_front=0.05, eps_back=0.3)

    # --- conventions from runs -----------------------------------------------------------------
    one = BasiliskSail(np.array([[0.0, 0.0, 1.0]]), np.array([1.0]), np.zeros((1, 3)), 0.0, 0.0)
    s_up = np.array([[0.0, 0.0, 1.0]])
    f_black, _ = one.evaluate(one.sun_positions(s_up))
    f_back, _ = one.evaluate(one.sun_positions(-s_up))
    print("\nConventions")
    print(f"  Basilisk P(1 AU) from a 1 m^2 black facet facing the Sun: {-f_black[0, 2]:.10e} N/m^2 "
          f"(1368/c = {BSK_P_1AU:.10e}; solarsail default {ss.P_1AU_N_M2:.3e}, "
          f"ratio - 1 = {BSK_P_1AU / ss.P_1AU_N_M2 - 1:.2e})")
    black = ss.Sail(ss.SailTensors.flat_plate(1.0), ss.Optics(0.0, 0.0, 2 / 3, 2 / 3, 0.2, 0.2), point)
    f_ss_black = black.force([0.0, 0.0, -1.0], ss.AU_M)
    print(f"  its force points away from the Sun (s_hat = +z): F_z = {f_black[0, 2]:+.10e} N; solarsail's black "
          f"plate (rho = 0, a2 = 0) for r_hat = -s_hat = -z: F_z = {f_ss_black[2]:+.10e} N")
    print(f"  the same facet with the Sun behind it: Basilisk F = {f_back[0].tolist()} (one-sided facet)")
    if (abs(-f_black[0, 2] / BSK_P_1AU - 1) > AGREE or np.any(f_back != 0)
            or rel(f_black, f_ss_black[None])[0] > AGREE):
        FAILED.append("conventions")

    sails = {
        "billowed": polar_mesh(50.0, -0.1, 30, 96),
        "flat": polar_mesh(50.0, 0.0, 24, 64),
    }
    built = {}
    print(f"\nAgreement over {n_dir} Sun directions: |F_bsk - F_ss| / |F_ss| (median, max) and max |F_bsk - F_ss| "
          "/ (P A); the same for the torque about B (the scale P A l)")
    print(f"  {'':<66} {'force':^26} | {'torque':^26}")
    for name, (v, f) in sails.items():
        t = ss.SailTensors.from_mesh(v, f)
        assert np.allclose(t.reference_point, 0.0)
        n, a, c = facets(v, f)
        print(f" {name} sail: {len(f)} facets, area {t.area_m2:.2f} m^2 (pi R^2 = {np.pi * 2500:.2f})")
        front = directions(rng, n_dir, np.radians(80.0))
        assert np.all(t.is_lit(front))
        anywhere = directions(rng, n_dir)
        sail = ss.Sail(t, matched, point)
        rd, d = basilisk_coefficients(matched)
        bsk = BasiliskSail(n, a, c, rd, d)
        built[name] = (t, n, a, c, sail, bsk, front)
        sf = BSK_P_1AU * t.area_m2
        sm = sf * np.linalg.norm(c, axis=1).max()

        f_b, m_b = bsk.evaluate(bsk.sun_positions(-front))
        f_s, m_s = sail.force_and_moment(front, ss.AU_M)
        report(f"matched optics (d = {d:.2f}, r_d = {rd:.2f}), sun angle <= 80 deg", f_b, m_b, f_s, m_s, sf, sm)
        f_d, m_d = ss.Sail(t, matched).force_and_moment(front, ss.AU_M)
        report("  the same, solarsail's default P (4.56e-6)", f_b, m_b, f_d, m_d, sf, sm, expect_agree=False)

        psail = ss.Sail(t, paper, point)
        f_p, m_p = psail.force_and_moment(front, ss.AU_M)
        bsk_phys = BasiliskSail(n, a, c, paper.rho * (1 - paper.s), paper.rho * paper.s)
        f_b, m_b = bsk_phys.evaluate(bsk_phys.sun_positions(-front))
        report("paper optics, Basilisk d = rho s, r_d = rho(1-s) = 0 (no emission)", f_b, m_b, f_p, m_p, sf, sm,
               expect_agree=False)
        rd_p, d_p = basilisk_coefficients(paper)
        bsk_eff = BasiliskSail(n, a, c, rd_p, d_p)
        f_b, m_b = bsk_eff.evaluate(bsk_eff.sun_positions(-front))
        report(f"paper optics, Basilisk r_d = 3 a2/2 = {rd_p:.4f} (emission folded in)", f_b, m_b, f_p, m_p, sf, sm)

        # the whole sphere: solarsail's facet-sum route against a two-sided Basilisk film
        back_lit = t.back_lit_count(anywhere)
        rd_back, _ = basilisk_coefficients(paper.flipped())  # rho s is the same on both sides
        two = BasiliskSail(np.vstack([n, -n]), np.concatenate([a, a]), np.vstack([c, c]),
                           np.concatenate([np.full(len(a), rd_p), np.full(len(a), rd_back)]), d_p)
        f_b, m_b = two.evaluate(two.sun_positions(-anywhere))
        f_s, m_s = psail.force_and_moment(anywhere, ss.AU_M, validity="facet_sum")
        report("paper optics, whole sphere, two-sided Basilisk vs facet_sum", f_b, m_b, f_s, m_s, sf, sm)
        print(f"  {'':<4}({np.count_nonzero(back_lit)} of those directions light some facets from behind, "
              f"{np.count_nonzero(back_lit == len(f))} all of them)")
        f_1, _ = bsk_eff.evaluate(bsk_eff.sun_positions(-anywhere))
        all_back = back_lit == len(f)
        print(f"  {'':<4}one-sided Basilisk on the same sphere: zero force for the {np.count_nonzero(all_back)} "
              f"directions with every facet back-lit (max |F| there {np.abs(f_1[all_back]).max(initial=0):.1e} N; "
              f"solarsail's back side gives up to {np.linalg.norm(f_s[all_back], axis=1).max(initial=0):.2e} N)")
        del bsk_phys, bsk_eff, two

    # --- timing --------------------------------------------------------------------------------
    print(f"\nTiming ({n_dir} Sun directions; per direction, best and median of {args.repeat} runs, the runs of "
          "all rows interleaved)")
    print(f"  {'':<74} {'best':>11} {'median':>11} {'best / solarsail batch':>23}")
    for name, (t, n, a, c, sail, bsk, front) in built.items():
        positions = bsk.sun_positions(-front)
        one_facet = BasiliskSail(n[:1], a[:1], c[:1], 0.09, 0.81)
        with_eff = BasiliskSail(n, a, c, 0.09, 0.81)
        with_one = BasiliskSail(n[:1], a[:1], c[:1], 0.09, 0.81)
        without = BasiliskSail(n, a, c, 0.09, 0.81, effector=False)
        steps = max(n_dir // 4, 1)
        behind = -front  # every facet back-lit: validity="facet_sum" sums all of them
        assert np.all(t.back_lit_count(behind) == len(a))

        def compute_only(b):
            b.payload.PositionVector = positions[0]
            b.sun_msg.write(b.payload)
            srp = b.srp
            for _ in range(n_dir):
                srp.computeForceTorque(0.0, 0.0)

        def loop():
            fm = sail.force_and_moment
            for r in front:
                fm(r, ss.AU_M)

        def batch10():
            for _ in range(10):
                sail.force_and_moment(front, ss.AU_M)

        # (key, label, function, evaluations it makes)
        jobs = [
            ("full", "Basilisk: write Sun msg + computeForceTorque + read F, T",
             lambda: bsk.evaluate(positions), n_dir),
            ("cft", "Basilisk: computeForceTorque alone (Sun fixed)", lambda: compute_only(bsk), n_dir),
            ("cft1", "Basilisk: computeForceTorque alone, 1-facet effector (fixed cost)",
             lambda: compute_only(one_facet), n_dir),
            ("step", "Basilisk: one RK4 step of the hub with the effector, per step",
             lambda: with_eff.step(steps), steps),
            ("step1", "Basilisk: the same step, 1-facet effector", lambda: with_one.step(steps), steps),
            ("step0", "Basilisk: the same step without the effector", lambda: without.step(steps), steps),
            ("batch", "solarsail: Sail.force_and_moment, (N, 3) batch",
             lambda: sail.force_and_moment(front, ss.AU_M), n_dir),
            ("batch10", "solarsail: the same batch, 10 calls back to back", batch10, 10 * n_dir),
            ("loop", "solarsail: Sail.force_and_moment, one direction a call", loop, n_dir),
            ("facet", "solarsail: facet_sum route, the Sun behind (every facet summed), batch",
             lambda: sail.force_and_moment(behind, ss.AU_M, validity="facet_sum"), n_dir),
        ]
        samples = {key: [] for key, *_ in jobs}
        for _ in range(args.repeat):
            for key, _label, fn, count in jobs:
                t0 = time.perf_counter()
                fn()
                samples[key].append((time.perf_counter() - t0) / count)
        b = {key: min(v) for key, v in samples.items()}
        med = {key: float(np.median(v)) for key, v in samples.items()}
        # effector calls a step: the facet loop's share of a step over its share of one call
        calls = (b["step"] - b["step1"]) / (b["cft"] - b["cft1"])
        print(f" {name} sail, {len(a)} facets")
        for key, label, _fn, _count in jobs:
            print(f"  {label:<74} {b[key] * 1e6:8.3f} us {med[key] * 1e6:8.3f} us {b[key] / b['batch']:22.0f}x")
        derived = [
            (f"Basilisk: (step - step without) / calls a step (measured {calls:.2f})",
             (b["step"] - b["step0"]) / calls, None),
            ("Basilisk facet loop alone, (all facets - 1 facet) / (facets - 1), per facet",
             (b["cft"] - b["cft1"]) / (len(a) - 1), "ns"),
        ]
        for label, sec, unit in derived:
            if unit == "ns":
                print(f"  {label:<74} {sec * 1e9:8.3f} ns")
            else:
                print(f"  {label:<74} {sec * 1e6:8.3f} us {'':>11} {sec / b['batch']:22.0f}x")
        del one_facet, with_eff, with_one, without

    if FAILED:
        print("\nFAILED to agree to", AGREE, ":", ", ".join(FAILED))
        return 1
    print(f"\nall the checks expected to agree do, to {AGREE:g} relative")
    return 0


if __name__ == "__main__":
    sys.exit(main(ARGS))
