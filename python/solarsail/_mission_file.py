"""Mission files: a LEO mission (:meth:`Mission.leo_inclination`'s arguments) as a TOML
document or a dict of the same shape, and the result of a run written as CSV or Parquet.

The document is read by sail-core (``sail_core::mission::file``: one schema for the package,
the command line and the Rust fuzz target); its keys (every one optional; the defaults are
those of ``Mission.leo_inclination``)::

    schema_version = 1             # optional; 1 is the only version

    [orbit]
    altitude_m = 700e3             # circular equatorial start, m above R_EARTH_PAPER_M

    [sail]
    a0 = 2e-4                      # characteristic acceleration, m/s^2

    [law]
    name = "paper"                 # "paper", "paper_perigee", "srp_only" or "no_drag"
    attitude = "recomputed"        # or "held" (the normal held fixed in t,n,h for hold_s)
    hold_s = 60.0                  # s

    [environment]
    shadow = "off"                 # "off", "cylindrical" or "conical"
    j2 = false
    atmosphere = "exponential"     # "none" or "nrlmsise00"
    sun_longitude_deg = 0.0        # the Sun's ecliptic longitude at the start, deg
    f107 = 150.0                   # NRLMSISE-00's space weather, held constant
    f107_average = 150.0
    ap = 15.0

    [run]
    days = 365.25
    mode = "full"                  # or "averaged"
    sample_days = 1.0              # output cadence, days
    floor_altitude_m = 0.0         # the run ends as an impact at this altitude, m
    rtol = 1e-9                    # the integrator's relative tolerance, full mode
    averaged_rtol = 1e-6           # and averaged mode

A key that is not in the schema, a value of the wrong kind or out of its range raises
:class:`InvalidInputError` naming it by its dotted key (`orbit.altitude_m`).
"""

from __future__ import annotations

import csv
import os
from typing import Any, Dict, List, Tuple

import numpy as np

from . import _native
from ._errors import InvalidInputError

__all__ = ["load_mission"]

#: The largest mission file read, bytes.
MAX_FILE_BYTES = 1 << 24


def _type_name(value: Any) -> str:
    return type(value).__name__


def schema() -> List[Tuple[str, str, str, str]]:
    """The mission file's keys: (section, key, argument of ``Mission.leo_inclination``, kind)."""
    return [tuple(k) for k in _native.Mission._file_schema()]  # type: ignore[misc]


def mission_from_toml(path: Any) -> Any:
    """The mission of a TOML file of the schema (module docs): ``Mission.from_toml``."""
    if not isinstance(path, (str, os.PathLike)):
        raise InvalidInputError(f"invalid `path`: expected a path (str or os.PathLike), got {_type_name(path)}")
    raw = os.fspath(path)
    if isinstance(raw, bytes) or "\0" in raw:
        raise InvalidInputError("invalid `path`: expected a path to a TOML file, got a path with a NUL byte or bytes")
    with open(raw, "rb") as f:  # OSError (FileNotFoundError, IsADirectoryError, ...) as it is
        data = f.read(MAX_FILE_BYTES + 1)
    if len(data) > MAX_FILE_BYTES:
        raise InvalidInputError(f"invalid `path`: expected a TOML mission file of at most 16 MiB, got {raw!r}")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise InvalidInputError(f"invalid `path`: expected a TOML document (UTF-8), got {raw!r} ({e})") from None
    try:
        return _native.Mission._from_toml_text(text)
    except InvalidInputError as e:
        msg = str(e)
        if msg.startswith("invalid `path`"):  # not TOML: say which file
            msg = f"{msg} (in {raw!r})"
        raise InvalidInputError(msg) from None


def load_mission(path: Any) -> Any:
    """The :class:`Mission` of a TOML mission file (``Mission.from_toml``; the schema is in
    ``solarsail._mission_file``'s docs and the README)."""
    return mission_from_toml(path)


# --- results


COLUMNS = [
    ("t", "t_s"),
    ("a", "a_m"),
    ("e", "e"),
    ("i", "i_rad"),
    ("raan", "raan_rad"),
    ("argp", "argp_rad"),
    ("perigee_altitude", "perigee_altitude_m"),
]
ACCELERATION = ["a_t_m_s2", "a_n_m_s2", "a_h_m_s2"]
ATTITUDE = [("normal_alpha", "normal_alpha_rad"), ("normal_beta", "normal_beta_rad")]


def result_columns(result: Any) -> Dict[str, np.ndarray]:
    """The columns of a MissionResult, named with their units; the acceleration's three
    columns, the normal's angles and the region (text; for a law with regions) only in the full
    mode."""
    out = {name: np.asarray(getattr(result, field), dtype=float) for field, name in COLUMNS}
    acc = result.acceleration_tnh
    if acc is not None:
        acc = np.asarray(acc, dtype=float).reshape(-1, 3)
        for j, name in enumerate(ACCELERATION):
            out[name] = acc[:, j]
    for field, name in ATTITUDE:
        x = getattr(result, field)
        if x is not None:
            out[name] = np.asarray(x, dtype=float)
    if result.region is not None and any(result.region):  # a law with regions
        out["region"] = np.asarray(result.region, dtype=str)
    return out


def _out_path(path: Any) -> str:
    if not isinstance(path, (str, os.PathLike)):
        raise InvalidInputError(f"invalid `path`: expected a path (str or os.PathLike), got {_type_name(path)}")
    raw = os.fspath(path)
    if isinstance(raw, bytes) or "\0" in raw or raw == "":
        raise InvalidInputError("invalid `path`: expected a file path, got an empty path, bytes or a NUL byte")
    return raw


def write_csv(result: Any, path: Any) -> None:
    raw = _out_path(path)
    cols = result_columns(result)
    with open(raw, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(list(cols))
        for row in zip(*cols.values()):
            w.writerow([x if isinstance(x, str) else repr(float(x)) for x in row])


def write_parquet(result: Any, path: Any) -> None:
    raw = _out_path(path)
    try:
        import pyarrow as pa  # type: ignore[import-not-found]
        import pyarrow.parquet as pq  # type: ignore[import-not-found]
    except ImportError:
        raise ImportError("MissionResult.to_parquet needs pyarrow (pip install pyarrow); to_csv needs nothing") from None
    cols = result_columns(result)
    meta = {k: str(v) for k, v in result.summary.items()}
    table = pa.table(cols).replace_schema_metadata({f"summary.{k}": v for k, v in meta.items()})
    pq.write_table(table, raw)
