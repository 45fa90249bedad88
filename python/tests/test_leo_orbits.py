"""Frames, elements, Gauss' equations (against finite differences of a numpy RK4 arc), Sun,
shadow and J2 from Python."""

import numpy as np
import pytest

import solarsail as ss

MU = ss.MU_EARTH


def test_frames_and_elements():
    r, v = ss.state_from_keplerian(7.1e6, 0.05, 0.9, 0.4, 1.2, 2.0)
    f = ss.tnh_frame(r, v)
    np.testing.assert_allclose(f.T @ f, np.eye(3), atol=1e-14)
    np.testing.assert_allclose(f[:, 0], v / np.linalg.norm(v), atol=1e-15)
    assert f[:, 1] @ r < 0  # n towards the Earth
    g = ss.rth_frame(r, v)
    np.testing.assert_allclose(g[:, 0], r / np.linalg.norm(r), atol=1e-15)
    k = ss.keplerian_from_state(r, v)
    for name, x in [("a", 7.1e6), ("e", 0.05), ("i", 0.9), ("raan", 0.4), ("argp", 1.2), ("true_anomaly", 2.0)]:
        assert k[name] == pytest.approx(x, rel=1e-10, abs=1e-10)
    q = ss.equinoctial_from_state(r, v)
    r2, v2 = ss.state_from_equinoctial(**q)
    np.testing.assert_allclose(r2, r, rtol=1e-12)
    np.testing.assert_allclose(v2, v, rtol=1e-12)
    # circular equatorial: defined elements only
    kc = ss.keplerian_from_state([7e6, 0, 0], [0, np.sqrt(MU / 7e6), 0])
    assert kc["argp"] == 0.0 and kc["raan"] == 0.0 and abs(kc["e"]) < 1e-12
    rates = ss.keplerian_rates([7e6, 0, 0], [0, np.sqrt(MU / 7e6), 0], [0, 0, 1e-6])
    assert rates["raan"] is None and rates["argp"] is None
    alpha, beta = ss.angles_from_normal(ss.normal_from_angles(1.0, 0.3))
    assert alpha == pytest.approx(1.0) and beta == pytest.approx(0.3)
    s = ss.sun_tnh(r, v, 1e11 * np.array([1.0, 0.0, 0.0]))
    assert abs(np.linalg.norm(s) - 1) < 1e-14


def rk4_arc(r, v, acc_tnh, h, steps):
    def deriv(y):
        rr, vv = y[:3], y[3:]
        f = ss.tnh_frame(rr, vv)
        return np.concatenate([vv, -MU * rr / np.linalg.norm(rr) ** 3 + f @ acc_tnh])

    y = np.concatenate([r, v])
    dt = h / steps
    for _ in range(steps):
        k1 = deriv(y)
        k2 = deriv(y + dt / 2 * k1)
        k3 = deriv(y + dt / 2 * k2)
        k4 = deriv(y + dt * k3)
        y = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return y[:3], y[3:]


def test_gauss_rates_against_a_propagated_arc():
    r, v = ss.state_from_keplerian(7.1e6, 0.08, 0.9, 0.5, 1.2, 2.0)
    acc = np.array([3e-4, -6e-4, -5e-4])
    h = 1.0
    fwd = ss.keplerian_from_state(*rk4_arc(r, v, acc, h, 40))
    bwd = ss.keplerian_from_state(*rk4_arc(r, v, acc, -h, 40))
    rates = ss.keplerian_rates(r, v, acc)
    scale = np.linalg.norm(acc) / np.linalg.norm(v)
    for name in ("e", "i", "raan"):
        fd = (fwd[name] - bwd[name]) / (2 * h)
        assert abs(rates[name] - fd) < 1e-4 * scale, name
    fd_a = (fwd["a"] - bwd["a"]) / (2 * h)
    assert rates["a"] == pytest.approx(fd_a, rel=1e-5)
    fd_rp = (fwd["a"] * (1 - fwd["e"]) - bwd["a"] * (1 - bwd["e"])) / (2 * h)
    assert rates["perigee_radius"] == pytest.approx(fd_rp, rel=1e-4)
    eq = ss.equinoctial_rates(r, v, acc)
    qf = ss.equinoctial_from_state(*rk4_arc(r, v, acc, h, 40))
    qb = ss.equinoctial_from_state(*rk4_arc(r, v, acc, -h, 40))
    for name in ("f", "g", "h", "k"):
        assert abs(eq[name] - (qf[name] - qb[name]) / (2 * h)) < 1e-4 * scale, name


def test_sun_shadow_j2():
    u, d = ss.low_precision_sun(2448908.5)  # Meeus example 25.a
    assert np.degrees(np.arctan2(u[1], u[0])) % 360 == pytest.approx(198.38083, abs=0.01)
    assert np.degrees(np.arcsin(u[2])) == pytest.approx(-7.78507, abs=0.01)
    assert d / ss.AU_M == pytest.approx(0.99766, abs=1e-4)
    assert ss.julian_date(2000, 1, 1.5) == 2451545.0
    s = ss.paper_sun_direction(np.array([0.0, ss.TROPICAL_YEAR_S / 4]))
    assert s.shape == (2, 3) and np.degrees(np.arcsin(s[1, 2])) == pytest.approx(23.44)
    sun = np.array([ss.AU_M, 0.0, 0.0])
    r = np.array([[-7e6, 0, 0], [7e6, 0, 0]])
    np.testing.assert_array_equal(ss.shadow_conical(r, sun), [0.0, 1.0])
    np.testing.assert_array_equal(ss.shadow_cylindrical(r, [1, 0, 0]), [0.0, 1.0])
    a = ss.j2_acceleration([7e6, 0, 0])
    assert a[0] < 0 and a[0] == pytest.approx(-1.5 * ss.J2_EARTH * MU * ss.R_EARTH_M**2 / 7e6**4)
