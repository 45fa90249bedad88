"""The constrained attitude of a tensor sail (paper 000's sail under paper 001's law) from
Python: ``optimal_attitude_tensor`` against the flat-plate solver for a flat tensor sail, its
acceleration against the public SRP and aerodynamic routes, local optimality against
perturbed attitudes, three against two degrees of freedom, infeasibility and bad input."""

import re

import numpy as np
import pytest

import solarsail as ss

ETA = 0.85
AREA, MASS = 100.0, 2.0


def orbit(alt):
    r = ss.R_EARTH_M + alt
    return r, float(np.sqrt(ss.MU_EARTH / r)), ss.ExponentialAtmosphere().density(alt)


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def flat_sail():
    return ss.Sail(ss.SailTensors.flat_plate(AREA), ss.Optics.ideal(),
                   ss.SolarPressure.point_source(ETA * ss.P_1AU_N_M2))


def billowed_sail():
    return ss.Sail(ss.SailTensors.circular_billowed(6.0, -0.1),
                   ss.Optics(0.88, 0.94, 0.79, 0.67, 0.05, 0.55))


def rotation(w):
    """exp([w]x) (Rodrigues)."""
    th = np.linalg.norm(w)
    if th == 0:
        return np.eye(3)
    k = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]]) / th
    return np.eye(3) + np.sin(th) * k + (1 - np.cos(th)) * k @ k


def accel(sail, mass, rot, s, rho, v):
    """R (F_srp + F_aero) / m in t,n,h from the public routes, validity "error": None where the
    model does not hold (a facet unlit, or the flow on both sides)."""
    tensors = sail.parts[0][0]
    try:
        f_srp = sail.force(rot.T @ (-s), ss.AU_M)
        f_aero, _ = ss.aero_force_moment(tensors, rot.T @ np.array([v, 0.0, 0.0]), rho)
    except ss.ModelValidityError:
        return None
    return rot @ (f_srp + f_aero) / mass


CASES = [  # (sun, altitude, cos theta, constraint)
    (unit([-0.5, 0.6, 0.6]), 700e3, 0.7, "sma_nondecreasing"),
    (unit([0.3, -0.8, 0.5]), 500e3, -0.4, "none"),
    (unit([-0.2, 0.3, -0.9]), 900e3, 0.9, "sma_nondecreasing"),
    (unit([0.7, 0.7, 0.1]), 600e3, 0.3, "none"),
]


@pytest.mark.parametrize("s,alt,ct,cons", CASES)
def test_the_flat_tensor_sail_has_the_plate_optimum(s, alt, ct, cons):
    r, v, rho = orbit(alt)
    plate = ss.FlatPlate(2 * ETA * ss.P_1AU_N_M2 * AREA / MASS, AREA / MASS)
    kw = dict(density=rho, speed=v, radius=r, cos_theta=ct, constraint=cons)
    theirs = ss.optimal_attitude(plate, s, **kw)
    ours = ss.optimal_attitude_tensor(flat_sail(), MASS, s, **kw)
    assert ours.status == "optimal" and not ours.fallback
    # the unit of the tolerances: about the acceleration scale (2P + ρv²(σ_t + ε1 + ε2))A/m, and
    # r/h times it for di/dt = (r cos θ / h) a_h
    scale = (2 * ETA * ss.P_1AU_N_M2 + rho * v * v * 1.8) * AREA / MASS
    u = r / np.sqrt(ss.MU_EARTH * r) * scale
    assert abs(ours.objective - theirs.objective) <= 1e-9 * u
    # the acceleration is the plate's at the returned axis
    a = plate.acceleration(ours.axis_tnh, s, rho, v)
    assert np.allclose(a, ours.a_tnh, rtol=0, atol=1e-12 * scale)


