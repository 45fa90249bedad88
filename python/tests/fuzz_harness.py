"""Generated-input ("hardening") harness for the whole public Python API of solarsail.

Shared by python/tests/test_generated_inputs.py and scripts/fuzz_python.py (the
long run). Three parts:

* Recipes. A call is described by plain, picklable data, so that it can be sent to another
  process and printed as a reproducer:
  ``("call", target, receiver, args, kwargs)``: ``target`` is a public name ("julian_date",
  "SailTensors.flat_plate", "Sail.force": a method, called on ``receiver``) or a helper of this
  module ("h:rebuild"); receiver, args and kwargs may hold nested recipes, which run first.
  ``("np", fn, args)`` is a numpy array built in the worker (``np.full((10**6, 3), 1.0)``),
  ``("file", kind)`` a crafted mesh file, ``("fn", name)`` a function of this module (the
  surfaces given to ``parametric_tensors``).
* Isolation. Every call runs in a worker process (a persistent pool; a worker that dies or
  hangs is killed and replaced) under RLIMIT_AS = 2 GiB and a wall-clock bound (10 s per
  request), so an abort, a segfault, a hang or an out-of-memory is caught and named: before
  each call the worker writes the call's reproducer to its stderr, and the parent reads the
  last unfinished one when the worker dies or is killed.
* The rules, checked in the worker for every call, nested or not (:func:`judge_exception`,
  :func:`check_result`): no BaseException that is not an Exception (pyo3's PanicException);
  a raised error is a ValueError (or TypeError, or OSError); a ValueError of the package names
  one of the call's parameters in backticks (`r_hat`, `r_hat[3]`; a ModelValidityError or a
  MeshFileError may name it bare or quote the path); no non-finite number anywhere in a result
  (tuples, lists, arrays, result records, the properties of returned objects); a complex
  argument with a non-zero imaginary part is refused, not cast; returned objects pickle and
  come back equal; a SailTensors has area >= 0 and an Optics emissivities in [0, 1].
"""

from __future__ import annotations

import ast
import inspect
import io
import json
import math
import os
import pickle
import re
import selectors
import signal
import struct
import subprocess
import sys
import tempfile
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Optional

import numpy as np

HERE = Path(__file__).resolve().parent
CALL_TIMEOUT_S = 10.0
MEMORY_CAP_BYTES = 2 << 30

# ---------------------------------------------------------------------------------------------
# Recipes and their rendering as Python source
# ---------------------------------------------------------------------------------------------


def call(target: str, *args: Any, recv: Any = None, **kwargs: Any) -> tuple:
    return ("call", target, recv, tuple(args), dict(kwargs))


def lazy(fn: str, *args: Any) -> tuple:
    return ("np", fn, tuple(args))


def is_recipe(x: Any) -> bool:
    return type(x) is tuple and len(x) >= 2 and isinstance(x[0], str) and x[0] in ("call", "np", "file", "fn")


def _render_float(x: float) -> str:
    if math.isnan(x):
        return "float('nan')"
    if math.isinf(x):
        return "float('inf')" if x > 0 else "-float('inf')"
    return repr(float(x))


def _render_complex(z: complex) -> str:
    return f"complex({_render_float(z.real)}, {_render_float(z.imag)})"


def render(x: Any, limit: int = 400) -> str:
    """Python source that rebuilds ``x`` (with ``import numpy as np, solarsail as ss`` and this
    module imported as ``fuzz_harness``)."""
    s = _render(x)
    return s if len(s) <= limit * 4 else s[: limit * 4] + " ...<cut>"


def _render(x: Any) -> str:
    if is_recipe(x):
        kind = x[0]
        if kind == "call":
            _, target, recv, args, kwargs = x
            parts = [_render(a) for a in args] + [f"{k}={_render(v)}" for k, v in kwargs.items()]
            inner = ", ".join(parts)
            if target.startswith("h:"):
                return f"fuzz_harness.{target[2:]}({inner})"
            if target.startswith("pickle:"):  # the pickle of the base object, fields changed, unpickled
                return f"fuzz_harness.rebuild({inner})"
            if recv is not None:
                return f"{_render(recv)}.{target.split('.', 1)[1]}({inner})"
            return f"ss.{target}({inner})"
        if kind == "np":
            return f"np.{x[1]}({', '.join(_render(a) for a in x[2])})"
        if kind == "file":
            return f"fuzz_harness.crafted_file({x[1]!r})"
        if kind == "fn":
            return f"fuzz_harness.{x[1]}"
    if isinstance(x, bool) or x is None:
        return repr(x)
    if isinstance(x, np.ndarray):
        return _render_array(x)
    if isinstance(x, np.generic):
        return f"np.{type(x).__name__}({_render(x.item())})"
    if isinstance(x, float):
        return _render_float(x)
    if isinstance(x, complex):
        return _render_complex(x)
    if isinstance(x, (int, str, bytes)):
        return repr(x)
    if isinstance(x, list):
        return "[" + ", ".join(_render(v) for v in x) + "]"
    if isinstance(x, tuple):
        body = ", ".join(_render(v) for v in x)
        return f"({body},)" if len(x) == 1 else f"({body})"
    if isinstance(x, dict):
        return "{" + ", ".join(f"{_render(k)}: {_render(v)}" for k, v in x.items()) + "}"
    if isinstance(x, Path):
        return f"pathlib.Path({str(x)!r})"
    if type(x) is object:
        return "object()"
    return f"<{type(x).__name__}>"


def _render_array(a: np.ndarray) -> str:
    if a.size > 64:
        return f"<array shape={a.shape} dtype={a.dtype}>"

    def rec(v: Any) -> str:
        if isinstance(v, list):
            return "[" + ", ".join(rec(e) for e in v) + "]"
        return _render(v)

    body = rec(a.tolist())
    return f"np.array({body}, dtype={str(a.dtype)!r})" if a.dtype != object else f"np.array({body}, dtype=object)"


# ---------------------------------------------------------------------------------------------
# Crafted files and helper functions (run in the worker; importable for reproducers)
# ---------------------------------------------------------------------------------------------

