"""The batched constrained attitude (paper 001 section III-C): ``optimal_attitudes`` against
row-by-row ``optimal_attitude`` (bit-identical rows without trajectory, optimal to 1e-9 along
a trajectory), broadcasting, and bad input naming the argument and the row."""

import pickle

import numpy as np
import pytest

import solarsail as ss

R = ss.R_EARTH_M + 700e3
V = float(np.sqrt(ss.MU_EARTH / R))


def plate():
    return ss.FlatPlate(2e-4, 25.7998)


def density(h=700e3):
    return ss.ExponentialAtmosphere().density(h)


def sun(alpha, beta):
    alpha, beta = np.broadcast_arrays(np.asarray(alpha, float), np.asarray(beta, float))
    return np.stack([np.cos(alpha) * np.cos(beta), np.sin(alpha) * np.cos(beta), np.sin(beta)], axis=-1)


def random_rows(n, seed=7):
    rng = np.random.default_rng(seed)
    s = rng.normal(size=(n, 3))
    s /= np.linalg.norm(s, axis=1)[:, None]
    h = rng.uniform(300e3, 1000e3, n)
    r = ss.R_EARTH_M + h
    rho = np.array([density(x) for x in h])
    v = np.sqrt(ss.MU_EARTH / r)
    c = rng.uniform(-1, 1, n)
    return s, rho, v, r, c


FIELDS = ("normal_tnh", "a_tnh", "objective", "status", "fallback", "branch", "iterations",
          "kkt_residual", "max_violation")


def single_rows(s, rho, v, r, c, **kw):
    n = len(s)
    rho, v, r, c = (np.broadcast_to(x, (n,)) for x in (rho, v, r, c))
    return [ss.optimal_attitude(plate(), s[i], density=float(rho[i]), speed=float(v[i]),
                                radius=float(r[i]), cos_theta=float(c[i]), **kw) for i in range(n)]


@pytest.mark.parametrize("kw", [{}, dict(objective="-e", constraint="perigee_nondecreasing")])
def test_rows_are_bit_identical_to_single_solves(kw):
    n = 40 if not kw else 6
    s, rho, v, r, c = random_rows(n)
    res = ss.optimal_attitudes(plate(), s, density=rho, speed=v, radius=r, cos_theta=c, **kw)
    assert type(res) is ss.AttitudeBatchResult
    assert res.normal_tnh.shape == (n, 3) and res.a_tnh.shape == (n, 3)
    for f in ("objective", "status", "fallback", "branch", "iterations", "kkt_residual", "max_violation"):
        assert getattr(res, f).shape == (n,), f
    assert res.fallback.dtype == bool and res.iterations.dtype.kind == "i"
    for i, one in enumerate(single_rows(s, rho, v, r, c, **kw)):
        assert np.array_equal(res.normal_tnh[i], one.normal_tnh), i
        assert np.array_equal(res.a_tnh[i], one.a_tnh), i
        assert res.objective[i] == one.objective or (np.isnan(res.objective[i]) and np.isnan(one.objective))
        assert res.status[i] == one.status and res.branch[i] == one.branch
        assert bool(res.fallback[i]) is one.fallback and int(res.iterations[i]) == one.iterations
        assert res.kkt_residual[i] == one.kkt_residual and res.max_violation[i] == one.max_violation


def test_scalars_broadcast_over_the_rows():
    al = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    s = sun(al, 0.3)
    res = ss.optimal_attitudes(plate(), s, density=density(), speed=V, radius=R, cos_theta=0.7)
    each = ss.optimal_attitudes(plate(), s, density=np.full(12, density()), speed=np.full(12, V),
                                radius=[R] * 12, cos_theta=np.full(12, 0.7))
    assert res == each
    assert set(res.status) <= {"optimal", "stalled", "infeasible"}
    assert set(res.branch) <= {"nds", "full", "srp_dominated"}
    # eq 18: da/dt >= 0, i.e. a_t >= 0, wherever a feasible attitude was found
    assert np.all(res.a_tnh[~res.fallback, 0] >= -1e-18)


def test_no_rows():
    res = ss.optimal_attitudes(plate(), np.zeros((0, 3)), density=density(), speed=V, radius=R,
                               cos_theta=0.5)
    assert res.normal_tnh.shape == (0, 3) and res.status.shape == (0,)


def relative_shortfall(batch, singles):
    best = np.array([o.objective for o in singles])
    scale = np.maximum(np.abs(best), 1e-300)
    return (best - batch.objective) / scale


