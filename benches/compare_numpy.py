"""What the tensor model buys from Python: solarsail against numpy for the force on a meshed
sail, per Sun direction.

- numpy facet sum: eqs 1-2 vectorized over the facets of a 10^4-facet mesh (one direction
  at a time, as a simulator would call it);
- numpy tensors: eq 10 with np.einsum on the same mesh's tensors;
- solarsail: Sail.force for one direction, and for a batch of directions in one call.

    python benches/compare_numpy.py          # prints a table; nothing is asserted
"""

from __future__ import annotations

import timeit

import numpy as np

import solarsail as ss


def mesh(n_edge: int = 132, n_radial: int = 10):
    """The four-quadrant sail as a triangle mesh (the same construction as the Rust benches)."""
    h, d = 50.0, 4.0
    rad = (h * h + d * d) / (2 * d)
    ys = np.linspace(-h, h, n_edge + 1)
    ts = np.linspace(0.0, 1.0, n_radial + 1)
    quad = np.array([[-h * t, y * t, t * ((rad - d) - np.sqrt(rad * rad - y * y))] for y in ys for t in ts])
    idx = lambda i, j: i * (n_radial + 1) + j
    tris = []
    for i in range(n_edge):
        for j in range(n_radial):
            for t in ((idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)), (idx(i, j), idx(i + 1, j + 1), idx(i, j + 1))):
                p = quad[list(t)]
                if np.linalg.norm(np.cross(p[1] - p[0], p[2] - p[0])) > 1e-9:
                    tris.append(t)
    tris = np.array(tris)
    verts, faces = [], []
    for k in range(4):
        c, s = np.cos(k * np.pi / 2), np.sin(k * np.pi / 2)
        rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])
        faces.append(tris + k * len(quad))
        verts.append(quad @ rot.T)
    return np.vstack(verts), np.vstack(faces)


def main() -> None:
    opt = ss.Optics(rho=0.9, s=1.0, b_front=0.8, b_back=0.5, eps_front=0.05, eps_back=0.3)
    v, f = mesh()
    t = ss.SailTensors.from_mesh(v, f)
    sail = ss.Sail(t, opt)
    p = ss.P_1AU_N_M2
    a1, a2, a3 = opt.a1, opt.a2, opt.a3
    tri = v[f]
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area = 0.5 * np.linalg.norm(cross, axis=1)
    n = cross / (2 * area[:, None])
    r = ss.sun_direction(0.3, 0.2)

    def numpy_facets():
        c = -(n @ r)
        return p * ((-(a1 * c * c + a2 * c) * area) @ n + (a3 * c * area) @ (r[None, :] - n * (n @ r)[:, None]))

    j1, j2, j3 = t.j1, t.j2, t.j3

    def numpy_tensors():
        return p * (a2 * j2 @ r - 2 * opt.rho * opt.s * np.einsum("ijk,j,k->i", j3, r, r) - a3 * (j1 @ r) * r)

    assert np.allclose(numpy_facets(), sail.force(r, ss.AU_M), rtol=1e-10)
    assert np.allclose(numpy_tensors(), sail.force(r, ss.AU_M), rtol=1e-12)
    batch = ss.sun_direction(np.linspace(0, 1.2, 10_000), np.linspace(0, 6, 10_000))

    def per_call(stmt, number):
        return min(timeit.repeat(stmt, number=number, repeat=5)) / number

    rows = [
        (f"numpy facet sum ({len(f)} facets), 1 direction", per_call(numpy_facets, 200)),
        ("numpy einsum on the tensors, 1 direction", per_call(numpy_tensors, 2000)),
        ("solarsail Sail.force, 1 direction", per_call(lambda: sail.force(r, ss.AU_M), 20000)),
        ("solarsail Sail.force, batch of 10^4, per direction", per_call(lambda: sail.force(batch, ss.AU_M), 20) / 1e4),
    ]
    print(f"{'method':<55} {'time per direction':>20}")
    for name, sec in rows:
        print(f"{name:<55} {sec * 1e6:17.3f} us")
    print(f"facet sum / solarsail batch: {rows[0][1] / rows[3][1]:.0f}x")


if __name__ == "__main__":
    main()