_FILE_DIR: Optional[Path] = None

_TINY_OBJ = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0.1\nf 1 2 3\nf 2 4 3\n"


def _stl_binary(tris: list, count: Optional[int] = None) -> bytes:
    out = io.BytesIO()
    out.write(b"solid-less binary header".ljust(80, b" "))
    out.write(struct.pack("<I", len(tris) if count is None else count))
    for t in tris:
        out.write(struct.pack("<3f", 0.0, 0.0, 1.0))
        for v in t:
            out.write(struct.pack("<3f", *v))
        out.write(b"\0\0")
    return out.getvalue()


_TRI = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]

FILES: dict = {
    "valid_obj": _TINY_OBJ.encode(),
    "valid_stl_ascii": (
        b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
        b"endloop\nendfacet\nendsolid t\n"
    ),
    "valid_stl_binary": _stl_binary([_TRI, [(1.0, 0.0, 0.0), (1.0, 1.0, 0.0), (0.0, 1.0, 0.0)]]),
    "empty": b"",
    "garbage": bytes(range(256)) * 8,
    "obj_no_faces": b"v 0 0 0\nv 1 0 0\nv 0 1 0\n",
    "obj_bad_index": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n",
    "obj_zero_index": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
    "obj_negative_index": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -3\n",
    "obj_huge_index": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 18446744073709551617\n",
    "obj_nan_vertex": b"v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
    "obj_inf_vertex": b"v 1e400 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
    "obj_huge_vertex": b"v 1e300 0 0\nv -1e300 1e300 0\nv 0 1 1e300\nf 1 2 3\n",
    "obj_degenerate": b"v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n",
    "obj_text": b"this is not a mesh\n\xff\xfe\x00 v f\n",
    "obj_two_vertex_face": b"v 0 0 0\nv 1 0 0\nf 1 2\n",
    "obj_polygon": b"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n",
    "stl_huge_count": _stl_binary([_TRI], count=2**32 - 1),
    "stl_truncated": _stl_binary([_TRI, _TRI])[:120],
    "stl_nan": _stl_binary([[(float("nan"), 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]]),
    "stl_ascii_bad": b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0\nendloop\nendfacet\n",
    "stl_ascii_unterminated": b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n",
}


# TOML mission files (Mission.from_toml, load_mission)
FILES.update({
    "toml_valid": b'[orbit]\naltitude_m = 650e3\n[sail]\na0 = 2e-4\n[law]\nname = "srp_only"\n[run]\ndays = 0.02\n',
    "toml_full": (b'schema_version = 1\n[orbit]\naltitude_m = 700e3\n[sail]\na0 = 3e-4\n[law]\nname = "paper"\n'
                  b'attitude = "held"\nhold_s = 120\n[environment]\nshadow = "conical"\nj2 = true\natmosphere = "none"\n'
                  b'[run]\ndays = 0.5\nmode = "averaged"\nsample_days = 0.1\nfloor_altitude_m = 1e5\nrtol = 1e-9\n'),
    "toml_empty": b"",
    "toml_unknown_key": b"[orbit]\naltitude = 700e3\n",
    "toml_unknown_section": b"[vehicle]\nmass = 3\n",
    "toml_wrong_type": b'[orbit]\naltitude_m = "700 km"\n',
    "toml_bool_number": b"[sail]\na0 = true\n",
    "toml_out_of_range": b"[orbit]\naltitude_m = -5.0\n",
    "toml_nan": b"[run]\ndays = nan\n",
    "toml_inf": b"[sail]\na0 = inf\n",
    "toml_huge_int": b"[run]\ndays = 9223372036854775807\n",
    "toml_not_a_table": b"orbit = 3\n",
    "toml_bad_law": b'[law]\nname = "bogus"\n',
    "toml_schema_2": b"schema_version = 2\n",
    "toml_garbage": b"[orbit\naltitude_m = = 1\n",
    "toml_binary": b"\xff\xfe\x00[orbit]\n",
    "toml_nested": b"[orbit.deep]\nx = 1\n",
})


def crafted_file(kind: str) -> str:
    """The path of a crafted mesh file (written once into a temporary folder)."""
    global _FILE_DIR
    if kind == "directory":
        return tempfile.gettempdir()
    if _FILE_DIR is None:
        _FILE_DIR = Path(tempfile.mkdtemp(prefix="solarsail-fuzz-"))
    ext = ".toml" if kind.startswith("toml") else ".stl" if "stl" in kind else ".obj"
    p = _FILE_DIR / f"{kind}{ext}"
    if not p.exists():
        p.write_bytes(FILES[kind])
    return str(p)


def rebuild(obj: Any, ops: list) -> Any:
    """``obj``'s pickle with its state changed by ``ops``, then called as unpickling would.

    A pickle is ``(Class._from_state, (state,))`` with ``state`` the core's JSON document
    ``{"schema_version": 1, "type": ..., "data": {...}}``. The document is parsed, changed and
    written again (``json.dumps``: NaN and infinities as the tokens ``NaN`` and ``Infinity``,
    huge ints in full, numpy values as lists and numbers, other objects as their repr). Ops:

    * ``("set", path, value)``, ``("del", path)``: ``path`` is a tuple of keys and indices into
      the document (``("data", "regions", 0, "facets", "areas")``);
    * ``("leaf", k, value)``: the k-th leaf (number, string, bool or null, in document order;
      k modulo their count) set to ``value``;
    * ``("resize", k, n)``: the k-th array (document order, modulo) cut or extended (its last
      entry repeated) to length n — arrays that must match no longer do;
    * ``("drop", k)``: the k-th field of an object (document order, modulo) deleted;
    * ``("text", raw)``: the whole state replaced by ``raw`` (garbage text, bytes, another type).
    """
    fn, args = obj.__reduce__()[:2]
    (state,) = args
    doc: Any = json.loads(state)
    raw: Any = None
    for op in ops:
        kind = op[0]
        if kind == "text":
            raw = op[1]
            continue
        if kind in ("set", "del"):
            path = tuple(op[1])
            if not path:
                if kind == "set":
                    doc = _deep_copy(op[2])
                continue
            holder = doc
            for key in path[:-1]:
                holder = holder[key]
            if kind == "set":
                if isinstance(holder, list) and path[-1] == len(holder):
                    holder.append(op[2])
                else:
                    holder[path[-1]] = _deep_copy(op[2])
            else:
                del holder[path[-1]]
            continue
        if kind == "leaf":
            leaves = [p for p in _json_paths(doc) if not isinstance(_at(doc, p), (dict, list))]
            if leaves:
                p = leaves[op[1] % len(leaves)]
                _at(doc, p[:-1])[p[-1]] = _deep_copy(op[2])
        elif kind == "resize":
            arrays = [p for p in _json_paths(doc) if isinstance(_at(doc, p), list)]
            if arrays:
                a = _at(doc, arrays[op[1] % len(arrays)])
                n = op[2]
                if len(a) > n:
                    del a[n:]
                elif a:
                    a.extend(_deep_copy(a[-1]) for _ in range(n - len(a)))
        elif kind == "drop":
            fields = [p for p in _json_paths(doc) if p and isinstance(_at(doc, p[:-1]), dict)]
            if fields:
                p = fields[op[1] % len(fields)]
                del _at(doc, p[:-1])[p[-1]]
        else:
            raise ValueError(f"unknown state op {op!r}")
    return fn(raw if raw is not None else json.dumps(doc, default=_jsonable))


def _at(doc: Any, path: tuple) -> Any:
    for key in path:
        doc = doc[key]
    return doc


def _json_paths(doc: Any, prefix: tuple = ()) -> list:
    """Every path into a JSON value (the root first, then in document order)."""
    out = [prefix]
    if isinstance(doc, dict):
        for k, v in doc.items():
            out += _json_paths(v, prefix + (k,))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            out += _json_paths(v, prefix + (i,))
    return out


def _jsonable(x: Any) -> Any:
    """What ``json.dumps`` writes for a value it does not know."""
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, np.generic):
        return x.item() if not isinstance(x, np.complexfloating) else [x.real.item(), x.imag.item()]
    if isinstance(x, complex):
        return [x.real, x.imag]
    if isinstance(x, bytes):
        return x.decode("latin-1")
    if isinstance(x, tuple):
        return list(x)
    return repr(x)