@pytest.mark.parametrize("kw", [{}, dict(objective="-e", constraint="perigee_nondecreasing"),
                                dict(objective="a", constraint="none")])
def test_a_trajectory_is_optimal_to_1e9_relative(kw):
    # the Sun seen from a 700 km orbit over one revolution: theta advances, the Sun turns in t,n,h
    n = 24
    theta = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    s = sun(2.0 - theta, 0.4)
    c = np.cos(theta)
    res = ss.optimal_attitudes(plate(), s, density=density(), speed=V, radius=R, cos_theta=c,
                               trajectory=True, **kw)
    singles = single_rows(s, density(), V, R, c, **kw)
    assert np.all(relative_shortfall(res, singles) <= 1e-9)
    assert np.all(res.max_violation[~res.fallback] <= 1e-9)
    for i, one in enumerate(singles):
        assert bool(res.fallback[i]) is one.fallback


def test_the_result_pickles_and_compares():
    s, rho, v, r, c = random_rows(5)
    res = ss.optimal_attitudes(plate(), s, density=rho, speed=v, radius=r, cos_theta=c)
    back = pickle.loads(pickle.dumps(res))
    assert back == res and type(back) is ss.AttitudeBatchResult
    assert "normal_tnh" in res and res["status"][0] == res.status[0]


def good():
    s, rho, v, r, c = random_rows(4)
    return dict(sun_tnh=s, density=rho, speed=v, radius=r, cos_theta=c)


def with_row(name, i, value):
    args = good()
    a = np.array(args[name], dtype=float)
    a[i] = value
    args[name] = a
    return args


@pytest.mark.parametrize(
    "args,match",
    [
        (dict(good(), density=np.ones(3) * 1e-13), r"`density`.*length 4"),
        (dict(good(), sun_tnh=np.ones((4, 2))), r"`sun_tnh`.*shape"),
        (dict(good(), sun_tnh=[0.0, 0.0, 1.0]), r"`sun_tnh`.*\(N, 3\)"),
        (dict(good(), cos_theta=np.zeros((4, 1))), r"`cos_theta`.*1-d"),
        (with_row("sun_tnh", 2, [0.6, 0.0, 0.9]), r"`sun_tnh\[2\]`.*unit"),
        (with_row("sun_tnh", 1, [np.nan, 0.0, 1.0]), r"`sun_tnh\[1\]`"),
        (with_row("density", 3, -1e-13), r"`density\[3\]`.*kg/m³"),
        (with_row("density", 0, np.nan), r"`density\[0\]`"),
        (with_row("speed", 1, np.inf), r"`speed\[1\]`"),
        (with_row("radius", 2, -7e6), r"`radius\[2\]`"),
        (with_row("cos_theta", 1, 1.5), r"`cos_theta\[1\]`"),
        (dict(good(), density=-1.0), r"`density`:"),
        (dict(good(), cos_theta=np.nan), r"`cos_theta`:"),
    ],
)
def test_bad_input_names_the_argument_and_the_row(args, match):
    s = args.pop("sun_tnh")
    with pytest.raises(ss.InvalidInputError, match=match):
        ss.optimal_attitudes(plate(), s, **args)


def test_the_first_bad_row_is_reported():
    args = with_row("sun_tnh", 3, [2.0, 0.0, 0.0])
    args["density"] = np.array(args["density"])
    args["density"][1] = -1.0
    s = args.pop("sun_tnh")
    with pytest.raises(ss.InvalidInputError, match=r"`density\[1\]`"):
        ss.optimal_attitudes(plate(), s, **args)


def test_bad_names_and_plate():
    args = good()
    s = args.pop("sun_tnh")
    with pytest.raises(ss.InvalidInputError, match="objective"):
        ss.optimal_attitudes(plate(), s, objective="inclinaton", **args)
    with pytest.raises(ss.InvalidInputError, match="constraint"):
        ss.optimal_attitudes(plate(), s, constraint="sma", **args)
    with pytest.raises(ss.InvalidInputError, match="plate"):
        ss.optimal_attitudes("plate", s, **args)


def test_too_many_rows_are_refused_before_any_solve():
    n = 2**22 + 1
    s = np.broadcast_to(np.array([0.0, 0.0, 1.0]), (n, 3))
    with pytest.raises(ss.InvalidInputError, match=r"`sun_tnh`.*at most 4194304 rows"):
        ss.optimal_attitudes(plate(), s, density=density(), speed=V, radius=R, cos_theta=0.5)
