"""LEO physics from Python, against independent numpy references: eq 10 in components, eq 14,
analytic optima against brute-force grids, the tensor aerodynamics against a facet sum."""

import numpy as np
import pytest

import solarsail as ss

SN, ST, VB = 0.8, 0.8, 0.05


def grid(n_a=361, n_b=181):
    a, b = np.meshgrid(np.linspace(0, 2 * np.pi, n_a), np.linspace(-np.pi / 2, np.pi / 2, n_b))
    return a.ravel(), b.ravel()


def eq10(a, b):
    ca, sa, cb, sb = np.cos(a), np.sin(a), np.cos(b), np.sin(b)
    k = SN * VB + (2 - SN - ST) * np.abs(ca) * cb
    return np.stack(
        [
            -2 * np.abs(ca) * cb * (ST + SN * VB * np.abs(ca) * cb + (2 - SN - ST) * ca**2 * cb**2),
            -2 * ca * cb**2 * sa * k,
            -2 * ca * cb * sb * k,
        ],
        axis=-1,
    )


def test_aero_equals_eq10_components():
    plate = ss.FlatPlate(a0=2e-4, area_to_mass=25.79)
    a, b = grid(73, 37)
    n = ss.normal_from_angles(a, b)
    got = plate.aero_acceleration(n, 1e-12, 7500.0)
    q = 0.5 * 1e-12 * 7500.0**2 * 25.79
    np.testing.assert_allclose(got, q * eq10(a, b), rtol=0, atol=1e-14 * q)
    np.testing.assert_allclose(plate.aero_acceleration(-n, 1e-12, 7500.0), got, rtol=0, atol=1e-15 * q)


def test_srp_equals_eq14_components():
    plate = ss.FlatPlate(a0=2e-4, area_to_mass=25.79)
    a, b = grid(73, 37)
    asun, bsun = np.pi / 4, np.pi / 6
    n = ss.normal_from_angles(a, b)
    got = plate.srp_acceleration(n, ss.normal_from_angles(asun, bsun))
    br = np.cos(bsun) * np.cos(b) * np.cos(asun - a) + np.sin(bsun) * np.sin(b)
    ok = br >= 0  # eq 11
    np.testing.assert_allclose(got[ok], (-2e-4 * br**2)[ok, None] * n[ok], rtol=0, atol=1e-17)


@pytest.mark.parametrize("sun_angles", [(np.pi / 4, np.pi / 6), (3.5, -0.7), (1.0, 1.4), (0.0, 0.0)])
@pytest.mark.parametrize("sign", [1, -1])
def test_srp_only_optimum_beats_the_grid(sun_angles, sign):
    plate = ss.FlatPlate(a0=1.0, area_to_mass=1.0)
    sun = ss.normal_from_angles(*sun_angles)
    a, b = grid(721, 361)
    ah = sign * plate.srp_acceleration(ss.normal_from_angles(a, b), sun)[:, 2]
    n = ss.srp_only_optimum(sun, sign=sign)
    best = sign * plate.srp_acceleration(n, sun)[2]
    assert best >= ah.max() - 1e-12
    assert best - ah.max() < 1e-3  # 0.5° grid
    # a_t >= 0 at this optimum only with the Sun behind (correction to §IV)
    at = plate.srp_acceleration(n, sun)[0]
    assert (at >= 0) == (np.cos(sun_angles[0]) <= 0)


def test_aero_only_optimum_beats_the_grid():
    a, b = grid(721, 361)
    ah = eq10(a, b)[:, 2]
    alpha, beta = ss.aero_only_optimum()
    best = eq10(np.array([alpha]), np.array([beta]))[0, 2]
    assert best >= ah.max() - 1e-12 and best - ah.max() < 1e-4
    assert abs(90 - abs(np.degrees(beta)) - 54) < 0.05  # the paper's angle of attack
    _, bmin = ss.aero_only_optimum(sign=-1)
    assert bmin == -beta


def test_no_drag_solution_is_best_perpendicular_to_t():
    plate = ss.FlatPlate(a0=1.0, area_to_mass=1.0)
    phi = np.linspace(0, 2 * np.pi, 200001)
    circle = np.stack([np.zeros_like(phi), np.cos(phi), np.sin(phi)], axis=-1)
    for sun in ss.normal_from_angles(np.array([0.3, 2.0, 4.0]), np.array([0.5, -0.3, 1.2])):
        for sign in (1, -1):
            n = ss.no_drag_solution(sun, sign=sign)
            best = sign * plate.srp_acceleration(n, sun)[2]
            assert best >= (sign * plate.srp_acceleration(circle, sun)[:, 2]).max() - 1e-12
            np.testing.assert_allclose(plate.aero_acceleration(n, 1e-12, 7500.0), 0.0, atol=1e-25)


def test_tensor_aero_of_a_mesh_equals_a_numpy_facet_sum():
    # a tent of four triangles (normals within 45° of +z)
    v = np.array([[0, 0, 1.0], [-2, -2, 0], [2, -2, 0], [2, 2, 0], [-2, 2, 0]])
    tri = np.array([[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]])
    t = ss.SailTensors.from_mesh(v, tri)
    e1, e2 = SN * VB, 2 - SN - ST

    def facet_sum(vel, rho):
        f = np.zeros(3)
        m = np.zeros(3)
        d = vel / np.linalg.norm(vel)
        for i0, i1, i2 in tri:
            cr = np.cross(v[i1] - v[i0], v[i2] - v[i0])
            area = 0.5 * np.linalg.norm(cr)
            n = cr / np.linalg.norm(cr)
            c = d @ n
            df = -rho * (vel @ vel) * area * (ST * abs(c) * d + (e1 + e2 * abs(c)) * c * n)
            f += df
            m += np.cross((v[i0] + v[i1] + v[i2]) / 3, df)
        return f, m

    for vel in ([0.0, 0.0, -7500.0], [3000.0, 1000.0, -6000.0], [0.0, 0.0, 7500.0]):
        vel = np.array(vel)
        f, m = ss.aero_force_moment(t, vel, 1e-12)
        fr, mr = facet_sum(vel, 1e-12)
        np.testing.assert_allclose(f, fr, rtol=1e-12, atol=1e-12 * np.abs(fr).max())
        np.testing.assert_allclose(m, mr, rtol=1e-12, atol=1e-12 * np.abs(mr).max())
    # grazing flow meets the tent from both sides: refused, then the facet sum on request
    vel = np.array([7500.0, 0.0, 0.0])
    with pytest.raises(ss.ModelValidityError):
        ss.aero_force_moment(t, vel, 1e-12)
    f, m = ss.aero_force_moment(t, vel, 1e-12, validity="facet_sum")
    fr, mr = facet_sum(vel, 1e-12)
    np.testing.assert_allclose(f, fr, rtol=1e-12, atol=1e-12 * np.abs(fr).max())
    np.testing.assert_allclose(m, mr, rtol=1e-12, atol=1e-12 * np.abs(mr).max())
    # batch
    fb, mb = ss.aero_force_moment(t, np.array([[0, 0, -7500.0], [0, 0, 7500.0]]), [1e-12, 2e-12])
    assert fb.shape == (2, 3)
    np.testing.assert_allclose(fb[1], 2 * ss.aero_force_moment(t, [0, 0, 7500.0], 1e-12)[0], rtol=1e-14)
