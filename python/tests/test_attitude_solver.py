"""The constrained flat-plate attitude (paper 001 section III-C) from Python: the contract of
``optimal_attitude``, its result against a grid over the normal, bad input and infeasibility."""

import numpy as np
import pytest

import solarsail as ss

R = ss.R_EARTH_M + 700e3
V = float(np.sqrt(ss.MU_EARTH / R))


def plate():
    return ss.FlatPlate(2e-4, 25.7998)


def density():
    return ss.ExponentialAtmosphere().density(700e3)


def sun(alpha, beta):
    return np.array([np.cos(alpha) * np.cos(beta), np.sin(alpha) * np.cos(beta), np.sin(beta)])


def test_contract_fields():
    res = ss.optimal_attitude(plate(), sun(3.6, -0.3), density=density(), speed=V, radius=R,
                              cos_theta=0.7, objective="inclination",
                              constraint="sma_nondecreasing")
    assert res.normal_tnh.shape == (3,) and res.a_tnh.shape == (3,)
    assert abs(np.linalg.norm(res.normal_tnh) - 1.0) < 1e-14
    assert res.status == "optimal" and res.fallback is False
    assert res.branch in ("nds", "full", "srp_dominated")
    assert isinstance(res.iterations, int)
    # the acceleration is the plate's at the returned normal, and a_t >= 0 (eq 18)
    a = plate().acceleration(res.normal_tnh, sun(3.6, -0.3), density(), V)
    assert np.allclose(a, res.a_tnh, rtol=0, atol=1e-18)
    assert res.a_tnh[0] >= -1e-18


def grid_best(s, cos_theta, n=181):
    p, rho = plate(), density()
    best = -np.inf
    for al in np.linspace(0, 2 * np.pi, 2 * n, endpoint=False):
        for be in np.linspace(-np.pi / 2, np.pi / 2, n):
            nn = sun(al, be)
            if s @ nn < 0:
                continue
            a = p.acceleration(nn, s, rho, V)
            if a[0] >= 0:
                best = max(best, np.sign(cos_theta) * a[2])
    return best


@pytest.mark.parametrize("alpha,beta,cos_theta", [(3.6, -0.3, 0.7), (2.5, 0.4, -0.5), (0.8, 0.2, 0.9)])
def test_beats_a_grid(alpha, beta, cos_theta):
    s = sun(alpha, beta)
    res = ss.optimal_attitude(plate(), s, density=density(), speed=V, radius=R, cos_theta=cos_theta)
    best = grid_best(s, cos_theta)
    assert np.sign(cos_theta) * res.a_tnh[2] >= best - 1e-9 * abs(best) - 1e-17


def test_other_objectives_and_constraints():
    s = sun(3.6, -0.3)
    res = ss.optimal_attitude(plate(), s, density=density(), speed=V, radius=R, cos_theta=0.7,
                              objective="-e", constraint="perigee_nondecreasing")
    assert res.status == "optimal"
    res = ss.optimal_attitude(plate(), s, density=density(), speed=V, radius=R, cos_theta=0.7,
                              objective="a", constraint="none")
    assert res.a_tnh[0] > 0


@pytest.mark.parametrize(
    "kwargs,name",
    [
        (dict(sun_tnh=[0.6, 0.0, 0.9]), "sun_tnh"),
        (dict(sun_tnh=[np.nan, 0.0, 1.0]), "sun_tnh"),
        (dict(density=-1e-13), "density"),
        (dict(objective="inclinaton"), "objective"),
        (dict(constraint="sma"), "constraint"),
        (dict(cos_theta=2.0), "cos_theta"),
    ],
)
def test_bad_input_names_the_argument(kwargs, name):
    args = dict(sun_tnh=sun(1.0, 0.2), density=density(), speed=V, radius=R, cos_theta=0.5)
    args.update(kwargs)
    s = args.pop("sun_tnh")
    with pytest.raises(ss.InvalidInputError, match=name):
        ss.optimal_attitude(plate(), s, **args)


def test_not_a_plate():
    with pytest.raises(ss.InvalidInputError, match="plate"):
        ss.optimal_attitude("plate", sun(1.0, 0.2), density=1e-13, speed=V, radius=R, cos_theta=0.5)


def test_edge_on_objective_is_a_status_not_an_error():
    # cos(theta) = 0: di/dt vanishes for every attitude; the solver still returns a feasible one
    res = ss.optimal_attitude(plate(), sun(3.6, -0.3), density=density(), speed=V, radius=R,
                              cos_theta=0.0)
    assert res.status in ("optimal", "stalled", "infeasible")
    assert res.a_tnh[0] >= -1e-18
