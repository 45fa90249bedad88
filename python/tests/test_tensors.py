"""Tensors and force/moment through the wheel against an independent numpy facet sum."""

import numpy as np
import pytest
from conftest import facet_sum, random_soup

import solarsail as ss


@pytest.mark.parametrize("seed", range(5))
def test_mesh_force_and_moment_equal_numpy_facet_sum(seed, optics):
    rng = np.random.default_rng(seed)
    verts, tris = random_soup(rng)
    sail = ss.Sail(ss.SailTensors.from_mesh(verts, tris), optics)
    for _ in range(5):
        # within 35 deg of -z: every facet (tilt <= 50 deg) stays lit
        a, d = rng.uniform(0, np.radians(35)), rng.uniform(0, 2 * np.pi)
        r = ss.sun_direction(a, d)
        d_m = rng.uniform(0.5, 3) * ss.AU_M
        f_ref, m_ref = facet_sum(verts, tris, optics, r, ss.SolarPressure.point_source().pressure(d_m))
        f, m = sail.force_and_moment(r, d_m)
        np.testing.assert_allclose(f, f_ref, rtol=1e-11, atol=1e-12 * np.linalg.norm(f_ref))
        np.testing.assert_allclose(m, m_ref, rtol=1e-11, atol=1e-12 * np.linalg.norm(m_ref))


def test_batches_equal_single_calls(optics):
    sail = ss.Sail(ss.SailTensors.four_quadrant(side=100.0, billow=0.04), optics)
    rs = ss.sun_direction(np.radians(np.linspace(-60, 60, 7)), np.radians(np.linspace(0, 90, 7)))
    ds = np.linspace(0.7, 1.5, 7) * ss.AU_M
    fb = sail.force(rs, ds)
    for i in range(7):
        np.testing.assert_array_equal(fb[i], sail.force(rs[i], ds[i]))
    # scalar distance broadcasts; lists and ints are accepted
    np.testing.assert_array_equal(sail.force(rs, ss.AU_M)[3], sail.force(list(rs[3]), ss.AU_M))
    np.testing.assert_array_equal(sail.force([0, 0, -1], int(ss.AU_M)), sail.force([0.0, 0.0, -1.0], float(int(ss.AU_M))))


def test_int_triangles_lists_and_groups(optics):
    verts = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0.5], [2, 1, 0.5]]
    tris = [[0, 1, 2], [0, 2, 3], [1, 4, 5], [1, 5, 2]]
    whole = ss.SailTensors.from_mesh(verts, tris)
    assert whole.area_m2 == pytest.approx(1 + np.hypot(1, 0.5))
    parts = ss.SailTensors.from_mesh_groups(np.array(verts), np.array(tris, dtype=np.int32), [0, 0, 1, 1])
    assert len(parts) == 2
    np.testing.assert_allclose((parts[0] + parts[1]).j3, whole.j3, atol=1e-15)
    # different optics per group: the force is the sum of the parts' forces
    other = ss.Optics(rho=0.2, s=0.5, b_front=0.6, b_back=0.6, eps_front=0.3, eps_back=0.3)
    sail = ss.Sail.from_parts([(parts[0], optics), (parts[1], other)])
    r = ss.sun_direction(0.3, 0.2)
    expected = ss.Sail(parts[0], optics).force(r, ss.AU_M) + ss.Sail(parts[1], other).force(r, ss.AU_M)
    np.testing.assert_allclose(sail.force(r, ss.AU_M), expected, rtol=1e-14)


def test_rotation_about_and_moment_about(optics):
    t = ss.SailTensors.quadrant(side=100.0, billow=0.04)
    sail = ss.Sail(t, optics)
    th = 0.7
    q = np.array([[np.cos(th), -np.sin(th), 0], [np.sin(th), np.cos(th), 0], [0, 0, 1.0]])
    rs = ss.sun_direction(0.2, 1.0)
    f, m = sail.force_and_moment(rs, ss.AU_M)
    f2, m2 = ss.Sail(t.rotated(q), optics).force_and_moment(q @ rs, ss.AU_M)
    np.testing.assert_allclose(f2, q @ f, rtol=1e-12, atol=1e-18)
    np.testing.assert_allclose(m2, q @ m, rtol=1e-12, atol=1e-16)
    p = np.array([3.0, -4.0, 1.0])
    m_p = ss.Sail(t.about(p), optics).moment(rs, ss.AU_M)
    np.testing.assert_allclose(m_p, m - np.cross(p, f), rtol=1e-12, atol=1e-16)
    np.testing.assert_allclose(sail.moment_about(rs, ss.AU_M, p), m_p, rtol=1e-12, atol=1e-16)
    point, direction = sail.centre_of_pressure_line(rs, ss.AU_M)
    # eq 26 gives the central axis of the wrench: about its points only the pitch F(F.M)/F^2 is left
    pitch = f * (f @ m) / (f @ f)
    np.testing.assert_allclose(sail.moment_about(rs, ss.AU_M, point), pitch, rtol=1e-9, atol=1e-12 * np.linalg.norm(m))
    flat = ss.Sail(ss.SailTensors.flat_rectangle(2.0, 1.0, [3.0, 1.0, 0.0]), optics)
    pf, _ = flat.centre_of_pressure_line(rs, ss.AU_M)
    mf = flat.moment(rs, ss.AU_M)
    np.testing.assert_allclose(flat.moment_about(rs, ss.AU_M, pf), 0.0, atol=1e-14 * np.linalg.norm(mf))  # F.M = 0
    np.testing.assert_allclose(direction, f / np.linalg.norm(f), rtol=1e-14)


