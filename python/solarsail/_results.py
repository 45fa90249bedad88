"""Small typed result classes returned by the native module.

Each result is read-only; its fields are attributes (``res.alpha``) and, as the dicts these
functions returned before, keys (``res["alpha"]``, ``keys()``, ``items()``, iteration over the
field names, ``**res``). Results pickle, compare equal field by field (arrays element-wise)
and have a short repr. The native module builds them by calling the class with the fields as
keywords.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar, Iterator, Literal, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

_F = npt.NDArray[np.float64]

__all__ = [
    "AttitudeResult",
    "AttitudeBatchResult",
    "TensorAttitudeResult",
    "TensorAttitudeBatchResult",
    "MissionResult",
    "MaxDotAttitude",
    "StationaryPoint",
    "OpticsDependences",
    "TensorPartials",
    "RunSummary",
    "KeplerianElements",
    "EquinoctialElements",
    "KeplerianRates",
    "EquinoctialRates",
    "Nrlmsise00Output",
]


def _field_repr(value: Any) -> str:
    if isinstance(value, np.ndarray):
        if value.size <= 9:
            body = np.array2string(value, separator=", ", precision=6, max_line_width=10_000)
            return f"array({' '.join(body.split())})"
        return f"<array shape={value.shape} dtype={value.dtype}>"
    return repr(value)


def _field_eq(a: Any, b: Any) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return bool(np.array_equal(a, b))
    return bool(a == b)


_set = object.__setattr__


class _Result(Mapping):
    """A read-only record whose fields are also its keys."""

    __slots__ = ()
    _fields: ClassVar[Tuple[str, ...]] = ()

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        cls._fields = tuple(cls.__slots__)

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        fields = self._fields
        if not args and len(kwargs) == len(fields):
            # every field by keyword, as the native module builds a record: no checks needed
            # beyond each field being there (then no other key can be)
            try:
                values = [kwargs[f] for f in fields]
            except KeyError:
                pass
            else:
                for f, v in zip(fields, values):
                    _set(self, f, v)
                return
        cls = type(self).__name__
        if len(args) > len(self._fields):
            raise TypeError(f"{cls} takes {len(self._fields)} fields, got {len(args)}")
        values = dict(zip(self._fields, args))
        for k, v in kwargs.items():
            if k not in self._fields:
                raise TypeError(f"{cls} has no field {k!r}")
            if k in values:
                raise TypeError(f"{cls} got field {k!r} twice")
            values[k] = v
        missing = [f for f in self._fields if f not in values]
        if missing:
            raise TypeError(f"{cls} is missing fields {missing}")
        for f in self._fields:
            object.__setattr__(self, f, values[f])

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"{type(self).__name__} is read-only")

    def __delattr__(self, name: str) -> None:
        raise AttributeError(f"{type(self).__name__} is read-only")

    # Mapping: the field names are the keys.
    def __getitem__(self, key: str) -> Any:
        if isinstance(key, str) and key in self._fields:
            return getattr(self, key)
        raise KeyError(key)

    def __iter__(self) -> Iterator[str]:
        return iter(self._fields)

    def __len__(self) -> int:
        return len(self._fields)

    def __contains__(self, key: object) -> bool:
        return key in self._fields

    def to_dict(self) -> dict:
        """The fields as a plain dict."""
        return {f: getattr(self, f) for f in self._fields}

    def __eq__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        return all(_field_eq(getattr(self, f), getattr(other, f)) for f in self._fields)

    __hash__ = None  # type: ignore[assignment]  # fields may be arrays

    def __repr__(self) -> str:
        body = ", ".join(f"{f}={_field_repr(getattr(self, f))}" for f in self._fields)
        return f"{type(self).__name__}({body})"

    def __reduce__(self) -> Tuple[Any, Tuple[Any, ...]]:
        return (type(self), tuple(getattr(self, f) for f in self._fields))


class AttitudeResult(_Result):
    """The constrained plate attitude (:func:`optimal_attitude`): the unit normal and the SRP +
    aerodynamic acceleration in t, n, h [m/s²], the objective (the rate's units: rad/s for
    "inclination"), the status ("optimal", "stalled", or "infeasible" with the no-drag solution
    returned as a ``fallback``), the region of Fig 12 (``branch``: "nds", "full" or
    "srp_dominated"), the subproblems solved, and the KKT residual and largest constraint
    violation (normalised units)."""

    __slots__ = ("normal_tnh", "a_tnh", "objective", "status", "fallback", "branch", "iterations",
                 "kkt_residual", "max_violation")
    normal_tnh: _F
    a_tnh: _F
    objective: float
    status: Literal["optimal", "stalled", "infeasible"]
    fallback: bool
    branch: Literal["nds", "full", "srp_dominated"]
    iterations: int
    kkt_residual: float
    max_violation: float


class AttitudeBatchResult(_Result):
    """The constrained plate attitudes of N rows (:func:`optimal_attitudes`): the fields of
    :class:`AttitudeResult` as numpy arrays, one entry per row — ``normal_tnh`` and ``a_tnh``
    (N, 3) [m/s²], ``objective``, ``kkt_residual`` and ``max_violation`` (N,) floats,
    ``status`` and ``branch`` (N,) str, ``fallback`` (N,) bool, ``iterations`` (N,) int."""

    __slots__ = ("normal_tnh", "a_tnh", "objective", "status", "fallback", "branch", "iterations",
                 "kkt_residual", "max_violation")
    normal_tnh: _F
    a_tnh: _F
    objective: _F
    status: npt.NDArray[np.str_]
    fallback: npt.NDArray[np.bool_]
    branch: npt.NDArray[np.str_]
    iterations: npt.NDArray[np.int64]
    kkt_residual: _F
    max_violation: _F


class TensorAttitudeResult(_Result):
    """The constrained attitude of a tensor sail (:func:`optimal_attitude_tensor`): the rotation
    body → t, n, h (3 × 3), the body +z axis and the SRP + aerodynamic acceleration in t, n, h
    [m/s²], the objective (the rate's units), the status ("optimal", "stalled", or "infeasible"
    with the equivalent plate's no-drag solution returned as a ``fallback``), the flow regime
    (``regime``: "front" or "back", the flow meeting one side of every facet, or "band", the
    facet sum), the subproblems solved, and the KKT residual and largest constraint violation
    (normalised units)."""

    __slots__ = ("rotation", "axis_tnh", "a_tnh", "objective", "status", "fallback", "regime",
                 "iterations", "kkt_residual", "max_violation")
    rotation: _F
    axis_tnh: _F
    a_tnh: _F
    objective: float
    status: Literal["optimal", "stalled", "infeasible"]
    fallback: bool
    regime: Literal["front", "back", "band"]
    iterations: int
    kkt_residual: float
    max_violation: float


class TensorAttitudeBatchResult(_Result):
    """The constrained attitudes of a tensor sail over N rows (:func:`optimal_attitudes_tensor`):
    the fields of :class:`TensorAttitudeResult` as numpy arrays, one entry per row —
    ``rotation`` (N, 3, 3), ``axis_tnh`` and ``a_tnh`` (N, 3) [m/s²], ``objective``,
    ``kkt_residual`` and ``max_violation`` (N,) floats, ``status`` and ``regime`` (N,) str,
    ``fallback`` (N,) bool, ``iterations`` (N,) int."""

    __slots__ = ("rotation", "axis_tnh", "a_tnh", "objective", "status", "fallback", "regime",
                 "iterations", "kkt_residual", "max_violation")
    rotation: _F
    axis_tnh: _F
    a_tnh: _F
    objective: _F
    status: _F
    fallback: _F
    regime: _F
    iterations: _F
    kkt_residual: _F
    max_violation: _F


class MissionResult(_Result):
    """A LEO mission's run (:meth:`Mission.run`): the time series at the output cadence [s, m,
    rad] as numpy arrays; in the full mode also the SRP + aerodynamic acceleration in t, n, h
    [m/s²] ((n, 3)), the plate normal's angles α_N, β_N in t, n, h [rad] (eq 3) and the law's
    active region at each sample (its name, or "" for a law without regions) — each None in
    the orbit-averaged mode; and the summary: law, end ("completed",
    "impact", "interrupted", "step_budget"), final_t_s, delta_i_rad, delta_a_m, final_e,
    min_perigee_altitude_m, min_perigee_t_s, impact_t_s (None without an impact), switches,
    evaluations, steps, rejected_steps, region_shares (share of the sampled time in each region)."""

    __slots__ = (
        "t",
        "a",
        "e",
        "i",
        "raan",
        "argp",
        "perigee_altitude",
        "acceleration_tnh",
        "normal_alpha",
        "normal_beta",
        "region",
        "summary",
    )
    t: _F
    a: _F
    e: _F
    i: _F
    raan: _F
    argp: _F
    perigee_altitude: _F
    acceleration_tnh: Optional[_F]
    normal_alpha: Optional[_F]
    normal_beta: Optional[_F]
    region: Optional[npt.NDArray[np.str_]]
    summary: dict

    def to_csv(self, path: Any) -> None:
        """Writes the time series to ``path`` as CSV: one row a sample, the header naming each
        column with its unit (t_s, a_m, e, i_rad, raan_rad, argp_rad, perigee_altitude_m, and
        a_t_m_s2, a_n_m_s2, a_h_m_s2 in the full mode); numbers written to round-trip."""
        from ._mission_file import write_csv

        write_csv(self, path)

    def to_parquet(self, path: Any) -> None:
        """Writes the columns of :meth:`to_csv` to ``path`` as Parquet (the summary in the
        schema metadata, keys ``summary.<name>``). Needs pyarrow: ImportError otherwise."""
        from ._mission_file import write_parquet

        write_parquet(self, path)


class MaxDotAttitude(_Result):
    """The attitude maximizing F.d (:func:`max_dot_attitude`): the Sun-to-sail unit vector in
    the body frame, the body-to-frame rotation and the maximum F.d [N]."""

    __slots__ = ("r_hat_body", "body_to_frame", "value_n")
    r_hat_body: _F
    body_to_frame: _F
    value_n: float


class StationaryPoint(_Result):
    """A stationary point of |F| (:func:`max_force_stationary_points`): the angles alpha,
    delta [rad] (eq 73), |F| at 1 AU [N] and its kind."""

    __slots__ = ("alpha", "delta", "value", "kind")
    alpha: float
    delta: float
    value: float
    kind: Literal["maximum", "minimum", "saddle"]


class OpticsDependences(_Result):
    """The linear dependences of the optics partials (eqs 96-101, :func:`optics_dependences`):
    dF/dB_b = c_b_back dF/dB_f, dF/deps_f = c_eps_front dF/dB_f, dF/deps_b = c_eps_back dF/dB_f."""

    __slots__ = ("c_b_back", "c_eps_front", "c_eps_back")
    c_b_back: float
    c_eps_front: float
    c_eps_back: float


class TensorPartials(_Result):
    """Tensor-coefficient partials of one part (eqs 81-83, :meth:`Sail.tensor_partials`); the
    first axis of each array is the force/moment component."""

    __slots__ = ("d_j1", "d_j2", "d_j3", "d_j2_unique", "d_j3_unique", "d_k2", "d_k3", "d_k3_unique", "d_l")
    d_j1: _F
    d_j2: _F
    d_j3: _F
    d_j2_unique: _F
    d_j3_unique: _F
    d_k2: _F
    d_k3: _F
    d_k3_unique: _F
    d_l: _F


class RunSummary(_Result):
    """The end of a heliocentric run (:attr:`HeliocentricRun.summary`) and its integrator
    statistics."""

    __slots__ = (
        "final_a_au",
        "final_e",
        "final_energy_km2_s2",
        "initial_energy_km2_s2",
        "final_r_au",
        "final_t_s",
        "law",
        "mass_kg",
        "days",
        "steps_accepted",
        "steps_rejected",
        "rhs_evaluations",
        "stop",
    )
    final_a_au: float
    final_e: float
    final_energy_km2_s2: float
    initial_energy_km2_s2: float
    final_r_au: float
    final_t_s: float
    law: str
    mass_kg: float
    days: float
    steps_accepted: int
    steps_rejected: int
    rhs_evaluations: int
    stop: str


class KeplerianElements(_Result):
    """Keplerian elements (:func:`keplerian_from_state`): a [m], e, and the angles [rad]
    (argp = 0 if circular, raan = 0 if equatorial)."""

    __slots__ = ("a", "e", "i", "raan", "argp", "true_anomaly", "argument_of_latitude", "mean_anomaly")
    a: float
    e: float
    i: float
    raan: float
    argp: float
    true_anomaly: float
    argument_of_latitude: float
    mean_anomaly: float


class EquinoctialElements(_Result):
    """Modified equinoctial elements (:func:`equinoctial_from_state`): p [m], f, g, h, k and
    the true longitude l [rad]; ``state_from_equinoctial(**q)`` takes them back."""

    __slots__ = ("p", "f", "g", "h", "k", "l")
    p: float
    f: float
    g: float
    h: float
    k: float
    l: float  # noqa: E741


class KeplerianRates(_Result):
    """Gauss' rates of the Keplerian elements (:func:`keplerian_rates`), per second (a in m/s);
    None where the element is undefined; perigee_radius = d(a(1 - e))/dt."""

    __slots__ = (
        "a",
        "e",
        "i",
        "raan",
        "argp",
        "true_anomaly",
        "mean_anomaly",
        "argument_of_latitude",
        "perigee_radius",
    )
    a: float
    e: float
    i: float
    raan: Optional[float]
    argp: Optional[float]
    true_anomaly: Optional[float]
    mean_anomaly: Optional[float]
    argument_of_latitude: Optional[float]
    perigee_radius: float


class EquinoctialRates(_Result):
    """Gauss' rates of the modified equinoctial elements (:func:`equinoctial_rates`), per
    second."""

    __slots__ = ("p", "f", "g", "h", "k", "l")
    p: float
    f: float
    g: float
    h: float
    k: float
    l: float  # noqa: E741


class Nrlmsise00Output(_Result):
    """Everything :meth:`Nrlmsise00.evaluate` returns: numbers for one point, arrays (N,) for
    N points; number_densities [m^-3] is (8,) or (N, 8): He, O, N2, O2, Ar, H, N, anomalous O."""

    __slots__ = (
        "density",
        "density_without_anomalous_oxygen",
        "temperature",
        "exospheric_temperature",
        "number_densities",
    )
    density: Union[float, _F]
    density_without_anomalous_oxygen: Union[float, _F]
    temperature: Union[float, _F]
    exospheric_temperature: Union[float, _F]
    number_densities: _F
