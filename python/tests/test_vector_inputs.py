"""A single 3-vector argument given as a list or a tuple of three numbers is read without
numpy (``convert::vector``'s fast path); it must mean exactly what the numpy route makes of
it, and anything else must still take that route, with its errors."""

import numpy as np
import pytest

import solarsail as ss

PLATE = ss.FlatPlate(2e-4, 25.7998)
KW = dict(density=3.6e-14, speed=7500.0, radius=6378.137e3 + 700e3, cos_theta=0.7)
FIELDS = ("normal_tnh", "a_tnh", "objective", "status", "fallback", "branch", "iterations",
          "kkt_residual", "max_violation")


def same(a, b):
    for f in FIELDS:
        x, y = getattr(a, f), getattr(b, f)
        if isinstance(x, np.ndarray):
            assert np.array_equal(x, y), f
        else:
            assert x == y, f


@pytest.mark.parametrize("sun", [
    [-0.6, 0.0, -0.8],
    (-0.6, 0.0, -0.8),
    [-1, 0, 0],
    (np.float64(-0.6), 0.0, np.float64(-0.8)),
    [True, 0, 0],
])
def test_three_numbers_are_the_array_numpy_makes_of_them(sun):
    same(ss.optimal_attitude(PLATE, sun, **KW),
         ss.optimal_attitude(PLATE, np.asarray(sun, dtype=np.float64), **KW))


@pytest.mark.parametrize("r, v", [
    ([7e6, 1e5, -2e5], (10.0, 7500.0, 300.0)),
    ((7000000, 0, 0), [0, 7546, 1]),
    ([7e6, 2**60 / 2**40, -2**21], (np.float64(5.0), 7500.0, 0.0)),
])
def test_a_state_of_three_numbers_is_the_array(r, v):
    a = ss.keplerian_from_state(r, v)
    b = ss.keplerian_from_state(np.asarray(r, dtype=np.float64), np.asarray(v, dtype=np.float64))
    assert a == b
    f = ss.tnh_frame(r, v)
    g = ss.tnh_frame(np.asarray(r, dtype=np.float64), np.asarray(v, dtype=np.float64))
    assert np.array_equal(f, g)


@pytest.mark.parametrize("sun", [
    ["a", 0, 0],
    [None, 0, 0],
    [1j, 0, 0],
    [10**400, 0, 0],
    [0.0, 1.0],
    (0.0, 1.0, 0.0, 0.0),
    [[0.0, 1.0, 0.0]],
    [float("nan"), 0, 0],
    (0.0, float("inf"), 0.0),
])
def test_anything_else_is_refused_naming_the_argument(sun):
    with pytest.raises(ss.InvalidInputError) as info:
        ss.optimal_attitude(PLATE, sun, **KW)
    assert "`sun_tnh`" in str(info.value)
