"""Mission files: a LEO mission (:meth:`Mission.leo_inclination`'s arguments) as a TOML
document or a dict of the same shape, and the result of a run written as CSV or Parquet.

The schema (every key optional; the defaults are those of ``Mission.leo_inclination``)::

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
    rtol = 1e-10

A key that is not in the schema, or a value of the wrong type, raises
:class:`InvalidInputError` naming it (`orbit.altitude_m`); a value out of its range raises
the error of ``Mission.leo_inclination`` with the key's name.
"""

from __future__ import annotations

import csv
import os
import re
from typing import Any, Dict, Mapping, Tuple

import numpy as np

from . import _native
from ._errors import InvalidInputError

__all__ = ["load_mission"]

_NUMBER, _TEXT, _BOOL = "a number", "a string", "a boolean"

# section -> key -> (argument of Mission.leo_inclination, kind)
SCHEMA: Dict[str, Dict[str, Tuple[str, str]]] = {
    "orbit": {"altitude_m": ("altitude_m", _NUMBER)},
    "sail": {"a0": ("a0", _NUMBER)},
    "law": {"name": ("law", _TEXT), "attitude": ("attitude", _TEXT), "hold_s": ("hold_s", _NUMBER)},
    "environment": {
        "shadow": ("shadow", _TEXT),
        "j2": ("j2", _BOOL),
        "atmosphere": ("atmosphere", _TEXT),
        "sun_longitude_deg": ("sun_longitude_deg", _NUMBER),
        "f107": ("f107", _NUMBER),
        "f107_average": ("f107_average", _NUMBER),
        "ap": ("ap", _NUMBER),
    },
    "run": {
        "days": ("days", _NUMBER),
        "mode": ("mode", _TEXT),
        "sample_days": ("sample_days", _NUMBER),
        "floor_altitude_m": ("floor_altitude_m", _NUMBER),
        "rtol": ("rtol", _NUMBER),
    },
}
_KEY_OF = {arg: f"{section}.{key}" for section, keys in SCHEMA.items() for key, (arg, _) in keys.items()}


def _type_name(value: Any) -> str:
    return type(value).__name__


def _checked(key: str, value: Any, kind: str) -> Any:
    if kind == _NUMBER:
        ok = isinstance(value, (int, float)) and not isinstance(value, bool)
        if not ok:
            _wrong(key, kind, value)
        try:
            return float(value)
        except OverflowError:
            raise InvalidInputError(f"invalid `{key}`: expected a number that fits a float, got {value!r}") from None
    if kind == _TEXT:
        return value if isinstance(value, str) else _wrong(key, kind, value)
    return value if isinstance(value, bool) else _wrong(key, kind, value)


def _wrong(key: str, kind: str, value: Any) -> Any:
    raise InvalidInputError(f"invalid `{key}`: expected {kind}, got {value!r} ({_type_name(value)})")


def _renamed(e: InvalidInputError) -> InvalidInputError:
    """The error of Mission.leo_inclination with its argument named as the file's key."""
    msg = re.sub(r"`([A-Za-z_0-9]+)`", lambda m: f"`{_KEY_OF.get(m.group(1), m.group(1))}`", str(e))
    return InvalidInputError(msg)


def arguments(d: Any) -> Dict[str, Any]:
    """The keyword arguments of ``Mission.leo_inclination`` that the document ``d`` gives."""
    if not isinstance(d, Mapping):
        raise InvalidInputError(f"invalid `d`: expected a dict of sections {sorted(SCHEMA)}, got {_type_name(d)}")
    out: Dict[str, Any] = {}
    for section, body in d.items():
        if section == "schema_version":
            if isinstance(body, bool) or body != 1:
                raise InvalidInputError(f"invalid `schema_version`: expected 1, got {body!r}")
            continue
        if section not in SCHEMA:
            known = ", ".join(["schema_version", *SCHEMA])
            raise InvalidInputError(f"invalid `{section}`: expected one of the sections {known}, got an unknown key")
        if not isinstance(body, Mapping):
            raise InvalidInputError(f"invalid `{section}`: expected a table of keys, got {_type_name(body)}")
        keys = SCHEMA[section]
        for key, value in body.items():
            if key not in keys:
                raise InvalidInputError(
                    f"invalid `{section}.{key}`: expected one of the keys {', '.join(keys)}, got an unknown key"
                )
            arg, kind = keys[key]
            out[arg] = _checked(f"{section}.{key}", value, kind)
    return out


def mission_from_dict(d: Any) -> Any:
    """The mission of a document of the schema (module docs): ``Mission.from_dict``."""
    kwargs = arguments(d)
    try:
        return _native.Mission.leo_inclination(**kwargs)
    except InvalidInputError as e:
        raise _renamed(e) from None


def _toml_loads(text: str) -> Any:
    try:
        import tomllib  # Python >= 3.11
    except ImportError:
        try:
            import tomli as tomllib  # type: ignore[no-redef]
        except ImportError:
            raise ImportError(
                "reading a TOML mission file needs Python >= 3.11 (tomllib) or the package tomli "
                "(pip install tomli)"
            ) from None
    return tomllib.loads(text)


def mission_from_toml(path: Any) -> Any:
    """The mission of a TOML file of the schema (module docs): ``Mission.from_toml``."""
    if not isinstance(path, (str, os.PathLike)):
        raise InvalidInputError(f"invalid `path`: expected a path (str or os.PathLike), got {_type_name(path)}")
    raw = os.fspath(path)
    if isinstance(raw, bytes) or "\0" in raw:
        raise InvalidInputError("invalid `path`: expected a path to a TOML file, got a path with a NUL byte or bytes")
    with open(raw, "rb") as f:  # OSError (FileNotFoundError, IsADirectoryError, ...) as it is
        data = f.read((1 << 24) + 1)
    if len(data) > 1 << 24:
        raise InvalidInputError(f"invalid `path`: expected a TOML mission file of at most 16 MiB, got {raw!r}")
    try:
        text = data.decode("utf-8")
        doc = _toml_loads(text)
    except (UnicodeDecodeError, ValueError) as e:  # tomllib.TOMLDecodeError is a ValueError
        raise InvalidInputError(f"invalid `path`: expected a TOML document, got {raw!r} ({e})") from None
    return mission_from_dict(doc)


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
