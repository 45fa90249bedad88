"""The Python contract of the package (constructors, shapes, the force and moment), as
promised to users."""

import numpy as np
import pytest

import solarsail as ss


def square_mesh():
    vertices = np.array([[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [1.0, 1.0, 0.0], [-1.0, 1.0, 0.0]])
    triangles = np.array([[0, 1, 2], [0, 2, 3]])
    return vertices, triangles


def assert_tensor_shapes(tt):
    assert tt.j1.shape == (3,) and tt.j2.shape == (3, 3) and tt.j3.shape == (3, 3, 3)
    assert tt.k2.shape == (3, 3) and tt.k3.shape == (3, 3, 3) and tt.l.shape == (3, 3)
    assert tt.reference_point.shape == (3,)
    for a in (tt.j1, tt.j2, tt.j3, tt.k2, tt.k3, tt.l):
        assert a.dtype == np.float64 and np.isfinite(a).all()


def test_contract_names_and_shapes():
    opt = ss.Optics(rho=0.9, s=1.0, b_front=0.8, b_back=0.5, eps_front=0.05, eps_back=0.3)
    assert (opt.rho, opt.s, opt.b_front, opt.b_back, opt.eps_front, opt.eps_back) == (0.9, 1.0, 0.8, 0.5, 0.05, 0.3)
    assert opt.a1 == pytest.approx(1.9) and opt.a3 == pytest.approx(0.1)

    # the 2 m x 2 m square in the x-y plane, facing +z: J1 = A n, J2 = A n n, L = 0 about its centre
    vertices, triangles = square_mesh()
    mesh = ss.SailTensors.from_mesh(vertices, triangles)
    assert_tensor_shapes(mesh)
    assert mesh.area_m2 == pytest.approx(4.0, rel=1e-15) and mesh.has_facets
    np.testing.assert_allclose(mesh.j1, [0.0, 0.0, 4.0], atol=1e-15)
    np.testing.assert_allclose(mesh.j2, np.diag([0.0, 0.0, 4.0]), atol=1e-15)
    np.testing.assert_allclose(mesh.l, np.zeros((3, 3)), atol=1e-15)

    # billowed disk: J1 is the vector area of the rim circle, pi r^2 z (any surface spanning it);
    # the surface area exceeds it; the closed form agrees with the quadrature of the same surface
    disk = ss.SailTensors.circular_billowed(radius=10.0, alpha_max=-0.1)
    assert_tensor_shapes(disk)
    np.testing.assert_allclose(disk.j1, [0.0, 0.0, np.pi * 100.0], rtol=1e-12, atol=1e-12)
    assert np.pi * 100.0 < disk.area_m2 < 1.01 * np.pi * 100.0
    quad = ss.SailTensors.circular_billowed_quadrature(radius=10.0, alpha_max=-0.1)
    for name in ("j1", "j2", "j3", "k2", "k3", "l"):
        np.testing.assert_allclose(getattr(quad, name), getattr(disk, name), atol=1e-9 * np.pi * 1e2 * 10.0, err_msg=name)

    # four quadrants of side 100 m (paper values in test_four_quadrant_values_through_the_wheel)
    t = ss.SailTensors.four_quadrant(side=100.0, billow=0.04)
    assert_tensor_shapes(t)
    assert t.j1[2] == pytest.approx(1.0e4, rel=1e-12) and abs(t.j1[0]) < 1e-9 and abs(t.j1[1]) < 1e-9
    assert 1.0e4 < t.area_m2 < 1.02e4
    q = ss.SailTensors.quadrant(side=100.0, billow=0.04)
    assert_tensor_shapes(q)
    assert q.j1[2] == pytest.approx(2.5e3, rel=1e-12) and q.j1[0] == pytest.approx(-2.6701e2, abs=0.005)
    assert 2.5e3 < q.area_m2 < 2.55e3

    sail = ss.Sail(t, opt)
    assert sail.pressure.kind == "point_source"
    r_hat = np.array([0.0, 0.0, -1.0])
    f = sail.force(r_hat, ss.AU_M)
    m = sail.moment(r_hat, ss.AU_M)
    assert f.shape == (3,) and m.shape == (3,)
    # facing the Sun, the symmetric sail is pushed straight away from it
    assert f[2] < 0 and abs(f[0]) < 1e-12 * abs(f[2]) and abs(f[1]) < 1e-12 * abs(f[2])
    rs = ss.sun_direction(np.radians([0.0, 10.0, 20.0]))
    assert rs.shape == (3, 3)
    fs, ms = sail.force(rs, ss.AU_M), sail.moment(rs, ss.AU_M)
    assert fs.shape == (3, 3) and ms.shape == (3, 3)
    np.testing.assert_allclose(fs[0], f, rtol=1e-14)
    np.testing.assert_allclose(ms[0], m, rtol=1e-14, atol=1e-14 * np.abs(ms).max())


def test_four_quadrant_values_through_the_wheel():
    t = ss.SailTensors.four_quadrant(side=100.0, billow=0.04)
    assert t.j1[2] == pytest.approx(1.0000e4, abs=0.5)
    assert t.j2[0, 0] == pytest.approx(1.0126e2, abs=0.005)
    assert t.j3[2, 2, 2] == pytest.approx(9.8003e3, abs=0.05)
    assert t.k2[0, 1] == pytest.approx(8.9651e3, abs=0.05)
    assert t.l[2, 2] == pytest.approx(-1.7801e4, abs=0.5)
    q = ss.SailTensors.quadrant(side=100.0, billow=0.04)
    assert q.j1[0] == pytest.approx(-2.6701e2, abs=0.005)
    assert q.k2[1, 2] == pytest.approx(8.2920e4, abs=0.5)
    assert q.l[0, 2] == pytest.approx(4.2745e2, abs=0.005)


def test_flat_plate_force_is_the_textbook_one():
    # Ideal flat sail facing the Sun at 1 AU: F = 2 P A along -z; at angle a: 2PA cos^2 a n.
    sail = ss.Sail(ss.SailTensors.flat_plate(100.0), ss.Optics.ideal())
    for a in np.radians([0.0, 25.0, 60.0]):
        f = sail.force(ss.sun_direction(a), ss.AU_M)
        np.testing.assert_allclose(f, [0, 0, -2 * ss.P_1AU_N_M2 * 100 * np.cos(a) ** 2], atol=1e-18)
