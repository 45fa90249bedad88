import numpy as np
import pytest

import solarsail as ss


@pytest.fixture
def optics():
    return ss.Optics(rho=0.9, s=1.0, b_front=0.8, b_back=0.5, eps_front=0.05, eps_back=0.3)


def random_soup(rng, n=30, max_tilt_deg=50.0):
    """A triangle soup whose normals are within max_tilt of +z (counter-clockwise from +z)."""
    verts, tris = [], []
    while len(tris) < n:
        p = rng.uniform(-20, 20, size=(3, 3))
        nrm = np.cross(p[1] - p[0], p[2] - p[0])
        if np.linalg.norm(nrm) < 1.0:
            continue
        if nrm[2] < 0:
            p = p[[0, 2, 1]]
            nrm = -nrm
        if np.degrees(np.arccos(nrm[2] / np.linalg.norm(nrm))) > max_tilt_deg:
            continue
        base = len(verts)
        verts.extend(p)
        tris.append([base, base + 1, base + 2])
    return np.array(verts), np.array(tris)


def facet_sum(vertices, triangles, opt, r_hat, pressure):
    """Independent numpy evaluation of eqs 1-2 per facet (and the moment about the origin)."""
    v = vertices[triangles]
    cross = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
    area = 0.5 * np.linalg.norm(cross, axis=1)
    n = cross / (2 * area[:, None])
    c = v.mean(axis=1)
    r = np.asarray(r_hat, float) / np.linalg.norm(r_hat)
    a1 = 1 + opt.rho * opt.s
    a3 = 1 - opt.rho * opt.s
    a2 = opt.b_front * (1 - opt.s) * opt.rho + (1 - opt.rho) * (
        opt.eps_front * opt.b_front - opt.eps_back * opt.b_back
    ) / (opt.eps_front + opt.eps_back)
    cos_a = -(n @ r)
    assert np.all(cos_a > 0), "reference only for fully lit meshes"
    t_dir = r[None, :] - n * (n @ r)[:, None]  # sin(alpha) t_hat
    df = (-(a1 * cos_a**2 + a2 * cos_a) * area)[:, None] * n + (a3 * cos_a * area)[:, None] * t_dir
    return pressure * df.sum(axis=0), pressure * np.cross(c, df).sum(axis=0)
