"""Partial derivatives through the wheel against central differences."""

import numpy as np
import pytest

import solarsail as ss


@pytest.fixture
def sail(optics):
    t = ss.SailTensors.quadrant(side=100.0, billow=0.04).about([-10.0, 3.0, 1.0])
    return ss.Sail(t, optics, ss.SolarPressure.finite_disk())


def fd(f, x, h):
    return (f(x + h) - f(x - h)) / (2 * h)


def test_force_and_moment_jacobians(sail):
    r = ss.sun_direction(0.4, 0.3)
    jf = sail.force_jacobian(r, ss.AU_M)
    jm = sail.moment_jacobian(r, ss.AU_M)
    assert jf.shape == (3, 3) and jm.shape == (3, 3)
    h = 1e-6
    for k in range(3):
        e = np.zeros(3)
        e[k] = h
        cf = (sail.force(r + e, ss.AU_M) - sail.force(r - e, ss.AU_M)) / (2 * h)
        cm = (sail.moment(r + e, ss.AU_M) - sail.moment(r - e, ss.AU_M)) / (2 * h)
        np.testing.assert_allclose(jf[:, k], cf, atol=1e-8 * np.abs(jf).max())
        np.testing.assert_allclose(jm[:, k], cm, atol=1e-8 * np.abs(jm).max())
    np.testing.assert_allclose(jf @ r, 0, atol=1e-14 * np.abs(jf).max())  # projected
    batch = sail.force_jacobian(np.stack([r, r]), ss.AU_M)
    assert batch.shape == (2, 3, 3) and np.array_equal(batch[1], jf)


def test_optics_jacobian_columns(sail, optics):
    r = ss.sun_direction(0.5, -0.2)
    j = sail.force_optics_jacobian(r, ss.AU_M)
    assert j.shape == (3, 6)
    names = ["rho", "s", "b_front", "b_back", "eps_front", "eps_back"]
    base = {n: getattr(optics, n) for n in names}
    t = sail.parts[0][0]
    h = 1e-6
    for k, n in enumerate(names):
        kw_p, kw_m = dict(base), dict(base)
        kw_p[n] += h
        kw_m[n] -= h
        if kw_p[n] > 1 and n in ("rho", "s"):  # one-sided at the bound
            kw_p[n] = base[n]
            kw_m[n] = base[n] - 2 * h
        fp = ss.Sail(t, ss.Optics(**kw_p), sail.pressure).force(r, ss.AU_M)
        fm = ss.Sail(t, ss.Optics(**kw_m), sail.pressure).force(r, ss.AU_M)
        np.testing.assert_allclose(j[:, k], (fp - fm) / (kw_p[n] - kw_m[n]), atol=2e-6 * np.abs(j).max(), err_msg=n)
    assert ss.optics_rank(j) == 2
    c = ss.optics_dependences(optics)
    np.testing.assert_allclose(j[:, 3], c["c_b_back"] * j[:, 2], atol=1e-12 * np.abs(j).max())
    np.testing.assert_allclose(j[:, 4], c["c_eps_front"] * j[:, 2], atol=1e-12 * np.abs(j).max())
    np.testing.assert_allclose(j[:, 5], c["c_eps_back"] * j[:, 2], atol=1e-12 * np.abs(j).max())
    jm = sail.moment_optics_jacobian(r, ss.AU_M)
    assert jm.shape == (3, 6)


def test_angle_distance_tensor_and_centre_partials(sail):
    a, d = 0.4, 0.3
    fa, fdl, ma, md = sail.angle_partials(a, d, ss.AU_M)
    h = 1e-6
    np.testing.assert_allclose(fa, fd(lambda x: sail.force(ss.sun_direction(x, d), ss.AU_M), a, h), atol=1e-9 * np.abs(fa).max())
    np.testing.assert_allclose(md, fd(lambda x: sail.moment(ss.sun_direction(a, x), ss.AU_M), d, h), atol=1e-9 * np.abs(md).max())
    r = ss.sun_direction(a, d)
    dfr, dmr = sail.distance_partials(r, 0.5 * ss.AU_M)
    hh = 1e-5 * 0.5 * ss.AU_M
    np.testing.assert_allclose(dfr, fd(lambda x: sail.force(r, x), 0.5 * ss.AU_M, hh), rtol=1e-7)
    tp = sail.tensor_partials(r, ss.AU_M)
    assert tp["d_j3"].shape == (3, 3, 3, 3) and tp["d_j3_unique"].shape == (3, 10) and tp["d_k3_unique"].shape == (3, 18)
    # linear model: F = sum dF/dJ * J over every tensor
    t = sail.parts[0][0]
    f = (
        np.einsum("ik,k->i", tp["d_j1"], t.j1)
        + np.einsum("ikl,kl->i", tp["d_j2"], t.j2)
        + np.einsum("iklm,klm->i", tp["d_j3"], t.j3)
    )
    np.testing.assert_allclose(f, sail.force(r, ss.AU_M), rtol=1e-12)
    m = (
        np.einsum("ikl,kl->i", tp["d_k2"], t.k2)
        + np.einsum("iklm,klm->i", tp["d_k3"], t.k3)
        + np.einsum("ikl,kl->i", tp["d_l"], t.l)
    )
    np.testing.assert_allclose(m, sail.moment(r, ss.AU_M), rtol=1e-12)
    d2, d3, dl = sail.centre_partials(r, ss.AU_M)
    assert d2.shape == d3.shape == dl.shape == (3, 3)
    with pytest.raises(ss.InvalidInputError, match="part"):
        sail.tensor_partials(r, ss.AU_M, part=3)