def state_of(obj: Any) -> Any:
    """The JSON document of ``obj``'s pickle, parsed (to look at a state)."""
    return json.loads(obj.__reduce__()[1][0])


def _deep_copy(x: Any) -> Any:
    if isinstance(x, dict):
        return {k: _deep_copy(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_deep_copy(v) for v in x]
    if isinstance(x, np.ndarray):
        return x.copy()
    return x


def reduce_of(obj: Any) -> Any:
    """``obj.__reduce__()`` (to look at a pickle state)."""
    return obj.__reduce__()


def roundtrip_snapshot(obj: Any) -> tuple:
    """(snapshot of obj, snapshot of pickle.loads(pickle.dumps(obj))) — raises if it does not
    pickle."""
    return snapshot(obj), snapshot(pickle.loads(pickle.dumps(obj)))


def negated(obj: Any, name: str) -> np.ndarray:
    return -np.asarray(getattr(obj, name))


def attribute(obj: Any, name: str) -> Any:
    return getattr(obj, name)


def many_groups(n: int) -> tuple:
    """(vertices, triangles, groups): n separate small triangles, each its own group."""
    i = np.arange(n, dtype=float)
    v = np.zeros((3 * n, 3))
    v[0::3, 0] = i
    v[1::3, 0] = i + 0.5
    v[2::3, 0] = i
    v[2::3, 1] = 0.5
    t = np.arange(3 * n).reshape(n, 3)
    return v, t, np.arange(n)


def mesh_groups_call(n: int) -> Any:
    import solarsail as ss

    v, t, g = many_groups(n)
    return ss.SailTensors.from_mesh_groups(v, t, g)


# surfaces for parametric_tensors (module functions, so they pickle by reference)
def surf_plane(u, v):
    return np.stack([u, v, np.zeros_like(u)], axis=-1)


def surf_dish(u, v):
    return np.stack([u, v, 0.05 * (u * u + v * v)], axis=-1)


def surf_nan(u, v):
    return np.stack([u, v, np.full_like(u, np.nan)], axis=-1)


def surf_huge(u, v):
    return np.stack([1e300 * u, 1e300 * v, np.zeros_like(u)], axis=-1)


def surf_tiny(u, v):
    return np.stack([1e-300 * u, 1e-300 * v, np.zeros_like(u)], axis=-1)


def surf_wrong_shape(u, v):
    return np.stack([u, v], axis=-1)


def surf_degenerate(u, v):
    return np.stack([u, np.zeros_like(u), np.zeros_like(u)], axis=-1)


def surf_raises(u, v):
    raise ZeroDivisionError("surface callback failed")


def surf_complex(u, v):
    return np.stack([u + 1j, v, np.zeros_like(u)], axis=-1)


def tangents_plane(u, v):
    one, zero = np.ones_like(u), np.zeros_like(u)
    return np.stack([one, zero, zero], -1), np.stack([zero, one, zero], -1)


def tangents_nan(u, v):
    n = np.full_like(u, np.nan)
    return np.stack([n, n, n], -1), np.stack([n, n, n], -1)


# misbehaving calls, for the tests of the harness itself
def selftest_abort() -> None:
    os.abort()


def selftest_segfault() -> None:
    import ctypes

    ctypes.string_at(0)


def selftest_sleep(seconds: float) -> None:
    time.sleep(seconds)


class SelftestPanic(BaseException):
    """Stands for pyo3's PanicException (a BaseException, not an Exception)."""


def selftest_panic() -> None:
    raise SelftestPanic("explicit panic")


def selftest_allocate(n_bytes: int) -> int:
    return len(bytearray(n_bytes))


def selftest_value(x: Any) -> Any:
    return x


def selftest_raise(kind: str, message: str) -> None:
    import solarsail as ss

    raise {"invalid": ss.InvalidInputError, "value": ValueError, "runtime": RuntimeError, "type": TypeError,
           "overflow": OverflowError}[kind](message)


def out_path(name: str) -> str:
    """A path in this worker's temporary folder (for the result writers)."""
    folder = Path(tempfile.gettempdir()) / f"solarsail-fuzz-out-{os.getpid()}"
    folder.mkdir(exist_ok=True)
    return str(folder / name)


def saved_tensors(t: Any) -> str:
    """The path of a file ``t.save`` wrote (for SailTensors.load)."""
    path = out_path(f"tensors-{id(t)}.json")
    t.save(path)
    return path


HELPERS = {
    "out_path": out_path,
    "saved_tensors": saved_tensors,
    "selftest_abort": selftest_abort,
    "selftest_segfault": selftest_segfault,
    "selftest_sleep": selftest_sleep,
    "selftest_panic": selftest_panic,
    "selftest_allocate": selftest_allocate,
    "selftest_value": selftest_value,
    "selftest_raise": selftest_raise,
    "rebuild": rebuild,
    "reduce_of": reduce_of,
    "state_of": state_of,
    "roundtrip_snapshot": roundtrip_snapshot,
    "negated": negated,
    "attribute": attribute,
    "mesh_groups_call": mesh_groups_call,
    "many_groups": many_groups,
}

# ---------------------------------------------------------------------------------------------
# Parameter names (from the stub, the public contract) and target resolution
# ---------------------------------------------------------------------------------------------

_PARAMS: Optional[dict] = None


def _stub_params() -> dict:
    import solarsail

    src = (Path(solarsail.__file__).parent / "_native.pyi").read_text()
    out: dict = {}

    def names(fn: ast.FunctionDef) -> list:
        a = fn.args
        got = [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs]
        return [n for n in got if n not in ("self", "cls")]

    for node in ast.parse(src).body:
        if isinstance(node, ast.FunctionDef):
            out[node.name] = names(node)
        elif isinstance(node, ast.ClassDef):
            for m in node.body:
                if isinstance(m, ast.FunctionDef):
                    key = node.name if m.name in ("__init__", "__new__") else f"{node.name}.{m.name}"
                    out[key] = names(m)
            out.setdefault(node.name, [])
    return out


# the keys of every pickle state (a JSON document), and the fields of each class's "data": a
# message of a refused state names the field as a path into "data" (`regions[0].facets.areas[3]`,
# `summary.stats.accepted`), one of the document's keys, or `state` (not such a document)
DOCUMENT_KEYS = ("schema_version", "type", "data")
PICKLE_FIELDS = {
    "SailTensors": ["j1", "j2", "j3", "k2", "k3", "l", "reference_point", "regions"],
    "Sail": ["parts", "pressure"],
    "SolarPressure": ["kind", "p_1au_n_m2"],
    "Nrlmsise00": [],
    "CentresOfPressure": ["r_l", "residual_l", "r_l_iso", "lambda_l", "residual_l_iso", "r_k2", "residual_k2", "rank_k2",
                          "r_k3", "residual_k3", "rank_k3"],
    "HeliocentricRun": ["mass_kg", "days", "t_s", "r_m", "v_m_s", "a_m", "e", "energy_j_kg", "summary"],
}


def pickle_fields(cls: str) -> list:
    """The fields of the "data" of ``cls``'s pickle state (a class whose state is its
    constructor's arguments, Optics or FlatPlate, has their names)."""
    global _PARAMS
    if _PARAMS is None:
        _PARAMS = _stub_params()
    if cls == "Mission":  # its state is the arguments of the constructor Mission.leo_inclination
        return list(_PARAMS["Mission.leo_inclination"])
    return list(PICKLE_FIELDS.get(cls, _PARAMS.get(cls, [])))


def _crafted_keys(args: tuple) -> list:
    """The keys a crafted state's ops write (a message may name a field the state added)."""
    if len(args) < 2 or not isinstance(args[1], (list, tuple)):
        return []
    out = []
    for op in args[1]:
        if isinstance(op, (list, tuple)) and len(op) >= 2 and op[0] in ("set", "del") and isinstance(op[1], (list, tuple)):
            out += [k for k in op[1] if isinstance(k, str)]
    return out


# pure-Python functions whose **options go to another callable, whose names they may name
FORWARDS_OPTIONS = {"table1": "Mission.leo_inclination"}
MISSION_FILE_TARGETS = ("Mission.from_toml", "Mission.from_dict", "load_mission")
MISSION_FILE_KEYS = ["schema_version", "orbit", "sail", "law", "environment", "run"]


def param_names(target: str) -> list:
    """The parameter names a message of a call of ``target`` may name."""
    global _PARAMS
    if _PARAMS is None:
        _PARAMS = _stub_params()
    import solarsail as ss

    if target in MISSION_FILE_TARGETS:  # a message names the key of the document: `orbit.altitude_m`
        return list(_PARAMS.get(target, ["path"])) + MISSION_FILE_KEYS
    if target in _PARAMS:
        return _PARAMS[target]
    if target.startswith("pickle:"):
        return ["state"] + list(DOCUMENT_KEYS) + pickle_fields(target.split(":", 1)[1])
    obj = getattr(ss, target.split(".")[0], None)
    if inspect.isfunction(obj) and "." not in target:  # the pure-Python functions
        names = [n for n, p in inspect.signature(obj).parameters.items() if p.kind != p.VAR_KEYWORD]
        return names + (param_names(FORWARDS_OPTIONS[target]) if target in FORWARDS_OPTIONS else [])
    if isinstance(obj, type) and issubclass(obj, Mapping):  # the result records and their methods
        method = getattr(obj, target.split(".", 1)[1], None) if "." in target else None
        return list(inspect.signature(method).parameters)[1:] if inspect.isfunction(method) else list(obj._fields)
    return []


def resolve_target(target: str, recv: Any) -> Callable:
    import solarsail as ss

    if target.startswith("h:"):
        return HELPERS[target[2:]]
    if target.startswith("pickle:"):
        return rebuild
    if recv is not None:
        return getattr(recv, target.split(".", 1)[1])
    obj: Any = ss
    for part in target.split("."):
        obj = getattr(obj, part)
    return obj


# ---------------------------------------------------------------------------------------------
# The rules
# ---------------------------------------------------------------------------------------------


def _named(message: str, names: list, bare: bool = False) -> bool:
    """Whether ``message`` names one of ``names`` in backticks: `name`, `name[3]`, `name.field`,
    or within a backticked list, `r, v` (or bare, if ``bare``)."""
    spans = [piece.strip() for span in re.findall(r"`([^`]*)`", message) for piece in span.split(",")]
    for n in names:
        pat = re.compile(re.escape(n) + r"(?:\[[^\]]*\]|\.[A-Za-z_].*)*")
        if any(pat.fullmatch(sp) for sp in spans):
            return True
        if bare and re.search(r"(?<![A-Za-z0-9_])" + re.escape(n) + r"(?![A-Za-z0-9_])", message):
            return True
    return False


def _mentions_path(message: str, args: tuple, kwargs: dict) -> bool:
    for a in list(args) + list(kwargs.values()):
        if isinstance(a, (str, os.PathLike)) and (f"`{a}`" in message or (str(a) and str(a) in message)):
            return True
    return False


def judge_exception(target: str, exc: BaseException, args: tuple, kwargs: dict, good: bool) -> list:
    """The rule violations of a call of ``target`` that raised ``exc`` (empty if none)."""
    import solarsail as ss

    tname = type(exc).__name__
    msg = str(exc)
    if not isinstance(exc, Exception):
        return [dict(kind="panic", exc_type=tname, message=msg)]
    if isinstance(exc, TypeError):
        if good:  # every argument had a valid type: a TypeError is a wrong type check (or a suite bug)
            return [dict(kind="TypeError on valid argument types", exc_type=tname, message=msg)]
        return []
    if isinstance(exc, ValueError):
        if isinstance(exc, ss.SolarsailError):
            names = param_names(target)
            if target.startswith("pickle:"):
                names = names + _crafted_keys(args)
            if isinstance(exc, (ss.ModelValidityError, ss.MeshFileError)):
                ok = _named(msg, names, bare=True) or _mentions_path(msg, args, kwargs)
            else:
                ok = _named(msg, names)
            if not ok and target in MISSION_FILE_TARGETS:  # a key of the document that is not in the schema
                ok = "got an unknown key" in msg and bool(re.search(r"`[^`]+`", msg))
            if not ok:
                return [dict(kind="message names no argument", exc_type=tname, message=msg,
                             detail=f"parameters: {', '.join(names) or '(none)'}")]
        return []
    if isinstance(exc, OSError):
        return []
    return [dict(kind="wrong exception type", exc_type=tname, message=msg)]


def _has_complex(x: Any, depth: int = 0) -> bool:
    if depth > 3:
        return False
    if isinstance(x, complex) or isinstance(x, np.complexfloating):
        return x.imag != 0
    if isinstance(x, np.ndarray):
        if np.iscomplexobj(x):
            return bool(np.any(x.imag != 0))
        if x.dtype == object and x.size <= 64:
            return any(_has_complex(v, depth + 1) for v in x.ravel())
        return False
    if isinstance(x, (list, tuple)):
        return any(_has_complex(v, depth + 1) for v in x[:64])
    return False


def _is_package_object(x: Any) -> bool:
    mod = type(x).__module__ or ""
    return mod.startswith("solarsail") and not isinstance(x, (BaseException, Mapping))


def _public_properties(x: Any) -> list:
    out = []
    for name in dir(type(x)):
        if name.startswith("_"):
            continue
        if isinstance(inspect.getattr_static(type(x), name, None), (staticmethod, classmethod)):
            continue
        try:
            v = getattr(x, name)
        except Exception:  # reported by the snapshot
            continue
        if callable(v) and not isinstance(v, np.ndarray):
            continue
        out.append(name)
    return out


def snapshot(x: Any, depth: int = 0) -> Any:
    """Plain data for ``x``: returned objects become {property: snapshot} dicts, records dicts,
    sequences lists (for the finiteness walk, the pickle comparison and reporting)."""
    if depth > 6:
        return "<deep>"
    if x is None or isinstance(x, (bool, int, float, complex, str, bytes, np.generic)):
        return x
    if isinstance(x, np.ndarray):
        return x if x.dtype != object else [snapshot(v, depth + 1) for v in x.ravel()[:1000]]
    if isinstance(x, dict):
        return {str(k): snapshot(v, depth + 1) for k, v in list(x.items())[:1000]}
    if isinstance(x, Mapping):
        return {"__type__": type(x).__name__, **{str(k): snapshot(x[k], depth + 1) for k in x.keys()}}
    if isinstance(x, (list, tuple)):
        return [snapshot(v, depth + 1) for v in x[:10000]]
    if _is_package_object(x):
        d: dict = {"__type__": type(x).__name__}
        for name in _public_properties(x):
            try:
                d[name] = snapshot(getattr(x, name), depth + 1)
            except Exception as e:  # noqa: BLE001
                d[name] = f"<raised {type(e).__name__}: {e}>"
        if hasattr(type(x), "__len__"):
            try:
                d["__len__"] = len(x)
            except Exception as e:  # noqa: BLE001
                d["__len__"] = f"<raised {type(e).__name__}>"
        return d
    return f"<{type(x).__name__}>"


def non_finite(s: Any, path: str = "result") -> Optional[str]:
    """Where the first non-finite number of a snapshot is (None if none)."""
    if isinstance(s, bool) or s is None:
        return None
    if isinstance(s, (float, np.floating)):
        return None if math.isfinite(s) else f"{path} = {s!r}"
    if isinstance(s, (complex, np.complexfloating)):
        return None if (math.isfinite(s.real) and math.isfinite(s.imag)) else f"{path} = {s!r}"
    if isinstance(s, np.ndarray):
        if s.dtype.kind in "fc":
            bad = ~np.isfinite(s)
            if bad.any():
                idx = tuple(int(i) for i in np.argwhere(bad)[0])
                return f"{path}[{', '.join(map(str, idx))}] = {s[idx]!r}"
        return None
    if isinstance(s, dict):
        for k, v in s.items():
            if k == "__type__":
                continue
            sub = f"{path}.{k}" if "__type__" in s else f"{path}[{k!r}]"
            got = non_finite(v, sub)
            if got:
                return got
        return None
    if isinstance(s, list):
        for i, v in enumerate(s):
            got = non_finite(v, f"{path}[{i}]")
            if got:
                return got
    return None


def invariants(s: Any, path: str = "result") -> Optional[str]:
    """Physical invariants of returned objects (a SailTensors' area >= 0, emissivities in [0, 1])."""
    if isinstance(s, dict):
        t = s.get("__type__")
        if t == "SailTensors" and isinstance(s.get("area_m2"), float) and s["area_m2"] < 0:
            return f"{path}.area_m2 = {s['area_m2']!r} < 0"
        if t == "Optics":
            for k in ("eps_front", "eps_back"):
                v = s.get(k)
                if isinstance(v, float) and not (0.0 <= v <= 1.0):
                    return f"{path}.{k} = {v!r} is not an emissivity in [0, 1]"
        for k, v in s.items():
            if k != "__type__":
                got = invariants(v, f"{path}.{k}" if t else f"{path}[{k!r}]")
                if got:
                    return got
    elif isinstance(s, list):
        for i, v in enumerate(s[:1000]):
            got = invariants(v, f"{path}[{i}]")
            if got:
                return got
    return None


def _snap_equal(a: Any, b: Any) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        if a.shape != b.shape:
            return False
        if a.dtype.kind in "fc" and b.dtype.kind in "fc":
            return bool(np.array_equal(a, b, equal_nan=True))
        return bool(np.array_equal(a, b))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_snap_equal(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_snap_equal(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return type(a) is type(b) and a == b


def _pickle_problem(x: Any, snap: Any) -> Optional[str]:
    objs = [x] if _is_package_object(x) else [v for v in x if _is_package_object(v)][:4] if isinstance(x, (list, tuple)) else []
    for o in objs:
        try:
            back = pickle.loads(pickle.dumps(o))
        except BaseException as e:  # noqa: BLE001
            return f"{type(o).__name__} does not pickle: {type(e).__name__}: {e}"
        if not _snap_equal(snapshot(o), snapshot(back)):
            return f"{type(o).__name__} does not come back equal from pickle"
    return None


def check_result(target: str, value: Any, args: tuple, kwargs: dict) -> tuple:
    """(violations, snapshot) of a call of ``target`` that returned ``value``."""
    out = []
    snap = snapshot(value)
    where = non_finite(snap)
    if where:
        out.append(dict(kind="non-finite result", exc_type="", message=where))
    bad = invariants(snap)
    if bad:
        out.append(dict(kind="invariant broken", exc_type="", message=bad))
    if not target.startswith("h:") and (_has_complex(list(args)) or _has_complex(list(kwargs.values()))):
        out.append(dict(kind="complex argument silently cast", exc_type="", message="accepted a complex argument"))
    if not target.startswith("h:") and not where:  # (a non-finite object is refused by its pickle)
        p = _pickle_problem(value, snap)
        if p:
            out.append(dict(kind="does not pickle", exc_type="", message=p))
    return out, snap


# ---------------------------------------------------------------------------------------------
# The worker
# ---------------------------------------------------------------------------------------------


class _Abandon(Exception):
    """A nested call raised: the enclosing call is not made."""


_STATS = {"calls": 0}


def _marker(text: str) -> None:
    os.write(2, ("\x1e" + text.replace("\n", " ") + "\n").encode("utf-8", "replace"))


def _resolve(x: Any, ctx: dict) -> Any:
    if is_recipe(x):
        kind = x[0]
        if kind == "call":
            return _execute(x, ctx, top=False)
        if kind == "np":
            fn = getattr(np, x[1])
            return fn(*[_resolve(a, ctx) for a in x[2]])
        if kind == "file":
            return crafted_file(x[1])
        if kind == "fn":
            return globals()[x[1]]
    if isinstance(x, list):
        return [_resolve(v, ctx) for v in x]
    if type(x) is tuple:
        return tuple(_resolve(v, ctx) for v in x)
    if isinstance(x, dict):
        return {k: _resolve(v, ctx) for k, v in x.items()}
    return x


def _execute(node: tuple, ctx: dict, top: bool) -> Any:
    _, target, recv, args, kwargs = node
    good = ctx.get("good", False) if top else ctx.get("good_nested", False)
    robj = _resolve(recv, ctx) if recv is not None else None
    a = tuple(_resolve(v, ctx) for v in args)
    kw = {k: _resolve(v, ctx) for k, v in kwargs.items()}
    fn = resolve_target(target, robj)
    name = "pickle:" + target.split(":")[1] if target.startswith("pickle:") else target
    repro = render(node)
    _marker(f"CALL {name}\t{repro}")
    _STATS["calls"] += 1
    ctx["calls"] = ctx.get("calls", 0) + 1
    t0 = time.perf_counter()
    try:
        value = fn(*a, **kw)
    except BaseException as e:  # noqa: BLE001  (the rules look at every kind)
        elapsed = time.perf_counter() - t0
        _marker("DONE")
        for f in judge_exception(name, e, a, kw, good and not target.startswith("h:")):
            ctx["failures"].append(dict(f, function=name, reproducer=repro))
        if top:
            ctx["outcome"] = dict(status="raised", exc_type=type(e).__name__,
                                  exc_mro=[c.__name__ for c in type(e).__mro__], message=str(e),
                                  elapsed=elapsed, reached=True)
        else:
            ctx["nested_raised"] = dict(function=name, exc_type=type(e).__name__, message=str(e))
        raise _Abandon() from None
    elapsed = time.perf_counter() - t0
    _marker("DONE")
    problems, snap = check_result(name, value, a, kw)
    for f in problems:
        ctx["failures"].append(dict(f, function=name, reproducer=repro))
    if top:
        ctx["outcome"] = dict(status="ok", elapsed=elapsed, reached=True, snapshot=_trim(snap))
    return value


def _trim(s: Any) -> Any:
    """A snapshot small enough to send back (big arrays summarised)."""
    if isinstance(s, np.ndarray) and s.size > 10000:
        return dict(__type__="<big array>", shape=s.shape, finite=bool(np.isfinite(s).all()) if s.dtype.kind in "fc" else True)
    if isinstance(s, dict):
        return {k: _trim(v) for k, v in s.items()}
    if isinstance(s, list):
        return [_trim(v) for v in s[:2000]]
    return s


def run_request(recipe: tuple, good: bool) -> dict:
    ctx: dict = {"failures": [], "good": good, "good_nested": False}
    try:
        _execute(recipe, ctx, top=True)
    except _Abandon:
        pass
    except BaseException as e:  # noqa: BLE001  (a resolution problem: a suite bug)
        ctx["failures"].append(dict(kind="suite error", exc_type=type(e).__name__, message=str(e),
                                    function=recipe[1], reproducer=render(recipe)))
    out = ctx.get("outcome") or dict(status="nested raised", reached=False, nested=ctx.get("nested_raised"))
    out["failures"] = ctx["failures"]
    out["calls"] = ctx.get("calls", 0)
    return out


def _read_exact(f, n: int) -> bytes:
    buf = b""
    while len(buf) < n:
        chunk = f.read(n - len(buf))
        if not chunk:
            raise EOFError
        buf += chunk
    return buf


def worker_main() -> None:
    import resource

    cap = int(os.environ.get("SOLARSAIL_FUZZ_MEMORY", MEMORY_CAP_BYTES))
    resource.setrlimit(resource.RLIMIT_AS, (cap, cap))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    out_fd = os.dup(1)
    os.dup2(2, 1)  # anything the library prints goes to the log, not into the protocol
    inp = os.fdopen(0, "rb", buffering=0)
    out = os.fdopen(out_fd, "wb", buffering=0)
    import warnings

    warnings.simplefilter("ignore")
    import solarsail  # noqa: F401  (imported before the first call, so its time is not counted)

    param_names("julian_date")
    out.write(b"R")
    while True:
        try:
            (n,) = struct.unpack("<Q", _read_exact(inp, 8))
            req_id, recipe, good = pickle.loads(_read_exact(inp, n))
        except EOFError:
            return
        res = run_request(recipe, good)
        try:
            data = pickle.dumps((req_id, res))
        except Exception as e:  # noqa: BLE001
            res = {k: v for k, v in res.items() if k != "snapshot"}
            res["snapshot_error"] = repr(e)
            data = pickle.dumps((req_id, res))
        out.write(struct.pack("<Q", len(data)) + data)


# ---------------------------------------------------------------------------------------------
# The pool (parent side)
# ---------------------------------------------------------------------------------------------


class _Worker:
    def __init__(self, log_dir: Path, index: int, mem: int):
        self.log_path = log_dir / f"worker-{index}.log"
        self.log = open(self.log_path, "wb")
        env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1",
                   RAYON_NUM_THREADS="1", RUST_BACKTRACE="0", SOLARSAIL_FUZZ_MEMORY=str(mem),
                   PYTHONFAULTHANDLER="")
        env.pop("PYTHONFAULTHANDLER")
        code = f"import sys; sys.path.insert(0, {str(HERE)!r}); import fuzz_harness; fuzz_harness.worker_main()"
        self.proc = subprocess.Popen([sys.executable, "-c", code], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, stderr=self.log, bufsize=0)
        self.busy: Optional[tuple] = None  # (req_id, recipe, t0)
        self.buf = b""
        self.ready = False

    def send(self, req_id: int, recipe: tuple, good: bool) -> None:
        data = pickle.dumps((req_id, recipe, good))
        self.proc.stdin.write(struct.pack("<Q", len(data)) + data)
        self.busy = (req_id, recipe, time.monotonic())

    def log_tail(self) -> str:
        try:
            self.log.flush()
            data = self.log_path.read_bytes()[-200_000:]
        except OSError:
            return ""
        return data.decode("utf-8", "replace")

    def kill(self) -> None:
        try:
            self.proc.kill()
        except OSError:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            pass
        for f in (self.proc.stdin, self.proc.stdout):
            try:
                f.close()
            except OSError:
                pass
        self.log.close()


def _last_open_call(log: str) -> tuple:
    """(function, reproducer, stderr after it) of the last call the worker started and did not
    finish, from its markers."""
    lines = log.split("\n")
    for i in range(len(lines) - 1, -1, -1):
        line = lines[i]
        if line.startswith("\x1eDONE"):
            break
        if line.startswith("\x1eCALL "):
            name, _, repro = line[6:].partition("\t")
            rest = "\n".join(x for x in lines[i + 1:] if not x.startswith("\x1e")).strip()
            return name, repro, rest
    return "", "", ""


def _signal_name(rc: int) -> str:
    if rc < 0:
        try:
            return signal.Signals(-rc).name
        except ValueError:
            return f"signal {-rc}"
    return f"exit status {rc}"


class Pool:
    """Persistent worker processes; :meth:`submit` queues a recipe (its outcome goes to the
    callback), :meth:`run` runs one and returns its outcome."""

    def __init__(self, workers: int = 2, timeout_s: float = CALL_TIMEOUT_S, mem: int = MEMORY_CAP_BYTES):
        self.n = max(1, workers)
        self.timeout_s = timeout_s
        self.mem = mem
        self.log_dir = Path(tempfile.mkdtemp(prefix="solarsail-fuzz-logs-"))
        self.sel = selectors.DefaultSelector()
        self.workers: list = []
        self.callbacks: dict = {}
        self.next_id = 0
        self.restarts = 0
        self.spawned = 0
        for _ in range(self.n):
            self._spawn()

    def _spawn(self) -> _Worker:
        w = _Worker(self.log_dir, self.spawned, self.mem)
        self.spawned += 1
        self.sel.register(w.proc.stdout, selectors.EVENT_READ, w)
        self.workers.append(w)
        return w

    def _replace(self, w: _Worker) -> None:
        self.sel.unregister(w.proc.stdout)
        w.kill()
        self.workers.remove(w)
        self.restarts += 1
        self._spawn()

    def _finish(self, w: _Worker, outcome: dict) -> None:
        req_id = w.busy[0]
        w.busy = None
        cb = self.callbacks.pop(req_id)
        cb(outcome)

    def _died(self, w: _Worker, timed_out: bool) -> None:
        req_id, recipe, t0 = w.busy
        if timed_out:
            w.proc.kill()
        try:
            rc = w.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            rc = -9
        name, repro, rest = _last_open_call(w.log_tail())
        if not name:
            name, repro = recipe[1], render(recipe)
        if timed_out:
            f = dict(kind="timeout", exc_type="", message=f"no answer within {self.timeout_s:g} s", function=name,
                     reproducer=repro)
        else:
            lines = [x.strip() for x in rest.splitlines() if x.strip() and not x.strip()[0].isdigit()
                     and not x.strip().startswith(("at ", "stack backtrace", "note:"))]
            head = " | ".join(lines[:3])[:400]
            kind = "out of memory" if "memory allocation" in rest or "MemoryError" in rest else "crash"
            f = dict(kind=kind, exc_type=_signal_name(rc), message=head or _signal_name(rc), function=name,
                     reproducer=repro)
        outcome = dict(status="died", reached=True, elapsed=time.monotonic() - t0, failures=[f], calls=1)
        self._finish(w, outcome)
        self._replace(w)

    def _poll(self, timeout: float) -> None:
        now = time.monotonic()
        for w in list(self.workers):
            if w.busy and now - w.busy[2] > self.timeout_s:
                self._died(w, timed_out=True)
        deadline = min([w.busy[2] + self.timeout_s for w in self.workers if w.busy] or [now + timeout])
        wait = max(0.0, min(timeout, deadline - now))
        for key, _ in self.sel.select(wait):
            w = key.data
            try:
                chunk = os.read(w.proc.stdout.fileno(), 1 << 20)
            except OSError:
                chunk = b""
            if not chunk:
                if w.busy:
                    self._died(w, timed_out=False)
                else:
                    self._replace(w)
                continue
            w.buf += chunk
            if not w.ready:
                w.ready = w.buf.startswith(b"R")
                w.buf = w.buf[1:]
                if w.busy:  # the clock starts when the worker is ready
                    w.busy = (w.busy[0], w.busy[1], time.monotonic())
            while len(w.buf) >= 8:
                (n,) = struct.unpack("<Q", w.buf[:8])
                if len(w.buf) < 8 + n:
                    break
                _, outcome = pickle.loads(w.buf[8:8 + n])
                w.buf = w.buf[8 + n:]
                self._finish(w, outcome)

    def submit(self, recipe: tuple, callback: Callable[[dict], None], good: bool = False) -> None:
        while True:
            idle = [w for w in self.workers if w.busy is None]
            if idle:
                break
            self._poll(1.0)
        w = idle[0]
        self.next_id += 1
        self.callbacks[self.next_id] = callback
        try:
            w.send(self.next_id, recipe, good)
        except (BrokenPipeError, OSError):
            self._died(w, timed_out=False)
            return
        if not w.ready:
            w.busy = (self.next_id, recipe, time.monotonic() + 30.0)  # import time is not the call's

    def drain(self) -> None:
        while any(w.busy for w in self.workers):
            self._poll(1.0)

    def run(self, recipe: tuple, good: bool = False) -> dict:
        box: list = []
        self.submit(recipe, box.append, good)
        while not box:
            self._poll(1.0)
        return box[0]

    def close(self) -> None:
        for w in self.workers:
            try:
                self.sel.unregister(w.proc.stdout)
            except (KeyError, ValueError):
                pass
            w.kill()
        self.workers = []


# ---------------------------------------------------------------------------------------------
# Failure classes
# ---------------------------------------------------------------------------------------------


def _normalise(msg: str) -> str:
    m = re.sub(r"0x[0-9a-fA-F]+", "#", msg)
    m = re.sub(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|\binf\b|\bnan\b|NaN", "#", m)
    m = re.sub(r"\[[#,\s.]*\]", "[#]", m)
    m = re.sub(r"'[^']*'|\"[^\"]*\"", "'…'", m)
    return m[:70]


def failure_key(f: dict) -> tuple:
    msg = f.get("message", "")
    if f["kind"] in ("non-finite result", "invariant broken"):
        head = re.sub(r"\[[^\]]*\]", "[#]", msg.split(" = ")[0].split(" is ")[0].split(" < ")[0])
    elif f["kind"] in ("timeout", "crash", "out of memory"):
        head = f.get("exc_type", "")
    else:
        head = _normalise(msg)
    return (f["function"], f["kind"], f.get("exc_type", ""), head)


@dataclass
class FailureBook:
    """Distinct failure classes, each with its count and its shortest reproducer."""

    classes: dict = field(default_factory=dict)

    def add(self, f: dict) -> None:
        k = failure_key(f)
        c = self.classes.get(k)
        if c is None:
            self.classes[k] = dict(f, count=1)
        else:
            c["count"] += 1
            if len(f["reproducer"]) < len(c["reproducer"]):
                c.update({kk: f[kk] for kk in ("reproducer", "message")})

    def __len__(self) -> int:
        return len(self.classes)

    def table(self, limit: int = 200) -> str:
        rows = sorted(self.classes.values(), key=lambda c: (c["function"], c["kind"]))
        out = []
        for c in rows[:limit]:
            msg = c.get("message", "").replace("\n", " ")[:160]
            out.append(f"- {c['function']}: {c['kind']} {c.get('exc_type', '')} x{c['count']}\n"
                       f"    message: {msg}\n    reproducer: {c['reproducer'][:600]}")
        if len(rows) > limit:
            out.append(f"... and {len(rows) - limit} more classes")
        return "\n".join(out)