@pytest.mark.parametrize("s,alt,ct,cons", CASES)
def test_the_billowed_sail_is_a_constrained_local_optimum(s, alt, ct, cons):
    sail = billowed_sail()
    r, v, rho = orbit(alt)
    res = ss.optimal_attitude_tensor(sail, 1.5, s, density=rho, speed=v, radius=r, cos_theta=ct,
                                     constraint=cons)
    if res.fallback:
        assert res.status == "infeasible"
        return
    assert res.status == "optimal" and res.max_violation <= 1e-10 and res.kkt_residual <= 1e-6
    rot = res.rotation
    assert np.allclose(rot.T @ rot, np.eye(3), atol=1e-12) and np.linalg.det(rot) > 0
    assert np.allclose(rot[:, 2], res.axis_tnh, atol=1e-15)
    if res.regime == "band":
        pytest.skip("the flow meets both sides: no public one-sided route to compare with")
    a = accel(sail, 1.5, rot, s, rho, v)
    assert a is not None
    scale = np.linalg.norm(a)
    assert np.allclose(a, res.a_tnh, rtol=0, atol=1e-12 * scale)
    # inclination's rate (eq 15) and the constraint da/dt ≥ 0 (eq 18: a_t ≥ 0)
    rate = r * ct / np.sqrt(ss.MU_EARTH * r)
    assert res.objective == pytest.approx(rate * res.a_tnh[2], rel=1e-12)
    if cons == "sma_nondecreasing":
        assert res.a_tnh[0] >= -1e-10 * scale
    # no feasible attitude 1e-3 rad away does better (the sail is axisymmetric: any rotation)
    rng = np.random.default_rng(7)
    for _ in range(24):
        w = rng.normal(size=3)
        other = accel(sail, 1.5, rotation(1e-3 * w / np.linalg.norm(w)) @ rot, s, rho, v)
        if other is None or (cons == "sma_nondecreasing" and other[0] < 0):
            continue
        assert rate * other[2] <= res.objective + 1e-12 * abs(rate) * scale


@pytest.mark.parametrize("s,alt,ct,cons", CASES[:2])
def test_three_dof_agrees_with_two_dof(s, alt, ct, cons):
    r, v, rho = orbit(alt)
    kw = dict(density=rho, speed=v, radius=r, cos_theta=ct, constraint=cons)
    two = ss.optimal_attitude_tensor(billowed_sail(), 1.5, s, dof="axis", **kw)
    three = ss.optimal_attitude_tensor(billowed_sail(), 1.5, s, dof="full", **kw)
    assert two.fallback == three.fallback
    unit_rate = abs(r * ct / np.sqrt(ss.MU_EARTH * r)) * np.linalg.norm(two.a_tnh)
    assert abs(three.objective - two.objective) <= 1e-7 * unit_rate


def test_infeasible_returns_the_flagged_no_drag_solution():
    # the Sun ahead at 300 km: the lit sail's drag and SRP both lower a
    r, v, rho = orbit(300e3)
    s = unit([0.9, 0.3, 0.3])
    res = ss.optimal_attitude_tensor(billowed_sail(), 1.5, s, density=rho, speed=v, radius=r,
                                     cos_theta=0.5)
    assert res.fallback and res.status == "infeasible"
    assert abs(res.axis_tnh[0]) < 1e-12  # the plate's NDS: edge-on to the flow
    assert np.isfinite(res.a_tnh).all() and np.isfinite(res.objective)
    assert res.max_violation > 0


def test_result_record():
    r, v, rho = orbit(700e3)
    res = ss.optimal_attitude_tensor(billowed_sail(), 1.5, CASES[0][0], density=rho, speed=v,
                                     radius=r, cos_theta=0.7)
    assert isinstance(res, ss.TensorAttitudeResult)
    assert set(res.keys()) == {"rotation", "axis_tnh", "a_tnh", "objective", "status", "fallback",
                               "regime", "iterations", "kkt_residual", "max_violation"}
    assert res.rotation.shape == (3, 3) and res.regime in ("front", "back", "band")
    assert isinstance(res.iterations, int) and res.iterations > 0


@pytest.mark.parametrize("change,name", [
    (dict(mass_kg=float("nan")), "mass_kg"),
    (dict(mass_kg=-1.0), "mass_kg"),
    (dict(sun_tnh=[0.0, 1.0, 1.0]), "sun_tnh"),
    (dict(sun_tnh=[0.0, float("nan"), 1.0]), "sun_tnh"),
    (dict(density=-1.0), "density"),
    (dict(speed=float("inf")), "speed"),
    (dict(radius=-7e6), "radius"),
    (dict(cos_theta=1.5), "cos_theta"),
    (dict(objective="inclinaton"), "objective"),
    (dict(constraint="sma"), "constraint"),
    (dict(dof="three"), "dof"),
    (dict(sigma_n=2.0), "sigma_n"),
    (dict(sail=ss.FlatPlate(2e-4, 25.0)), "sail"),
    (dict(sail=ss.Sail(ss.SailTensors.from_facets([[0, 0, 1.0], [0, 0, -1.0]], [1.0, 1.0],
                                                  [[0, 0, 0.0], [1.0, 0, 0]]), ss.Optics.ideal())),
     "sail"),
])
def test_bad_input_names_the_argument(change, name):
    r, v, rho = orbit(700e3)
    args = dict(sail=billowed_sail(), mass_kg=1.5, sun_tnh=CASES[0][0], density=rho, speed=v,
                radius=r, cos_theta=0.7)
    args.update(change)
    pos = [args.pop("sail"), args.pop("mass_kg"), args.pop("sun_tnh")]
    with pytest.raises(ss.InvalidInputError, match=f"`{name}`"):
        ss.optimal_attitude_tensor(*pos, **args)


