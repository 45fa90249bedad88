"""Tensors of any smooth parametric surface x(u, v) by Gauss-Legendre quadrature, vectorized.

The sun-facing normal is dx/du x dx/dv normalised (choose the parameter order so that it faces
the Sun); the area element is its length. The quadrature nodes become weighted samples for
:meth:`SailTensors.from_facets` (with ``exact=False``), so the facet-sum fallback and the
validity test work on them as on any sail.
"""

from __future__ import annotations

from typing import Callable, Optional, SupportsIndex, Tuple

import numpy as np

from ._native import InvalidInputError, SailTensors, _quadrature_nodes

Surface = Callable[[np.ndarray, np.ndarray], np.ndarray]

#: Largest coordinate of a surface point, m, and the accepted total areas, m² (the core's
#: bounds on sail geometry).
MAX_COORDINATE_M = 1e7
AREA_RANGE_M2 = (1e-13, 1e15)


def _range(r, name: str) -> Tuple[float, float]:
    """A finite parameter range (lo, hi) with hi > lo."""
    try:
        lo, hi = (float(x) for x in r)
    except (TypeError, ValueError):
        raise InvalidInputError(f"invalid `{name}`: expected a pair of numbers (lo, hi), got {r!r}") from None
    if not (np.isfinite([lo, hi]).all() and hi > lo):
        raise InvalidInputError(f"invalid `{name}`: expected a finite range with hi > lo, got {r!r}")
    return lo, hi


def _points(x, m: int, name: str) -> np.ndarray:
    """The (m, 3) finite array a user's callable returned."""
    try:
        raw = np.asarray(x)
        if raw.dtype.kind == "c":  # numpy would drop the imaginary part with a warning only
            raise InvalidInputError(f"invalid `{name}`: expected real ({m}, 3) points, got complex numbers")
        a = np.asarray(raw, dtype=float)
    except (TypeError, ValueError) as e:
        if isinstance(e, InvalidInputError):
            raise
        raise InvalidInputError(f"invalid `{name}`: expected an ({m}, 3) array of numbers") from None
    if a.shape != (m, 3) or not np.isfinite(a).all():
        raise InvalidInputError(f"invalid `{name}`: expected finite ({m}, 3) points, got shape {a.shape}")
    return a


def _fd(point: Surface, u: np.ndarray, v: np.ndarray, hu: float, hv: float):
    """Fourth-order central differences of x(u, v): error ~ h^4 x^(5), rounding ~ eps/h."""
    def d(f, h):
        return (-f(2 * h) + 8 * f(h) - 8 * f(-h) + f(-2 * h)) / (12 * h)

    xu = d(lambda h: point(u + h, v), hu)
    xv = d(lambda h: point(u, v + h), hv)
    return xu, xv


def parametric_tensors(
    point: Surface,
    u_range: Tuple[float, float],
    v_range: Tuple[float, float],
    nodes_u: SupportsIndex = 48,
    nodes_v: SupportsIndex = 48,
    tangents: Optional[Callable[[np.ndarray, np.ndarray], Tuple[np.ndarray, np.ndarray]]] = None,
) -> SailTensors:
    """Tensors (about the origin) of the surface ``point(u, v) -> (M, 3)`` over
    ``u_range x v_range`` with ``nodes_u x nodes_v`` Gauss-Legendre nodes.

    ``tangents(u, v) -> (dx/du, dx/dv)``, each (M, 3), is used when given; otherwise the
    tangents come from fourth-order finite differences (relative accuracy ~1e-11).

    ``nodes_u`` and ``nodes_v`` are integers (``operator.index``: Python or numpy ints, not
    floats) from 1 to 4096 each, at most 4194304 nodes in all (the core's quadrature bounds).

    Raises :class:`InvalidInputError` for empty ranges, node counts outside those bounds, or a
    surface that returns the wrong shape, non-finite points or a zero area element;
    ``TypeError`` for a node count that is not an integer.
    """
    (u0, u1), (v0, v1) = _range(u_range, "u_range"), _range(v_range, "v_range")
    nu, nv = _quadrature_nodes(nodes_u, nodes_v)
    xu_, wu = np.polynomial.legendre.leggauss(nu)
    xv_, wv = np.polynomial.legendre.leggauss(nv)
    u = u0 + 0.5 * (u1 - u0) * (xu_ + 1)
    v = v0 + 0.5 * (v1 - v0) * (xv_ + 1)
    uu, vv = (a.ravel() for a in np.meshgrid(u, v, indexing="ij"))
    w = np.outer(wu, wv).ravel() * 0.25 * (u1 - u0) * (v1 - v0)
    with np.errstate(all="ignore"):
        pts = _points(point(uu, vv), uu.size, "point")
        if tangents is None:
            xu, xv = (_points(t, uu.size, "point") for t in _fd(point, uu, vv, 1e-3 * (u1 - u0), 1e-3 * (v1 - v0)))
        else:
            got = tangents(uu, vv)
            if not (isinstance(got, (tuple, list)) and len(got) == 2):
                raise InvalidInputError("invalid `tangents`: expected a pair (dx/du, dx/dv) of (M, 3) arrays")
            xu, xv = (_points(t, uu.size, "tangents") for t in got)
        c = np.cross(xu, xv)
        jac = np.linalg.norm(c, axis=1)
        area = w * jac
    if not (np.isfinite(jac).all() and (jac > 0).all() and np.isfinite(area).all()):
        raise InvalidInputError("invalid `point`: the area element is zero or not finite at a quadrature node")
    if np.abs(pts).max() > MAX_COORDINATE_M:
        raise InvalidInputError(
            f"invalid `point`: expected points with coordinates within ±{MAX_COORDINATE_M:g} m, "
            f"got {np.abs(pts).max():g}"
        )
    total = float(area.sum())
    if not (AREA_RANGE_M2[0] <= total <= AREA_RANGE_M2[1]):
        raise InvalidInputError(
            f"invalid `point`: expected a surface of area in [{AREA_RANGE_M2[0]:g}, {AREA_RANGE_M2[1]:g}] m², "
            f"got {total:g}"
        )
    return SailTensors.from_facets(c / jac[:, None], area, pts, exact=False)
