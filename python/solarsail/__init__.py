"""solarsail: solar-sail force and moment from the generalized tensor model.

Conventions (the same as the Rust crate ``sail-core``):

* SI units everywhere (m, m^2, N, N m, N/m^2); angles in radians.
* Body frame: the nominal sail plane is x-y, the Sun is on the +z side at zero sun angle.
* ``n`` is the unit normal of the sun-facing side; a triangle (v0, v1, v2) has normal
  (v1 - v0) x (v2 - v0), so counter-clockwise winding seen from the Sun faces the Sun.
* ``r_hat`` is the unit vector from the Sun to the sail in the body frame; a facet is lit iff
  n . r_hat < 0. With the paper's angles, r_hat = (-cos d sin a, -sin d sin a, -cos a).
* Vectors are numpy arrays of shape (3,) or (N, 3); lists and integer arrays are accepted.
* Bad input raises :class:`InvalidInputError` (a ``ValueError``) naming the argument; every
  exception of the package is a :class:`SolarsailError`.
* Results with several fields (e.g. :func:`max_dot_attitude`) are small read-only classes whose
  fields read as attributes and as keys: ``res.value_n == res["value_n"]``.
"""

from __future__ import annotations


import numpy as np

from . import _mission_file, _native, _results, _tensor_file
from ._native import *  # noqa: F401,F403  (the names in _native.__all__, __version__ too)
from ._results import *  # noqa: F401,F403  (the result classes)
from ._mission_file import load_mission as load_mission
from ._sweep import sweep as sweep
from .parametric import parametric_tensors as parametric_tensors
from ._studies import PAPER_TABLE1 as PAPER_TABLE1, table1 as table1

# The exported names: the native module's (pyo3 lists every class, function and constant the
# binding registers in `_native.__all__`), the result classes and the pure-Python helpers.
__all__ = ["load_mission", "parametric_tensors", "sun_direction", "sweep", "table1", "PAPER_TABLE1"]
__all__ += _native.__all__
__all__ += _results.__all__

# Mission files (solarsail._mission_file): the file read in Python, the document in Rust.
_native.Mission.from_toml = staticmethod(_mission_file.mission_from_toml)
# Tensor files (solarsail._tensor_file): the pickle state as a JSON file.
_native.SailTensors.save = _tensor_file.save
_native.SailTensors.load = staticmethod(_tensor_file.load)


def sun_direction(alpha, delta=0.0):
    """Unit Sun-to-sail vector r_hat in the body frame from the sun-line angle ``alpha`` and
    the cone angle ``delta`` (radians, eq 73): (-cos d sin a, -sin d sin a, -cos a).

    Scalars give shape (3,); arrays broadcast and give shape (N, 3).
    """
    for name, x in (("alpha", alpha), ("delta", delta)):
        if np.iscomplexobj(x):
            raise InvalidInputError(f"invalid `{name}`: expected real angles in radians, got complex numbers")
    a = np.asarray(alpha, dtype=float)
    d = np.asarray(delta, dtype=float)
    if not (np.all(np.isfinite(a)) and np.all(np.isfinite(d))):
        raise InvalidInputError("invalid `alpha`/`delta`: expected finite angles in radians")
    a, d = np.broadcast_arrays(a, d)
    out = np.stack([-np.cos(d) * np.sin(a), -np.sin(d) * np.sin(a), -np.cos(a)], axis=-1)
    return out.reshape(3) if out.ndim == 1 else out.reshape(-1, 3)


