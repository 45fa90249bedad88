"""The Python contract of the foundation issue, as promised to users."""

import numpy as np
import pytest

import solarsail as ss


def square_mesh():
    vertices = np.array([[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [1.0, 1.0, 0.0], [-1.0, 1.0, 0.0]])
    triangles = np.array([[0, 1, 2], [0, 2, 3]])
    return vertices, triangles


def test_contract_names_and_shapes():
    opt = ss.Optics(rho=0.9, s=1.0, b_front=0.8, b_back=0.5, eps_front=0.05, eps_back=0.3)
    vertices, triangles = square_mesh()
    t = ss.SailTensors.from_mesh(vertices, triangles)
    t = ss.SailTensors.circular_billowed(radius=10.0, alpha_max=-0.1)
    t = ss.SailTensors.four_quadrant(side=100.0, billow=0.04)
    q = ss.SailTensors.quadrant(side=100.0, billow=0.04)
    for tt in (t, q):
        assert tt.j1.shape == (3,) and tt.j2.shape == (3, 3) and tt.j3.shape == (3, 3, 3)
        assert tt.k2.shape == (3, 3) and tt.k3.shape == (3, 3, 3) and tt.l.shape == (3, 3)
        assert tt.j1.dtype == np.float64
    sail = ss.Sail(t, opt)
    assert sail.pressure.kind == "point_source"
    r_hat = np.array([0.0, 0.0, -1.0])
    f = sail.force(r_hat, ss.AU_M)
    m = sail.moment(r_hat, ss.AU_M)
    assert f.shape == (3,) and m.shape == (3,)
    rs = ss.sun_direction(np.radians([0.0, 10.0, 20.0]))
    assert sail.force(rs, ss.AU_M).shape == (3, 3)
    assert sail.moment(rs, ss.AU_M).shape == (3, 3)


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