def test_circular_closed_form_equals_quadrature():
    a = ss.SailTensors.circular_billowed(radius=10.0, alpha_max=-0.1)
    b = ss.SailTensors.circular_billowed_quadrature(radius=10.0, alpha_max=-0.1)
    for name in ("j1", "j2", "j3", "k2", "k3", "l"):
        x, y = getattr(a, name), getattr(b, name)
        np.testing.assert_allclose(x, y, rtol=0, atol=1e-11 * np.abs(y).max(), err_msg=name)


def test_centres_of_pressure_and_reduced_model(optics):
    t = ss.SailTensors.four_quadrant(side=100.0, billow=0.04)
    c = t.centres_of_pressure()
    assert c.r_k2[2] == pytest.approx(-88.54, abs=0.005)
    assert c.r_l[2] == pytest.approx(-1.7801, abs=5e-5)
    assert c.r_k3[2] == pytest.approx(-89.155, abs=1e-3)
    rs = ss.sun_direction(np.radians(np.linspace(0, 70, 8)), 0.4)
    full = ss.Sail(t, optics).moment(rs, ss.AU_M)
    red = ss.Sail(t.reduced(c), optics).moment(rs, ss.AU_M)
    np.testing.assert_allclose(red, full, rtol=0, atol=1e-12 * np.abs(full).max())
    assert np.array_equal(ss.Sail(t, optics).reduced().moment(rs, ss.AU_M), red)


def test_validity_and_fallback(optics):
    plate = ss.SailTensors.flat_plate(4.0)
    sail = ss.Sail(plate, optics)
    assert plate.is_lit([0, 0, -1]) and not plate.is_lit([0, 0, 1])
    np.testing.assert_array_equal(plate.is_lit([[0, 0, -1], [0, 0, 1]]), [True, False])
    with pytest.raises(ss.ModelValidityError, match="back-lit"):
        sail.force([0, 0, 1], ss.AU_M)
    # lit from behind, the facet sum uses the back: the flipped plate with flipped optics
    back = sail.force([0, 0, 1], ss.AU_M, validity="facet_sum")
    flipped = ss.Sail(plate.rotated(np.diag([1.0, -1.0, -1.0])), optics.flipped()).force([0, 0, 1], ss.AU_M)
    np.testing.assert_allclose(back, flipped, rtol=1e-14)
    assert back[2] > 0
    # the unchecked tensor model is the printed formula, physically wrong here
    assert not np.allclose(sail.force([0, 0, 1], ss.AU_M, validity="unchecked"), back)
    custom = ss.SailTensors.from_arrays(plate.j1, plate.j2, plate.j3, plate.k2, plate.k3, plate.l)
    assert not custom.has_facets and custom.is_lit([0, 0, 1])
    with pytest.raises(ss.ModelValidityError):
        ss.Sail(ss.SailTensors.circular_billowed(10.0, -0.1).rotated(np.diag([1.0, -1, -1])), optics).force(
            [0, 0, -1], ss.AU_M
        )


def test_mesh_files(tmp_path, optics):
    obj = tmp_path / "square.obj"
    obj.write_text("v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\nf 1 2 3 4\n")
    t = ss.SailTensors.from_obj(obj)
    assert t.j1 == pytest.approx([0, 0, 4.0])
    stl = tmp_path / "tri.stl"
    stl.write_text(
        "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n"
    )
    assert ss.SailTensors.from_stl(stl).j1 == pytest.approx([0, 0, 0.5])
    with pytest.raises(ss.MeshFileError):
        ss.SailTensors.from_obj(tmp_path / "missing.obj")


def test_pressure_models():
    ps, fd = ss.SolarPressure.point_source(), ss.SolarPressure.finite_disk()
    assert ps.pressure(ss.AU_M) == ss.P_1AU_N_M2
    assert fd.pressure(ss.AU_M) == pytest.approx(ss.P_1AU_N_M2, rel=1e-15)
    r = np.array([0.5, 1.0, 2.0]) * ss.AU_M
    np.testing.assert_allclose(ps.pressure(r), ss.P_1AU_N_M2 / (r / ss.AU_M) ** 2, rtol=1e-15)
    h = 1e-6 * ss.AU_M
    fd_d = (fd.pressure(r + h) - fd.pressure(r - h)) / (2 * h)
    np.testing.assert_allclose(fd.derivative(r), fd_d, rtol=1e-7)


def test_parametric_tensors_of_the_circular_sail_match_the_closed_form():
    r0, a = 10.0, -0.1

    def point(r, th):
        return np.stack([r * np.cos(th), r * np.sin(th), -a * r**2 / (2 * r0) + a * r0 / 2], axis=1)

    def tangents(r, th):
        z = np.zeros_like(r)
        return (
            np.stack([np.cos(th), np.sin(th), -a * r / r0], axis=1),
            np.stack([-r * np.sin(th), r * np.cos(th), z], axis=1),
        )

    closed = ss.SailTensors.circular_billowed(radius=r0, alpha_max=a)
    for tg, tol in ((tangents, 1e-12), (None, 1e-9)):
        t = ss.parametric_tensors(point, (0.0, r0), (0.0, 2 * np.pi), nodes_u=32, nodes_v=32, tangents=tg)
        for name in ("j1", "j2", "j3", "k2", "k3", "l"):
            x, y = getattr(t, name), getattr(closed, name)
            np.testing.assert_allclose(x, y, rtol=0, atol=tol * np.abs(y).max(), err_msg=name)
    with pytest.raises(ss.InvalidInputError, match="u_range"):
        ss.parametric_tensors(point, (1.0, 0.0), (0.0, 1.0))