def coarse_sail():
    # a coarse quadrature: the batch tests solve several rows
    return ss.Sail(ss.SailTensors.circular_billowed_quadrature(6.0, -0.1, 4, 16),
                   ss.Optics(0.88, 0.94, 0.79, 0.67, 0.05, 0.55))


def test_the_batch_gives_each_row_the_single_call_result():
    sail = coarse_sail()
    suns = np.array([c[0] for c in CASES])
    alts = np.array([c[1] for c in CASES])
    cts = np.array([c[2] for c in CASES])
    r = ss.R_EARTH_M + alts
    v = np.sqrt(ss.MU_EARTH / r)
    rho = ss.ExponentialAtmosphere().density(alts)
    batch = ss.optimal_attitudes_tensor(sail, 1.5, suns, density=rho, speed=v, radius=r,
                                        cos_theta=cts)
    assert isinstance(batch, ss.TensorAttitudeBatchResult)
    assert batch.rotation.shape == (4, 3, 3) and batch.axis_tnh.shape == (4, 3)
    assert batch.objective.shape == (4,) and batch.status.shape == (4,)
    for i in range(4):
        one = ss.optimal_attitude_tensor(sail, 1.5, suns[i], density=rho[i], speed=v[i],
                                         radius=r[i], cos_theta=cts[i])
        assert np.array_equal(batch.rotation[i], one.rotation)
        assert np.array_equal(batch.a_tnh[i], one.a_tnh)
        assert batch.objective[i] == one.objective
        assert batch.status[i] == one.status and batch.regime[i] == one.regime
        assert bool(batch.fallback[i]) == one.fallback and batch.iterations[i] == one.iterations


def test_a_trajectory_is_never_worse_than_the_independent_rows():
    # six rows of one 700 km revolution, the Sun fixed inertially
    n = 6
    th = 2 * np.pi * np.arange(n) / n
    a, b = 2.0 - th, 0.4
    suns = np.stack([np.cos(a) * np.cos(b), np.sin(a) * np.cos(b), np.full(n, np.sin(b))], axis=1)
    r, v, rho = orbit(700e3)
    kw = dict(density=rho, speed=v, radius=r, cos_theta=np.cos(th))
    sail = coarse_sail()
    cold = ss.optimal_attitudes_tensor(sail, 1.5, suns, **kw)
    traj = ss.optimal_attitudes_tensor(sail, 1.5, suns, trajectory=True, **kw)
    scale = (2 * ss.P_1AU_N_M2 + rho * v * v * 1.8) * np.pi * 36.0 / 1.5 * r / np.sqrt(ss.MU_EARTH * r)
    assert np.all(traj.objective >= cold.objective - 1e-9 * scale)
    ok = ~traj.fallback
    assert np.all(traj.max_violation[ok] <= 1e-10)


@pytest.mark.parametrize("change,name", [
    (dict(sun_tnh=[0.0, 0.0, 1.0]), "sun_tnh"),
    (dict(sun_tnh=[[0.0, 0.0, 1.0], [0.0, float("nan"), 1.0]]), "sun_tnh[1]"),
    (dict(density=[1e-13, -1.0]), "density[1]"),
    (dict(density=-1.0), "density"),
    (dict(cos_theta=[0.5, 0.5, 0.5]), "cos_theta"),
    (dict(mass_kg=0.0), "mass_kg"),
    (dict(dof="three"), "dof"),
    (dict(sail=ss.FlatPlate(2e-4, 25.0)), "sail"),
])
def test_batch_bad_input_names_the_argument(change, name):
    r, v, rho = orbit(700e3)
    args = dict(sail=coarse_sail(), mass_kg=1.5, sun_tnh=[[0.0, 0.0, 1.0], [0.0, 1.0, 0.0]],
                density=rho, speed=v, radius=r, cos_theta=0.7)
    args.update(change)
    pos = [args.pop("sail"), args.pop("mass_kg"), args.pop("sun_tnh")]
    with pytest.raises(ss.InvalidInputError, match=re.escape(f"`{name}`")):
        ss.optimal_attitudes_tensor(*pos, **args)
