"""solarsail: solar-sail force and moment from the generalized tensor model.

Conventions (the same as the Rust crate ``sail-core``):

* SI units everywhere (m, m^2, N, N m, N/m^2); angles in radians.
* Body frame: the nominal sail plane is x-y, the Sun is on the +z side at zero sun angle.
* ``n`` is the unit normal of the sun-facing side; a triangle (v0, v1, v2) has normal
  (v1 - v0) x (v2 - v0), so counter-clockwise winding seen from the Sun faces the Sun.
* ``r_hat`` is the unit vector from the Sun to the sail in the body frame; a facet is lit iff
  n . r_hat < 0. With the paper's angles, r_hat = (-cos d sin a, -sin d sin a, -cos a).
* Vectors are numpy arrays of shape (3,) or (N, 3); lists and integer arrays are accepted.
* Bad input raises :class:`InvalidInputError` (a ``ValueError``) naming the argument.
"""

from __future__ import annotations


import numpy as np

from ._native import (
    AU_M,
    MU_SUN_M3_S2,
    P_1AU_N_M2,
    R_SUN_M,
    CentresOfPressure,
    InvalidInputError,
    HeliocentricRun,
    MeshFileError,
    ModelValidityError,
    NumericalError,
    Optics,
    Sail,
    SailTensors,
    SolarPressure,
    __version__,
    energy_law_cubic,
    heliocentric_run,
    max_dot_attitude,
    max_energy_alpha,
    max_force_attitude,
    max_force_stationary_points,
    optics_dependences,
    optics_rank,
    planar_attitude,
    ETA_PAPER,
    J2_EARTH,
    MU_EARTH,
    MU_EARTH_PAPER,
    OBLIQUITY_PAPER_RAD,
    OMEGA_EARTH_RAD_S,
    R_EARTH_M,
    R_EARTH_PAPER_M,
    TROPICAL_YEAR_S,
    ExponentialAtmosphere,
    FlatPlate,
    Nrlmsise00,
    aero_force_moment,
    aero_only_optimum,
    angles_from_normal,
    equinoctial_from_state,
    equinoctial_rates,
    j2_acceleration,
    julian_date,
    keplerian_from_state,
    keplerian_rates,
    low_precision_sun,
    no_drag_solution,
    normal_from_angles,
    paper_sun_direction,
    relative_velocity,
    rth_frame,
    shadow_conical,
    shadow_cylindrical,
    srp_only_optimum,
    state_from_equinoctial,
    state_from_keplerian,
    sun_tnh,
    tnh_frame,
)
from .parametric import parametric_tensors

__all__ = [
    "AU_M",
    "MU_SUN_M3_S2",
    "P_1AU_N_M2",
    "R_SUN_M",
    "CentresOfPressure",
    "HeliocentricRun",
    "InvalidInputError",
    "MeshFileError",
    "ModelValidityError",
    "NumericalError",
    "Optics",
    "Sail",
    "SailTensors",
    "SolarPressure",
    "__version__",
    "energy_law_cubic",
    "heliocentric_run",
    "max_dot_attitude",
    "max_energy_alpha",
    "max_force_attitude",
    "max_force_stationary_points",
    "optics_dependences",
    "optics_rank",
    "planar_attitude",
    "parametric_tensors",
    "sun_direction",
    "ETA_PAPER",
    "J2_EARTH",
    "MU_EARTH",
    "MU_EARTH_PAPER",
    "OBLIQUITY_PAPER_RAD",
    "OMEGA_EARTH_RAD_S",
    "R_EARTH_M",
    "R_EARTH_PAPER_M",
    "TROPICAL_YEAR_S",
    "ExponentialAtmosphere",
    "FlatPlate",
    "Nrlmsise00",
    "aero_force_moment",
    "aero_only_optimum",
    "angles_from_normal",
    "equinoctial_from_state",
    "equinoctial_rates",
    "j2_acceleration",
    "julian_date",
    "keplerian_from_state",
    "keplerian_rates",
    "low_precision_sun",
    "no_drag_solution",
    "normal_from_angles",
    "paper_sun_direction",
    "relative_velocity",
    "rth_frame",
    "shadow_conical",
    "shadow_cylindrical",
    "srp_only_optimum",
    "state_from_equinoctial",
    "state_from_keplerian",
    "sun_tnh",
    "tnh_frame",
]


def sun_direction(alpha, delta=0.0):
    """Unit Sun-to-sail vector r_hat in the body frame from the sun-line angle ``alpha`` and
    the cone angle ``delta`` (radians, eq 73): (-cos d sin a, -sin d sin a, -cos a).

    Scalars give shape (3,); arrays broadcast and give shape (N, 3).
    """
    a = np.asarray(alpha, dtype=float)
    d = np.asarray(delta, dtype=float)
    if not (np.all(np.isfinite(a)) and np.all(np.isfinite(d))):
        raise InvalidInputError("invalid `alpha`/`delta`: expected finite angles in radians")
    a, d = np.broadcast_arrays(a, d)
    out = np.stack([-np.cos(d) * np.sin(a), -np.sin(d) * np.sin(a), -np.cos(a)], axis=-1)
    return out.reshape(3) if out.ndim == 1 else out.reshape(-1, 3)


