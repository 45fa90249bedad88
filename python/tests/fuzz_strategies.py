"""The strategy table of the generated-input suite: for every public callable of solarsail an
:class:`Entry` with, per parameter, a strategy of valid values and one of bad ones (NaN, ±inf,
±0, denormals, ±1e308, huge and tiny magnitudes, negative and huge counts, wrong shapes and
dtypes, lists and tuples, huge sizes, crafted files and pickle states). Values are recipes of
:mod:`fuzz_harness` (plain data), so a call can be run in a worker and printed.

A call draws a mode: all arguments valid ("good"), one bad, or several bad. Receivers of
methods (a Sail, a SailTensors, ...) are themselves recipes of constructor calls, mostly with
valid arguments, sometimes with bad ones or from a crafted pickle state.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np
from hypothesis import strategies as st

from fuzz_harness import call, lazy

AU = 149597870700.0
MU_SUN = 1.32712440018e20
MU_EARTH = 3.986004418e14
R_EARTH = 6378137.0
NAN, INF = float("nan"), float("inf")

SPECIAL = [NAN, INF, -INF, 0.0, -0.0, 5e-324, -5e-324, 2.2250738585072014e-308, 1e-300, 1e-160,
           1e-100, 1e-30, 1e-12, 1e12, 1e20, 1e60, 1e100, 1e160, 1e200, 1e300, 1e308,
           1.7976931348623157e308, -1e308, -1.0, -1e-300, -1e20, 3.2e114, -1e160]
HUGE_INTS = [2**31, 2**31 - 1, 2**32, 2**53 + 1, 2**62, 2**63 - 1, 2**63, 2**64, -1, -2, -2**31,
             -2**63, 10**30]
WRONG = ["1.0", "x", "", None, b"1", complex(0.5, 2.0), [], {}, object(), (1.0, 2.0),
         np.array([1.0, 2.0]), np.array(complex(1.0, 1.0))]

# --------------------------------------------------------------------------------------------
# scalars
# --------------------------------------------------------------------------------------------


def good_real(lo: float, hi: float) -> st.SearchStrategy:
    base = st.floats(lo, hi, allow_nan=False, allow_infinity=False)
    forms = [base, st.sampled_from([lo, hi]), base.map(np.float64)]
    if math.ceil(lo) <= math.floor(hi) and hi - lo >= 1:
        forms.append(st.integers(int(math.ceil(lo)), int(math.floor(hi))))
    return st.one_of(*forms)


bad_real = st.one_of(st.sampled_from(SPECIAL), st.floats(), st.floats(width=32).map(np.float32),
                     st.sampled_from(HUGE_INTS), st.sampled_from(WRONG))


def good_int(lo: int, hi: int) -> st.SearchStrategy:
    return st.one_of(st.integers(lo, hi), st.integers(lo, hi).map(np.int64))


bad_int = st.one_of(st.sampled_from(HUGE_INTS + [0, -1, -5, 10**6]), st.sampled_from([1.5, NAN, INF, "3", None, True, 2.0, np.float64(1.0), [1]]))
bad_bool = st.sampled_from(["yes", 2, -1, None, NAN, 1.0, [True], 2**63])
bad_choice = st.sampled_from(["", "bogus", "ERROR", "error ", None, 1, b"error", NAN, ["error"]])

# --------------------------------------------------------------------------------------------
# arrays
# --------------------------------------------------------------------------------------------


def _floats(lo: float, hi: float) -> st.SearchStrategy:
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


def array_of(shape: tuple, lo: float, hi: float) -> st.SearchStrategy:
    n = int(np.prod(shape)) if shape else 1
    return st.lists(_floats(lo, hi), min_size=n, max_size=n).map(lambda xs: np.array(xs, dtype=float).reshape(shape))


def _forms(arr_strategy: st.SearchStrategy) -> st.SearchStrategy:
    """A float array as ndarray, list, tuple of floats, or an int array when integral."""
    return st.one_of(arr_strategy, arr_strategy.map(lambda a: a.tolist()),
                     arr_strategy.map(lambda a: tuple(a.tolist()) if a.ndim == 1 else a.tolist()),
                     arr_strategy.map(lambda a: np.ascontiguousarray(a.T).T))


def good_vec(lo: float = -10.0, hi: float = 10.0, batch: bool = False, min_norm: float = 0.0) -> st.SearchStrategy:
    one = array_of((3,), lo, hi)
    if min_norm > 0:
        one = one.filter(lambda v: np.linalg.norm(v) >= min_norm)
    s = _forms(one)
    if batch:
        many = st.lists(one, min_size=1, max_size=4).map(np.array)
        s = st.one_of(s, _forms(many))
    return s


def _with_special(a: np.ndarray, x: float, i: int) -> np.ndarray:
    a = np.array(a, dtype=float)
    a.flat[i % a.size] = x
    return a


WRONG_SHAPES = [(), (2,), (4,), (0,), (3, 3), (2, 3), (0, 3), (3, 1), (3, 4), (2, 2, 3), (1, 1, 3), (9,)]


def bad_array(shape: tuple, base: Optional[st.SearchStrategy] = None, wrong_shapes: Optional[list] = None) -> st.SearchStrategy:
    """Bad values for an array parameter of shape ``shape``."""
    base = base if base is not None else array_of(shape, -10.0, 10.0)
    shapes = [s for s in (wrong_shapes if wrong_shapes is not None else WRONG_SHAPES) if s != shape]
    n = max(1, int(np.prod(shape)))
    special = st.builds(_with_special, base, st.sampled_from(SPECIAL), st.integers(0, n - 1))
    all_special = st.builds(lambda x: np.full(shape, x), st.sampled_from(SPECIAL))
    wrong_shape = st.builds(lambda s, x: np.full(s, x), st.sampled_from(shapes), st.sampled_from([1.0, 0.5, -1.0]))
    dtype = st.sampled_from([
        np.full(shape, complex(1.0, 1.0)),
        np.full(shape, complex(0.5, 0.0)),
        np.full(shape, True),
        np.full(shape, "1.5"),
        np.full(shape, "a"),
        np.array([1.0, None] * (n // 2) + [2.0] * (n % 2), dtype=object).reshape(shape) if shape else np.array(None, dtype=object),
        np.full(shape, 7, dtype=np.int8),
        np.full(shape, 2**63 - 1, dtype=np.uint64),
        np.full(shape, 1.0, dtype=np.float16),
    ])
    ragged = st.sampled_from([[[1.0, 2.0], [3.0]], [1.0, "a", 2.0], [[1.0, 2.0, 3.0], 4.0], [None] * 3, "abc", None, 3.0,
                              [complex(0.0, 1.0), 0.0, 1.0], {"x": 1.0}])
    big = st.sampled_from([
        lazy("full", (2_000_000,) + tuple(shape), 0.5),
        lazy("full", (2_000_000,) + tuple(shape), NAN),
        lazy("zeros", (0,) + tuple(shape)),
    ])
    return st.one_of(special, all_special, wrong_shape, dtype, ragged, big, st.sampled_from(WRONG))


def bad_scalar_or_array() -> st.SearchStrategy:
    return st.one_of(bad_real, st.sampled_from([np.array([1.0, NAN]), np.array([[1.0]]), np.array([]), [AU, -AU],
                                                 np.full(5, 1e308), lazy("full", (2_000_000,), AU)]))


# directions, frames, states


def _sun_dir(a: float, d: float) -> np.ndarray:
    return np.array([-math.cos(d) * math.sin(a), -math.sin(d) * math.sin(a), -math.cos(a)])


lit_dir = st.builds(_sun_dir, _floats(0.0, 1.25), _floats(-math.pi, math.pi))
any_dir = st.builds(_sun_dir, _floats(0.0, math.pi), _floats(-math.pi, math.pi))


def dirs(base: st.SearchStrategy, batch: bool = True) -> st.SearchStrategy:
    scaled = st.builds(lambda v, k: v * k, base, st.sampled_from([1.0, 1.0, 2.5, 0.01]))
    s = _forms(scaled)
    if batch:
        s = st.one_of(s, _forms(st.lists(base, min_size=1, max_size=5).map(np.array)))
    return s


def rotation(a: float, b: float, c: float) -> np.ndarray:
    ca, sa, cb, sb, cc, sc = math.cos(a), math.sin(a), math.cos(b), math.sin(b), math.cos(c), math.sin(c)
    rz = np.array([[ca, -sa, 0], [sa, ca, 0], [0, 0, 1]])
    ry = np.array([[cb, 0, sb], [0, 1, 0], [-sb, 0, cb]])
    rx = np.array([[1, 0, 0], [0, cc, -sc], [0, sc, cc]])
    return rz @ ry @ rx


angles3 = st.tuples(_floats(-math.pi, math.pi), _floats(-math.pi, math.pi), _floats(-math.pi, math.pi))
rotations = angles3.map(lambda t: rotation(*t))


def _orbit_state(radius: float, mu: float, angles: tuple, ecc: float) -> tuple:
    rot = rotation(*angles)
    v = math.sqrt(mu / radius) * math.sqrt(1.0 + ecc)
    return rot @ np.array([radius, 0.0, 0.0]), rot @ np.array([0.0, v, 0.0])


leo_state = st.builds(_orbit_state, _floats(6.6e6, 4.2e7), st.just(MU_EARTH), angles3, _floats(-0.5, 0.5))
helio_state = st.builds(_orbit_state, _floats(0.4 * AU, 3.0 * AU), st.just(MU_SUN), angles3, _floats(-0.3, 0.3))

# --------------------------------------------------------------------------------------------
# objects (receivers and object arguments), as recipes
# --------------------------------------------------------------------------------------------

MESH_V = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.2], [0.5, 0.5, 0.4]])
MESH_T = np.array([[0, 1, 2], [1, 3, 2], [1, 4, 3]])

good_tensors = st.one_of(
    st.builds(lambda a: call("SailTensors.flat_plate", a), _floats(1e-3, 1e6)),
    st.builds(lambda s, b: call("SailTensors.four_quadrant", s, b), _floats(1.0, 200.0), _floats(0.0, 0.1)),
    st.builds(lambda r, a: call("SailTensors.circular_billowed", r, a), _floats(1.0, 100.0), _floats(-0.3, 0.3)),
    st.builds(lambda s, b: call("SailTensors.quadrant", s, b), _floats(1.0, 100.0), _floats(0.0, 0.1)),
    st.builds(lambda w, h, c: call("SailTensors.flat_rectangle", w, h, c), _floats(0.1, 50.0), _floats(0.1, 50.0), array_of((3,), -5, 5)),
    st.builds(lambda v: call("SailTensors.from_mesh", v, MESH_T), st.just(MESH_V)),
    st.builds(lambda r, a, n, m: call("SailTensors.circular_billowed_quadrature", r, a, n, m),
              _floats(1.0, 50.0), _floats(-0.3, 0.3), st.integers(1, 12), st.integers(1, 24)),
    st.just(call("SailTensors.from_obj", ("file", "valid_obj"))),
)
bad_tensors_recipe = st.one_of(
    st.builds(lambda a: call("SailTensors.flat_plate", a), bad_real),
    st.builds(lambda s, b: call("SailTensors.four_quadrant", s, b), bad_real, _floats(0.0, 0.1)),
    st.builds(lambda s, b: call("SailTensors.quadrant", s, b), _floats(1.0, 100.0), bad_real),
    st.builds(lambda r, a: call("SailTensors.circular_billowed", r, a), bad_real, bad_real),
)
tensors = st.one_of(good_tensors, good_tensors, good_tensors, bad_tensors_recipe)

good_optics = st.one_of(
    st.just(call("Optics.ideal")),
    st.builds(lambda *a: call("Optics", *a), _floats(0.0, 1.0), _floats(0.0, 1.0), _floats(0.0, 1.0), _floats(0.0, 1.0),
              _floats(0.01, 1.0), _floats(0.01, 1.0)),
    st.just(call("Optics", 0.9, 1.0, 0.8, 0.5, 0.05, 0.3)),
)
good_pressure = st.one_of(st.just(call("SolarPressure.point_source")), st.just(call("SolarPressure.finite_disk")),
                          st.builds(lambda p: call("SolarPressure.point_source", p), _floats(1e-7, 1e-4)))
good_sail = st.one_of(
    st.builds(lambda t, o: call("Sail", t, o), good_tensors, good_optics),
    st.builds(lambda t, o, p: call("Sail", t, o, p), good_tensors, good_optics, good_pressure),
    st.builds(lambda a, b: call("Sail.from_parts", [a, b]), st.tuples(good_tensors, good_optics), st.tuples(good_tensors, good_optics)),
)
STUDY_SAIL = call("Sail", call("SailTensors.four_quadrant", 100.0, 0.04), call("Optics", 0.9, 1.0, 0.8, 0.5, 0.05, 0.3),
                  call("SolarPressure.finite_disk"))
sails = st.one_of(good_sail, good_sail, good_sail,
                  st.builds(lambda t, o: call("Sail", t, o), tensors, good_optics))
bad_object = st.sampled_from([None, 1.0, "sail", [], object(), call("Optics.ideal"), call("SolarPressure.point_source"),
                              call("SailTensors.flat_plate", 1.0)])

# crafted pickle states


def _cone_base():
    return call("SailTensors.circular_billowed", 5.0, 0.2)


def _facet_base():
    return call("SailTensors.from_mesh", MESH_V, MESH_T)


# A pickle state is the core's JSON document {"schema_version": 1, "type": ..., "data": {...}};
# the ops of fuzz_harness.rebuild change it: at a named path (the tables below), at the k-th
# leaf, array or field of any document (GENERIC_STATE_OPS), or the whole text (GARBAGE_STATES).
D = ("data",)
FACETS = D + ("regions", 0, "facets")
NORMALS = D + ("regions", 0, "normals")
HUGE_JSON = 10**400  # written in full: a number no f64 holds
JSON_BAD = [NAN, INF, -INF, HUGE_JSON, -HUGE_JSON, -1.0, 0.0, -0.0, 5e-324, 1e308, -1e308, 2**64, -1, 1.5, "x", "", "NaN",
            None, True, False, [], {}, [1.0, 2.0], [[NAN, 0.0, 0.0]], [None], {"kind": "bogus"}]

STATE_OPS_TENSOR = [
    [("set", D + ("j1",), np.array([NAN, 0.0, 0.0]))],
    [("set", D + ("j1",), [0.0, 0.0, HUGE_JSON])],
    [("set", D + ("j2",), np.full(9, INF))],
    [("set", D + ("j2",), np.ones(8))],
    [("set", D + ("j3",), np.zeros((3, 3)))],
    [("set", D + ("l",), "x")],
    [("set", D + ("reference_point",), np.array([NAN, 0.0, 0.0]))],
    [("set", D + ("regions",), None)],
    [("set", D + ("regions",), [])],
    [("set", D + ("regions",), [1, 2])],
    [("del", D + ("j1",))],
    [("del", D + ("regions",))],
    [("set", D + ("k3",), np.full((3, 3, 3), 1e308))],
    [("set", D + ("bogus",), 1.0)],
]
STATE_OPS_FACETS = [
    [("set", FACETS + ("areas", 0), NAN)],
    [("set", FACETS + ("areas", 0), -1.0)],
    [("set", FACETS + ("areas", 0), HUGE_JSON)],
    [("set", FACETS + ("areas",), [0.5])],
    [("set", FACETS + ("areas",), [])],
    [("set", FACETS + ("areas",), [0.5, 0.5, 0.5, 0.5])],
    [("set", FACETS + ("normals",), np.zeros((3, 3)))],
    [("set", FACETS + ("normals",), np.full((3, 3), NAN))],
    [("set", FACETS + ("normals",), np.ones((1, 3)))],
    [("set", FACETS + ("normals", 0), [0.0, 0.0, 2.0])],
    [("set", FACETS + ("centroids",), np.full((5, 3), 1.0))],
    [("set", FACETS + ("centroids",), np.full((3, 3), INF))],
    [("set", FACETS + ("exact",), "yes")],
    [("set", D + ("regions", 0, "facets"), "x")],
    [("set", NORMALS + ("normals",), np.zeros((0, 3)))],
    [("set", NORMALS + ("normals",), np.full((2, 3), NAN))],
    [("set", NORMALS + ("bound_half_angle",), -1.0)],
    [("set", NORMALS + ("bound_axis",), [0.0, 0.0, -1.0])],
    [("del", NORMALS + ("bound_axis",))],
    [("set", NORMALS + ("kind",), "bogus")],
    [("set", NORMALS + ("kind",), "cone")],
    [("del", D + ("regions", 0, "facets"))],
]
STATE_OPS_CONE = [
    [("set", NORMALS + ("half_angle",), NAN)],
    [("set", NORMALS + ("half_angle",), -1.0)],
    [("set", NORMALS + ("half_angle",), 10.0)],
    [("set", NORMALS + ("half_angle",), INF)],
    [("set", NORMALS + ("axis",), np.zeros(3))],
    [("set", NORMALS + ("axis",), np.array([NAN, 0.0, 1.0]))],
    [("set", NORMALS + ("axis",), np.ones(4))],
    [("set", NORMALS + ("kind",), "finite")],
    [("set", NORMALS + ("kind",), 3)],
    [("set", D + ("regions", 0, "facets"), {"normals": [[1.0, 1.0, 1.0]], "areas": [1.0], "centroids": [[1.0, 1.0, 1.0]], "exact": True})],
]
STATE_OPS_ENVELOPE = [
    [("set", ("schema_version",), 2)],
    [("set", ("schema_version",), "1")],
    [("set", ("schema_version",), -1)],
    [("del", ("schema_version",))],
    [("set", ("type",), "sail")],
    [("set", ("type",), "optics")],
    [("set", ("type",), None)],
    [("del", ("data",))],
    [("set", ("data",), [])],
    [("set", ("data",), None)],
    [("set", ("bogus",), 1)],
    [("set", (), [1, 2])],
    [("set", (), "state")],
]
GARBAGE_STATES = [[("text", t)] for t in ["", "garbage", "{", "[1, 2]", "{}", "null", "1e999", "NaN", '{"schema_version": 1}',
                                          b"\xff\xfe", b"", "\x00", "{" * 10_000, 3.0, None, ["x"]]]
GENERIC_STATE_OPS = st.one_of(
    st.builds(lambda k, x: [("leaf", k, x)], st.integers(0, 10**4), st.sampled_from(JSON_BAD)),
    st.builds(lambda k, n: [("resize", k, n)], st.integers(0, 10**4), st.sampled_from([0, 1, 2, 4, 7])),
    st.builds(lambda k: [("drop", k)], st.integers(0, 10**4)),
    st.builds(lambda k, j, x, y: [("leaf", k, x), ("leaf", j, y)], st.integers(0, 10**4), st.integers(0, 10**4),
              st.sampled_from(JSON_BAD), st.sampled_from(JSON_BAD)),
    st.sampled_from(STATE_OPS_ENVELOPE + GARBAGE_STATES),
)


def _cone_base():
    return call("SailTensors.circular_billowed", 5.0, 0.2)


def _facet_base():
    return call("SailTensors.from_mesh", MESH_V, MESH_T)


def crafted_tensors_state() -> st.SearchStrategy:
    return st.one_of(
        st.builds(lambda ops: (_facet_base(), ops), st.sampled_from(STATE_OPS_TENSOR + STATE_OPS_FACETS)),
        st.builds(lambda ops: (_cone_base(), ops), st.sampled_from(STATE_OPS_TENSOR + STATE_OPS_CONE)),
        st.builds(lambda b, ops: (b, ops), st.sampled_from([_facet_base(), _cone_base()]), GENERIC_STATE_OPS),
    )


def crafted_state(target: str, bases: st.SearchStrategy, ops: st.SearchStrategy) -> st.SearchStrategy:
    """(recipe, False) of ``pickle:Class`` from a base object and ops: targeted or generic."""
    return st.builds(lambda b, o: (call(target, b, o), False), bases, st.one_of(ops, GENERIC_STATE_OPS))


# --------------------------------------------------------------------------------------------
# the table
# --------------------------------------------------------------------------------------------


@dataclass
class P:
    """One parameter: its name, valid values, bad values; optional ones may be left out;
    keyword ones are passed by name."""

    name: str
    good: st.SearchStrategy
    bad: st.SearchStrategy
    optional: bool = False
    keyword: bool = False


@dataclass
class Entry:
    name: str
    params: list = field(default_factory=list)
    recv: Optional[st.SearchStrategy] = None
    bad_recv: Optional[st.SearchStrategy] = None
    target: Optional[str] = None
    weight: float = 1.0
    joint: Optional[st.SearchStrategy] = None  # draws a dict of valid values for several params
    custom: Optional[st.SearchStrategy] = None  # draws (recipe, all_good) itself
    must_succeed: bool = True  # some all-valid call must return
    post: Optional[Any] = None  # post(args, kwargs): makes all-valid arguments consistent

    @property
    def tgt(self) -> str:
        return self.target or self.name


ENTRIES: dict = {}


def entry(name: str, *params: P, **kw: Any) -> Entry:
    e = Entry(name, list(params) + list(kw.pop("params", [])), **kw)
    ENTRIES[name] = e
    return e


def R(name, lo, hi, optional=False, keyword=False):
    return P(name, good_real(lo, hi), bad_real, optional, keyword)


def I(name, lo, hi, optional=False, keyword=False):  # noqa: E741,E743
    return P(name, good_int(lo, hi), bad_int, optional, keyword)


def V(name, lo=-10.0, hi=10.0, batch=False, min_norm=0.0, optional=False, good=None):
    bad = bad_array((3,), wrong_shapes=[s for s in WRONG_SHAPES if not (batch and len(s) == 2 and s[1] == 3 and s[0] > 0)])
    return P(name, good if good is not None else good_vec(lo, hi, batch, min_norm), bad, optional)


def C(name, choices, optional=False, keyword=False):
    return P(name, st.sampled_from(choices), bad_choice, optional, keyword)


def B(name, optional=True):
    return P(name, st.booleans(), bad_bool, optional)


VALIDITY = C("validity", ["error", "facet_sum", "unchecked"], optional=True)
DIST = P("distance_m", good_real(0.05 * AU, 40 * AU), bad_scalar_or_array())
DIST_F = P("distance_m", good_real(0.05 * AU, 40 * AU), bad_real)
RHAT = P("r_hat", dirs(lit_dir), bad_array((3,)))
RHAT1 = P("r_hat", dirs(lit_dir, batch=False), bad_array((3,)))
PART = P("part", st.just(0), bad_int, optional=True)

# --- optics and pressure
entry("Optics", R("rho", 0, 1), R("s", 0, 1), R("b_front", 0, 1), R("b_back", 0, 1), R("eps_front", 0.01, 1), R("eps_back", 0.01, 1))
entry("Optics.ideal")
entry("Optics.flipped", recv=good_optics)
entry("SolarPressure.point_source", R("p_1au_n_m2", 1e-7, 1e-3, optional=True))
entry("SolarPressure.finite_disk", R("p_1au_n_m2", 1e-7, 1e-3, optional=True))
for _m in ("pressure", "derivative"):
    entry(f"SolarPressure.{_m}", P("distance_m", st.one_of(good_real(0.01 * AU, 100 * AU), array_of((3,), 0.01 * AU, 100 * AU)), bad_scalar_or_array()),
          recv=good_pressure)

# --- tensors: constructors
entry("SailTensors.flat_plate", R("area_m2", 1e-3, 1e6))
entry("SailTensors.flat_rectangle", R("width_m", 0.01, 100), R("height_m", 0.01, 100), V("centre", optional=True))
entry("SailTensors.circular_billowed", R("radius", 0.1, 100), R("alpha_max", -0.5, 0.5))
entry("SailTensors.circular_billowed_quadrature", R("radius", 0.1, 100), R("alpha_max", -0.5, 0.5),
      I("nodes_r", 1, 24, optional=True), I("nodes_theta", 1, 48, optional=True))
entry("SailTensors.four_quadrant", R("side", 0.1, 200), R("billow", 0, 0.2))
entry("SailTensors.quadrant", R("side", 0.1, 200), R("billow", 0, 0.2))


def _mesh_good():
    verts = st.integers(3, 8).flatmap(lambda n: array_of((n, 3), -10, 10))
    return verts.flatmap(lambda v: st.tuples(st.just(v), st.lists(st.lists(st.integers(0, len(v) - 1), min_size=3, max_size=3, unique=True),
                                                                   min_size=1, max_size=6).map(np.array)))


TRI_BAD = st.one_of(st.sampled_from([np.array([[0, 1, 9]]), np.array([[-1, 0, 1]]), np.array([[0.5, 1, 2]]), np.array([[0, 1]]),
                                     np.array([], dtype=int), np.zeros((0, 3), dtype=int), np.array([[2**63, 0, 1]], dtype=np.uint64),
                                     np.array([[NAN, 0, 1]]), np.array([[1e300, 0, 1]]), [[0, 1, 2.0000001]], "0 1 2",
                                     np.array([[0, 0, 0]]), lazy("zeros", (2_000_000, 3), "int64")]), bad_array((1, 3)))
VERT_BAD = bad_array((3, 3), base=st.just(MESH_V[:3].copy()), wrong_shapes=[(3,), (2, 2), (3, 4), (0, 3), (3, 3, 3)])
entry("SailTensors.from_mesh", joint=_mesh_good().map(lambda vt: {"vertices": vt[0], "triangles": vt[1]}),
      params=[P("vertices", st.just(MESH_V), VERT_BAD), P("triangles", st.just(MESH_T), TRI_BAD)])
entry("SailTensors.from_mesh_groups",
      joint=_mesh_good().flatmap(lambda vt: st.lists(st.integers(0, 3), min_size=len(vt[1]), max_size=len(vt[1])).map(
          lambda g: {"vertices": vt[0], "triangles": vt[1], "groups": np.unique(g, return_inverse=True)[1].ravel()})),
      params=[P("vertices", st.just(MESH_V), VERT_BAD), P("triangles", st.just(MESH_T), TRI_BAD),
              P("groups", st.just(np.array([0, 1, 0])), st.one_of(bad_array((3,)), st.sampled_from(
                  [np.array([-1, 0, 0]), np.array([2**40, 0, 1]), np.array([0.5, 0, 0]), np.array([0, 1]), lazy("arange", 2_000_000)])))])
MESH_FILES = ["valid_obj", "valid_stl_ascii", "valid_stl_binary"]
BAD_FILES = st.one_of(
    st.sampled_from([("file", k) for k in ["empty", "garbage", "obj_no_faces", "obj_bad_index", "obj_zero_index", "obj_negative_index",
                                           "obj_huge_index", "obj_nan_vertex", "obj_inf_vertex", "obj_huge_vertex", "obj_degenerate",
                                           "obj_text", "obj_two_vertex_face", "obj_polygon", "stl_huge_count", "stl_truncated", "stl_nan",
                                           "stl_ascii_bad", "stl_ascii_unterminated", "directory", "valid_obj", "valid_stl_binary",
                                           "valid_stl_ascii"]]),
    st.sampled_from(["/dev/zero", "/dev/null", "/nonexistent/mesh.obj", "", "\0", "a\0b.obj", 3, None, b"/dev/null", ["x.obj"]]),
)
entry("SailTensors.from_obj", P("path", st.sampled_from([("file", "valid_obj"), ("file", "obj_polygon")]), BAD_FILES))
entry("SailTensors.from_stl", P("path", st.sampled_from([("file", "valid_stl_ascii"), ("file", "valid_stl_binary")]), BAD_FILES))


def _facets_good():
    n = st.integers(1, 5)
    return n.flatmap(lambda k: st.tuples(st.lists(lit_dir, min_size=k, max_size=k).map(lambda d: -np.array(d)),
                                          array_of((k,), 1e-3, 10.0), array_of((k, 3), -5, 5)))


entry("SailTensors.from_facets",
      joint=_facets_good().map(lambda t: {"normals": t[0], "areas": t[1], "centroids": t[2]}),
      params=[P("normals", st.just(np.array([[0.0, 0.0, 1.0]])), bad_array((1, 3))),
              P("areas", st.just(np.array([1.0])), st.one_of(bad_array((1,)), st.sampled_from([np.array([-1.0]), np.array([0.0]), np.array([1.0, 2.0])]))),
              P("centroids", st.just(np.zeros((1, 3))), bad_array((1, 3))),
              B("exact")])
_ARR_NAMES = [("j1", (3,)), ("j2", (3, 3)), ("j3", (3, 3, 3)), ("k2", (3, 3)), ("k3", (3, 3, 3)), ("l", (3, 3))]
entry("SailTensors.from_arrays",
      joint=good_tensors.map(lambda t: {n: call("h:attribute", t, n) for n, _ in _ARR_NAMES}),
      params=[P(n, array_of(s, -1e3, 1e3), bad_array(s, wrong_shapes=[(3,), (3, 3), (3, 3, 3), (2, 2), (0,)])) for n, s in _ARR_NAMES]
      + [V("reference_point", optional=True)])
def _probe(t: tuple, how: str) -> tuple:
    """The rebuilt tensors ``t`` alone, or used: a crafted state that is accepted must not give
    non-finite forces or lit tests."""
    if how == "alone":
        return t
    if how == "is_lit":
        return call("SailTensors.back_lit_count", np.array([[0.0, 0.0, -1.0], [0.3, 0.0, -0.95]]), recv=t)
    return call("Sail.force", [0.2, 0.0, -0.98], AU, validity=how, recv=call("Sail", t, call("Optics.ideal")))


entry("pickle:SailTensors", custom=st.builds(
    lambda bo, how: (_probe(call("pickle:SailTensors", bo[0], bo[1]), how), False),
    crafted_tensors_state(), st.sampled_from(["alone", "is_lit", "facet_sum", "unchecked"])), must_succeed=False)
OPTICS_FIELDS = ["rho", "s", "b_front", "b_back", "eps_front", "eps_back"]
entry("pickle:Optics", custom=crafted_state(
    "pickle:Optics", st.just(call("Optics", 0.9, 1.0, 0.8, 0.5, 0.05, 0.3)),
    st.builds(lambda f, x: [("set", D + (f,), x)], st.sampled_from(OPTICS_FIELDS), bad_real)), must_succeed=False)
entry("pickle:SolarPressure", custom=crafted_state(
    "pickle:SolarPressure", st.sampled_from([call("SolarPressure.point_source"), call("SolarPressure.finite_disk")]),
    st.one_of(st.builds(lambda x: [("set", D + ("p_1au_n_m2",), x)], bad_real),
              st.builds(lambda x: [("set", D + ("kind",), x)], bad_choice))), must_succeed=False)
PART0 = D + ("parts", 0)
entry("pickle:Sail", custom=crafted_state(
    "pickle:Sail", st.just(STUDY_SAIL),
    st.one_of(st.builds(lambda x: [("set", D + ("parts",), x)], st.sampled_from([[], None, [[1, 2]], [[]], "x", [{}], [{"tensors": {}}]])),
              st.builds(lambda f, x: [("set", PART0 + ("optics", f), x)], st.sampled_from(OPTICS_FIELDS), st.sampled_from(JSON_BAD)),
              st.builds(lambda ops: [(op[0], PART0 + ("tensors",) + tuple(op[1][1:])) + tuple(op[2:]) for op in ops],
                        st.sampled_from(STATE_OPS_TENSOR)),
              st.builds(lambda x: [("set", D + ("pressure", "p_1au_n_m2"), x)], st.sampled_from(JSON_BAD)),
              st.just([("set", D + ("parts", 1), {"tensors": {}, "optics": {}})]))), must_succeed=False)
PLATE_FIELDS = ["a0", "area_to_mass", "sigma_n", "sigma_t", "vb_over_v"]
entry("pickle:FlatPlate", custom=crafted_state(
    "pickle:FlatPlate", st.sampled_from([call("FlatPlate", 2e-4, 25.79), call("FlatPlate", 1e-5, 2.0, 0.3, 1.0, 0.0)]),
    st.builds(lambda f, x: [("set", D + (f,), x)], st.sampled_from(PLATE_FIELDS), st.one_of(bad_real, st.sampled_from(JSON_BAD)))),
    must_succeed=False)
entry("pickle:Nrlmsise00", custom=crafted_state(
    "pickle:Nrlmsise00", st.just(call("Nrlmsise00")),
    st.sampled_from([[("set", D + ("switches",), [1] * 24)], [("set", D + ("f107",), 150.0)], [("set", D, [])]])),
    must_succeed=False)
MISSION_FIELDS = ["altitude_m", "a0", "days", "law", "mode", "attitude", "hold_s", "shadow", "j2", "atmosphere",
                  "floor_altitude_m", "sample_days", "rtol", "averaged_rtol", "sun_longitude_deg", "f107", "f107_average", "ap"]
entry("pickle:Mission", custom=crafted_state(
    "pickle:Mission", st.just(call("Mission.leo_inclination", 7e5, 2e-4, 0.05)),
    st.one_of(st.builds(lambda f, x: [("set", D + (f,), x)], st.sampled_from(MISSION_FIELDS),
                        st.one_of(bad_real, st.sampled_from(JSON_BAD), bad_choice)),
              st.builds(lambda f: [("del", D + (f,))], st.sampled_from(MISSION_FIELDS)),
              st.just([("set", D + ("bogus",), 1.0)]))),
    must_succeed=False)
CENTRE_FIELDS = ["r_l", "residual_l", "r_l_iso", "lambda_l", "residual_l_iso", "r_k2", "residual_k2", "rank_k2", "r_k3", "residual_k3",
                 "rank_k3"]
entry("pickle:CentresOfPressure", custom=crafted_state(
    "pickle:CentresOfPressure", good_tensors.map(lambda t: call("SailTensors.centres_of_pressure", recv=t)),
    st.builds(lambda f, x: [("set", D + (f,), x)], st.sampled_from(CENTRE_FIELDS),
              st.one_of(st.sampled_from(JSON_BAD), st.sampled_from([4, 2**64, -0.5, [NAN, 0.0, 0.0], [1.0, 2.0, 3.0, 4.0]])))),
    must_succeed=False)
RUN_COLUMNS = ["t_s", "r_m", "v_m_s", "a_m", "e", "energy_j_kg"]
SHORT_RUN = call("heliocentric_run", STUDY_SAIL, mass_kg=80.0, days=0.5, law="flat_sail", sample_days=0.1)
entry("pickle:HeliocentricRun", custom=crafted_state(
    "pickle:HeliocentricRun", st.just(SHORT_RUN),
    st.one_of(st.builds(lambda c, i, x: [("set", D + (c, i), x)], st.sampled_from(RUN_COLUMNS), st.integers(0, 5), st.sampled_from(JSON_BAD)),
              st.builds(lambda c, n: [("set", D + (c,), [[1.0, 0.0, 0.0] if c in ("r_m", "v_m_s") else 0.0] * n)],
                        st.sampled_from(RUN_COLUMNS), st.sampled_from([0, 1, 3, 9])),
              st.builds(lambda f, x: [("set", D + (f,), x)], st.sampled_from(["mass_kg", "days"]), st.one_of(bad_real, st.sampled_from(JSON_BAD))),
              st.builds(lambda f, x: [("set", D + ("summary", f), x)],
                        st.sampled_from(["law", "final_t_s", "final_a_au", "final_e", "final_energy_km2_s2", "initial_energy_km2_s2",
                                         "final_r_au", "stats"]), st.sampled_from(JSON_BAD)),
              st.builds(lambda f, x: [("set", D + ("summary", "stats", f), x)], st.sampled_from(["accepted", "rejected", "failed", "evaluations"]),
                        st.sampled_from([-1, 1.5, 2**64, None, "3"])),
              st.just([("set", D + ("t_s", 2), 0.0)]))),
    must_succeed=False, weight=0.5)

# --- tensors: methods
entry("SailTensors.about", V("point", -100, 100), recv=tensors)
entry("SailTensors.translated", V("offset", -100, 100), recv=tensors)
entry("SailTensors.rotated", P("rotation", rotations, bad_array((3, 3), base=rotations, wrong_shapes=[(3,), (2, 2), (3, 4), (0, 3), (3, 3, 3)])
                               | st.sampled_from([np.eye(3) * 2, np.zeros((3, 3)), -np.eye(3), np.ones((3, 3))])), recv=tensors)
entry("SailTensors.combined", P("other", good_tensors, bad_object), recv=tensors)
entry("SailTensors.__add__", P("other", good_tensors, bad_object), recv=tensors)
entry("SailTensors.back_lit_count", P("r_hat", dirs(any_dir), bad_array((3,))), recv=tensors)
entry("SailTensors.is_lit", P("r_hat", dirs(any_dir), bad_array((3,))), recv=tensors)
entry("SailTensors.centres_of_pressure", recv=tensors)
entry("SailTensors.reduced", P("centres", st.one_of(st.none(), good_tensors.map(lambda t: call("SailTensors.centres_of_pressure", recv=t))),
                               bad_object, optional=True), recv=tensors)
entry("SailTensors.slice", C("name", ["j3", "k3"]), P("k", st.integers(0, 2), bad_int), recv=tensors)
TENSOR_FILE_BAD = st.one_of(BAD_FILES, st.sampled_from([("file", "toml_valid"), "/dev/zero", "/dev/null", "", "\0", 3, None,
                                                       b"t.json", ["t.json"], call("h:out_path", "never-written.json")]))
entry("SailTensors.save", P("path", st.just(call("h:out_path", "tensors.json")),
                            st.sampled_from([None, 3, "", "\0", b"t.json", ["t.json"], "/nonexistent/folder/t.json", ("file", "directory")])),
      recv=good_tensors, weight=0.3)
entry("SailTensors.load", P("path", good_tensors.map(lambda t: call("h:saved_tensors", t)), TENSOR_FILE_BAD), weight=0.3)

# --- sail
entry("Sail", P("tensors", good_tensors, st.one_of(bad_object, bad_tensors_recipe)), P("optics", good_optics, bad_object),
      P("pressure", good_pressure, bad_object, optional=True))
entry("Sail.from_parts", P("parts", st.lists(st.tuples(good_tensors, good_optics), min_size=1, max_size=3),
                           st.sampled_from([[], None, "x", [1], [()], [(call("Optics.ideal"), call("SailTensors.flat_plate", 1.0))],
                                            [(call("SailTensors.flat_plate", 1.0),)], [[call("SailTensors.flat_plate", 1.0), call("Optics.ideal"), 1]]])),
      P("pressure", good_pressure, bad_object, optional=True))
entry("Sail.with_pressure", P("pressure", good_pressure, bad_object), recv=sails)
entry("Sail.reduced", recv=sails)
for _m in ("force", "moment", "force_and_moment", "centre_of_pressure_line", "force_jacobian", "moment_jacobian", "distance_partials"):
    entry(f"Sail.{_m}", RHAT, DIST, VALIDITY, recv=sails)
entry("Sail.moment_about", RHAT, DIST, V("point", -100, 100), VALIDITY, recv=sails)
for _m in ("force_optics_jacobian", "moment_optics_jacobian"):
    entry(f"Sail.{_m}", RHAT, DIST, PART, VALIDITY, recv=sails)
for _m in ("tensor_partials", "centre_partials"):
    entry(f"Sail.{_m}", RHAT1, DIST_F, PART, VALIDITY, recv=sails)
entry("Sail.angle_partials", R("alpha", 0, 1.25), R("delta", -math.pi, math.pi), DIST_F, VALIDITY, recv=sails)

# --- guidance
SAIL_P = P("sail", sails, bad_object)
entry("max_force_attitude", SAIL_P, B("planar"))
entry("max_force_stationary_points", SAIL_P, B("planar"))
entry("max_dot_attitude", SAIL_P, V("d", -1, 1, min_norm=0.1), V("sun_to_sail", -1, 1, min_norm=0.1), P("distance_m", good_real(0.1 * AU, 10 * AU), bad_real, optional=True))
entry("max_energy_alpha", SAIL_P, R("e_sin_f", -0.9, 0.9), R("one_plus_e_cos_f", 0.1, 1.9))
entry("energy_law_cubic", P("tensors", tensors, bad_object))
entry("optics_dependences", P("optics", good_optics, bad_object))
entry("optics_rank", P("jacobian", st.one_of(array_of((3, 6), -1, 1), st.just(np.zeros((3, 6)))),
                       bad_array((3, 6), wrong_shapes=[(3,), (3, 3), (6, 3), (0, 6), (3, 6, 1)])))
entry("planar_attitude", joint=rotations.flatmap(lambda m: good_real(-1.5, 1.5).map(
    lambda a: {"r_hat": m[:, 0], "theta_hat": m[:, 1], "h_hat": m[:, 2], "alpha": a})),
      params=[V("r_hat"), V("theta_hat"), V("h_hat"), R("alpha", -1.5, 1.5)])

# --- heliocentric runs


def _consistent_run(args: list, kwargs: dict) -> None:
    """alpha only with the fixed law (and always with it); r0_m and v0_m_s together."""
    if kwargs.get("law") == "fixed":
        kwargs.setdefault("alpha", 0.3)
    else:
        kwargs.pop("alpha", None)
    if ("r0_m" in kwargs) != ("v0_m_s" in kwargs):
        kwargs.pop("r0_m", None)
        kwargs.pop("v0_m_s", None)


LAWS = ["max_energy", "max_energy_3d", "flat_sail", "fixed"]
entry("heliocentric_run",
      joint=helio_state.map(lambda s: {"r0_m": s[0], "v0_m_s": s[1]}),
      params=[SAIL_P, R("mass_kg", 20, 2000, keyword=True), R("days", 0.05, 3, keyword=True), C("law", LAWS, keyword=True),
              P("alpha", good_real(0, 1.2), bad_real, optional=True, keyword=True),
              P("rtol", good_real(1e-12, 1e-6), bad_real, optional=True, keyword=True),
              P("mu_m3_s2", good_real(0.5 * MU_SUN, 2 * MU_SUN), bad_real, optional=True, keyword=True),
              P("r0_m", good_vec(), bad_array((3,)), optional=True, keyword=True),
              P("v0_m_s", good_vec(), bad_array((3,)), optional=True, keyword=True),
              P("sample_days", good_real(0.05, 1.0), bad_real, optional=True, keyword=True),
              P("validity", st.sampled_from(["unchecked", "facet_sum", "error"]), bad_choice, optional=True, keyword=True)],
      weight=0.6, post=_consistent_run)
RUNS = st.builds(lambda law, d: call("heliocentric_run", STUDY_SAIL, mass_kg=80.0, days=d, law=law, alpha=0.5 if law == "fixed" else None),
                 st.sampled_from(LAWS), _floats(0.05, 2.0))
entry("HeliocentricRun.__len__", recv=RUNS, weight=0.3)

# --- LEO: plate, atmosphere, optima
entry("FlatPlate", R("a0", 1e-7, 1e-2), R("area_to_mass", 1e-3, 100), R("sigma_n", 0, 1, optional=True), R("sigma_t", 0, 1, optional=True),
      R("vb_over_v", 0, 0.5, optional=True))
entry("FlatPlate.area_to_mass_from_a0", R("a0", 1e-7, 1e-2), R("eta", 0.1, 2, optional=True), R("p_n_m2", 1e-6, 1e-4, optional=True))
PLATES = st.one_of(st.just(call("FlatPlate", 2e-4, 25.79)),
                   st.builds(lambda a, m: call("FlatPlate", a, m), _floats(1e-7, 1e-2), _floats(1e-3, 100)))
UNIT = dirs(any_dir)
UNIT1 = dirs(any_dir, batch=False)
entry("FlatPlate.srp_acceleration", P("normal_tnh", UNIT, bad_array((3,))), P("sun_tnh", UNIT1, bad_array((3,))), recv=PLATES)
entry("FlatPlate.aero_acceleration", P("normal_tnh", UNIT, bad_array((3,))),
      P("density", good_real(0, 1e-6), bad_scalar_or_array()), P("speed", good_real(0, 2e4), bad_scalar_or_array()), recv=PLATES)
entry("FlatPlate.aero_acceleration_relative", P("normal_tnh", UNIT, bad_array((3,))), R("density", 0, 1e-6),
      V("velocity", -1e4, 1e4, batch=True), recv=PLATES)
entry("FlatPlate.acceleration", P("normal_tnh", UNIT, bad_array((3,))), P("sun_tnh", UNIT1, bad_array((3,))), R("density", 0, 1e-6),
      R("speed", 0, 2e4), recv=PLATES)
entry("ExponentialAtmosphere")
ALT = P("altitude_m", st.one_of(good_real(0, 1.5e6), array_of((4,), 0, 1.5e6)), bad_scalar_or_array())
entry("ExponentialAtmosphere.density", ALT, recv=st.just(call("ExponentialAtmosphere")))
entry("ExponentialAtmosphere.scale_height", ALT, recv=st.just(call("ExponentialAtmosphere")))
entry("ExponentialAtmosphere.table")
entry("Nrlmsise00")
MSIS = [I("day_of_year", 1, 366), P("seconds_ut", st.one_of(good_real(0, 86400), array_of((3,), 0, 86400)), bad_scalar_or_array()),
        P("altitude_m", st.one_of(good_real(0, 1e6), array_of((3,), 0, 1e6)), bad_scalar_or_array()),
        R("latitude_rad", -math.pi / 2, math.pi / 2), R("longitude_rad", -math.pi, math.pi),
        R("f107_average", 60, 300), R("f107_previous_day", 60, 300),
        P("ap", st.one_of(good_real(0, 400), array_of((7,), 0, 400)), st.one_of(bad_array((7,)), bad_real, st.sampled_from([1e4, 1e6, -5.0]))),
        R("local_solar_time_h", 0, 24, optional=True)]
entry("Nrlmsise00.density", *MSIS, recv=st.just(call("Nrlmsise00")))
entry("Nrlmsise00.evaluate", *MSIS, recv=st.just(call("Nrlmsise00")))
SIGN = P("sign", st.sampled_from([1, -1]), bad_int, optional=True)
entry("srp_only_optimum", P("sun_tnh", UNIT, bad_array((3,))), SIGN)
entry("no_drag_solution", P("sun_tnh", UNIT, bad_array((3,))), SIGN)
entry("optimal_attitude", P("plate", PLATES, bad_object), P("sun_tnh", UNIT1, bad_array((3,))),
      P("density", good_real(0, 1e-10), bad_real, keyword=True), P("speed", good_real(6e3, 8e3), bad_real, keyword=True),
      P("radius", good_real(6.7e6, 7.4e6), bad_real, keyword=True), P("cos_theta", good_real(-1, 1), bad_real, keyword=True),
      C("objective", ["inclination", "-inclination", "a", "e", "perigee_radius", "raan"], optional=True, keyword=True),
      C("constraint", ["sma_nondecreasing", "perigee_nondecreasing", "none"], optional=True, keyword=True),
      weight=0.3)
SUNS = _forms(st.lists(any_dir, min_size=1, max_size=4).map(np.array))
entry("optimal_attitudes", P("plate", PLATES, bad_object), P("sun_tnh", SUNS, bad_array((2, 3))),
      P("density", good_real(0, 1e-10), bad_scalar_or_array(), keyword=True),
      P("speed", good_real(6e3, 8e3), bad_scalar_or_array(), keyword=True),
      P("radius", good_real(6.7e6, 7.4e6), bad_scalar_or_array(), keyword=True),
      P("cos_theta", good_real(-1, 1), bad_scalar_or_array(), keyword=True),
      C("objective", ["inclination", "-inclination", "a", "e", "perigee_radius", "raan"], optional=True, keyword=True),
      C("constraint", ["sma_nondecreasing", "perigee_nondecreasing", "none"], optional=True, keyword=True),
      P("trajectory", st.booleans(), bad_bool, optional=True, keyword=True),
      weight=0.3)
# sails whose normals lie in a cone below 90° (those the tensor attitude accepts)
CONE_SAILS = st.builds(lambda t, o: call("Sail", t, o), st.one_of(
    st.builds(lambda a: call("SailTensors.flat_plate", a), _floats(1.0, 500.0)),
    st.builds(lambda r, a: call("SailTensors.circular_billowed", r, a), _floats(1.0, 20.0), _floats(-0.3, 0.3)),
    st.builds(lambda r, a: call("SailTensors.circular_billowed_quadrature", r, a, 4, 16), _floats(1.0, 20.0),
              _floats(-0.3, 0.3))), good_optics)
entry("optimal_attitude_tensor", P("sail", CONE_SAILS, bad_object), R("mass_kg", 0.1, 100),
      P("sun_tnh", UNIT1, bad_array((3,))),
      P("density", good_real(0, 1e-10), bad_real, keyword=True), P("speed", good_real(6e3, 8e3), bad_real, keyword=True),
      P("radius", good_real(6.7e6, 7.4e6), bad_real, keyword=True), P("cos_theta", good_real(-1, 1), bad_real, keyword=True),
      C("objective", ["inclination", "-inclination", "a", "e", "perigee_radius", "raan"], optional=True, keyword=True),
      C("constraint", ["sma_nondecreasing", "perigee_nondecreasing", "none"], optional=True, keyword=True),
      C("dof", ["axis", "full"], optional=True, keyword=True),
      P("sigma_n", good_real(0, 1), bad_real, optional=True, keyword=True),
      P("sigma_t", good_real(0, 1), bad_real, optional=True, keyword=True),
      P("vb_over_v", good_real(0, 0.5), bad_real, optional=True, keyword=True),
      weight=0.15)
# at most two rows of the axis problem: a tensor solve takes tens of milliseconds
SUNS2 = _forms(st.lists(any_dir, min_size=1, max_size=2).map(np.array))
entry("optimal_attitudes_tensor", P("sail", CONE_SAILS, bad_object), R("mass_kg", 0.1, 100),
      P("sun_tnh", SUNS2, bad_array((2, 3))),
      P("density", good_real(0, 1e-10), bad_scalar_or_array(), keyword=True),
      P("speed", good_real(6e3, 8e3), bad_scalar_or_array(), keyword=True),
      P("radius", good_real(6.7e6, 7.4e6), bad_scalar_or_array(), keyword=True),
      P("cos_theta", good_real(-1, 1), bad_scalar_or_array(), keyword=True),
      C("objective", ["inclination", "-inclination", "a", "e", "perigee_radius", "raan"], optional=True, keyword=True),
      C("constraint", ["sma_nondecreasing", "perigee_nondecreasing", "none"], optional=True, keyword=True),
      C("dof", ["axis"], optional=True, keyword=True),
      P("trajectory", st.booleans(), bad_bool, optional=True, keyword=True),
      weight=0.05)
MISSION_P = [R("altitude_m", 3e5, 9e5, optional=True), R("a0", 5e-5, 5e-4, optional=True), R("days", 0.01, 0.1, optional=True),
             C("law", ["paper", "paper_perigee", "srp_only", "no_drag"], optional=True),
             C("mode", ["full", "averaged"], optional=True, keyword=True),
             C("attitude", ["recomputed", "held"], optional=True, keyword=True),
             P("hold_s", good_real(10, 600), bad_real, optional=True, keyword=True),
             C("shadow", ["off", "cylindrical", "conical"], optional=True, keyword=True),
             P("j2", st.booleans(), bad_bool, optional=True, keyword=True), C("atmosphere", ["exponential", "nrlmsise00", "none"], optional=True, keyword=True),
             P("floor_altitude_m", good_real(0, 1e5), bad_real, optional=True, keyword=True),
             P("sample_days", good_real(0.005, 0.05), bad_real, optional=True, keyword=True),
             P("rtol", good_real(1e-11, 1e-7), bad_real, optional=True, keyword=True),
             P("averaged_rtol", good_real(1e-10, 1e-4), bad_real, optional=True, keyword=True),
             P("sun_longitude_deg", good_real(-360, 360), bad_real, optional=True, keyword=True),
             P("f107", good_real(70, 250), bad_real, optional=True, keyword=True),
             P("f107_average", good_real(70, 250), bad_real, optional=True, keyword=True),
             P("ap", good_real(0, 200), bad_real, optional=True, keyword=True)]
entry("Mission.leo_inclination", *MISSION_P, weight=0.3)
MISSIONS = st.builds(lambda h, d, law: call("Mission.leo_inclination", h, 2e-4, d, law),
                     _floats(4e5, 8e5), _floats(0.01, 0.05), st.sampled_from(["paper", "srp_only", "no_drag"]))
entry("Mission.run", recv=MISSIONS, weight=0.2)
entry("table1", R("days", 0.002, 0.01), C("law", ["paper", "no_drag", "srp_only"], optional=True, keyword=True),
      C("mode", ["full", "averaged"], optional=True, keyword=True),
      C("shadow", ["off", "cylindrical"], optional=True, keyword=True), weight=0.1)
SWEEP_BAD = st.one_of(st.sampled_from([3, None, 2.5, "missions", b"x", [1.0], [None], [call("FlatPlate", 2e-4, 25.79)], {"a": 1},
                                       [call("Optics.ideal")]]),
                      st.builds(lambda m: [m, "mission"], MISSIONS))
entry("sweep", P("missions", st.lists(MISSIONS, max_size=3), SWEEP_BAD),
      P("executor", st.none(), st.sampled_from([1, "dask", object(), [], {}, call("Optics.ideal")]), optional=True),
      P("progress", st.none(), st.sampled_from(["yes", 3, 1.5, [], b"x"]), optional=True, keyword=True), weight=0.2)

# --- mission files and results


def _mission_doc(h, a, d, law, mode, shadow, j2, sample):
    return {"schema_version": 1, "orbit": {"altitude_m": h}, "sail": {"a0": a}, "law": {"name": law},
            "environment": {"shadow": shadow, "j2": j2}, "run": {"days": d, "mode": mode, "sample_days": sample}}


MISSION_DOCS = st.builds(_mission_doc, _floats(3e5, 9e5), _floats(5e-5, 5e-4), _floats(0.01, 0.1),
                         st.sampled_from(["paper", "srp_only", "no_drag"]), st.sampled_from(["full", "averaged"]),
                         st.sampled_from(["off", "cylindrical", "conical"]), st.booleans(), _floats(0.005, 0.05))
BAD_DOCS = st.one_of(
    st.builds(lambda k, x: {"orbit": {"altitude_m": 7e5}, "run": {k: x}}, st.sampled_from(["days", "sample_days", "rtol", "averaged_rtol", "floor_altitude_m"]),
              st.one_of(bad_real, st.sampled_from(WRONG))),
    st.builds(lambda x: {"orbit": {"altitude_m": x}}, st.one_of(bad_real, st.sampled_from([10**400, -(10**400)]))),
    st.builds(lambda x: {"sail": {"a0": x}}, bad_real),
    st.builds(lambda k, x: {"law": {k: x}}, st.sampled_from(["name", "attitude"]), bad_choice),
    st.builds(lambda x: {"law": {"attitude": "held", "hold_s": x}}, bad_real),
    st.builds(lambda k, x: {"environment": {k: x}}, st.sampled_from(["shadow", "atmosphere"]), bad_choice),
    st.builds(lambda x: {"environment": {"j2": x}}, bad_bool),
    st.sampled_from([3, None, [], "orbit", b"x", {"orbit": 3}, {"orbit": [1.0]}, {"bogus": {}}, {"orbit": {"altitude": 7e5}},
                     {"schema_version": 2}, {"schema_version": True}, {"schema_version": "1"}, {1: {}}, {"run": {"days": {"x": 1}}},
                     {"orbit": {"altitude_m": 7e5}, "sail": {"a0": 2e-4, "mass": 1.0}}]),
)
entry("Mission.from_dict", P("d", MISSION_DOCS, BAD_DOCS), weight=0.3)
TOML_GOOD = st.sampled_from([("file", "toml_valid"), ("file", "toml_full"), ("file", "toml_empty")])
TOML_BAD = st.one_of(
    st.sampled_from([("file", k) for k in ["toml_unknown_key", "toml_unknown_section", "toml_wrong_type", "toml_bool_number",
                                           "toml_out_of_range", "toml_nan", "toml_inf", "toml_huge_int", "toml_not_a_table", "toml_bad_law",
                                           "toml_schema_2", "toml_garbage", "toml_binary", "toml_nested", "directory", "valid_obj"]]),
    st.sampled_from(["/nonexistent/mission.toml", "", "\0", "a\0b.toml", "/dev/null", "/dev/zero", 3, None, b"/dev/null", ["m.toml"]]),
)
entry("Mission.from_toml", P("path", TOML_GOOD, TOML_BAD), weight=0.3)
entry("load_mission", P("path", TOML_GOOD, TOML_BAD), weight=0.3)
RESULTS = st.builds(lambda m: call("Mission.run", recv=m), MISSIONS)
OUT_BAD = st.sampled_from([None, 3, 1.5, "", "\0", "a\0b", b"r.csv", ["r.csv"], "/nonexistent/folder/r.csv", ("file", "directory")])
entry("MissionResult.to_csv", P("path", st.just(call("h:out_path", "result.csv")), OUT_BAD), recv=RESULTS, weight=0.2)
# Only the path checks (made before pyarrow is imported): pyarrow maps about 200 MB more of a
# worker's address space, under its 2 GiB cap, and the later large-array calls then run out.
# test_mission_file.py writes and reads the Parquet file back.
_PARQUET_PATHS = OUT_BAD.filter(lambda p: p not in ("/nonexistent/folder/r.csv", ("file", "directory")))
entry("MissionResult.to_parquet", P("path", _PARQUET_PATHS, _PARQUET_PATHS), recv=RESULTS, weight=0.2, must_succeed=False)

entry("aero_only_optimum", R("sigma_n", 0, 1, optional=True), R("sigma_t", 0, 1, optional=True), R("vb_over_v", 0, 0.5, optional=True), SIGN)

# --- LEO: frames and elements
ANG = st.one_of(good_real(-math.pi, math.pi), array_of((3,), -math.pi, math.pi))
entry("normal_from_angles", P("alpha", ANG, bad_scalar_or_array()), P("beta", ANG, bad_scalar_or_array()))
entry("angles_from_normal", P("v", UNIT, bad_array((3,))))
LEO_JOINT = leo_state.map(lambda s: {"r": s[0], "v": s[1]})
RV = [V("r", -4e7, 4e7, min_norm=6.6e6), V("v", -8e3, 8e3, min_norm=1e3)]
entry("tnh_frame", *RV, joint=LEO_JOINT)
entry("rth_frame", *RV, joint=LEO_JOINT)
entry("sun_tnh", *RV, V("sun_position", -2 * AU, 2 * AU, min_norm=0.5 * AU), joint=LEO_JOINT)
entry("relative_velocity", *RV, R("omega", 0, 1e-3, optional=True), joint=LEO_JOINT)
MU = R("mu", 3e14, 5e14, optional=True)
entry("keplerian_from_state", *RV, MU, joint=LEO_JOINT)
entry("equinoctial_from_state", *RV, MU, joint=LEO_JOINT)
entry("state_from_keplerian", R("a", 6.6e6, 4.2e7), R("e", 0, 0.9), R("i", 0, math.pi), R("raan", -math.pi, math.pi), R("argp", -math.pi, math.pi),
      R("true_anomaly", -math.pi, math.pi), MU)
entry("state_from_equinoctial", R("p", 6.6e6, 4.2e7), R("f", -0.6, 0.6), R("g", -0.6, 0.6), R("h", -1, 1), R("k", -1, 1), R("l", -10, 10), MU)
for _m in ("keplerian_rates", "equinoctial_rates"):
    entry(_m, *RV, V("acceleration", -1e-3, 1e-3), C("frame", ["tnh", "rth"], optional=True), MU, joint=LEO_JOINT)
entry("aero_force_moment", P("tensors", tensors, bad_object),
      P("velocity", dirs(lit_dir).map(lambda d: np.asarray(d, dtype=float) * -7.5e3), bad_array((3,))),
      P("density", good_real(0, 1e-8), bad_scalar_or_array()), R("sigma_n", 0, 1, optional=True), R("sigma_t", 0, 1, optional=True),
      R("vb_over_v", 0, 0.5, optional=True), VALIDITY)
entry("paper_sun_direction", P("t_s", st.one_of(good_real(0, 1e9), array_of((3,), 0, 1e9)), bad_scalar_or_array()),
      R("lambda0", -math.pi, math.pi, optional=True), R("period_s", 1e5, 1e9, optional=True), R("obliquity", 0, 0.5, optional=True))
entry("low_precision_sun", R("jd", 2.3e6, 2.6e6))
entry("julian_date", I("year", 1900, 2100), I("month", 1, 12), R("day", 1.0, 28.99))
entry("shadow_cylindrical", V("r", -4e7, 4e7, batch=True, min_norm=6.6e6), P("sun_direction", UNIT1, bad_array((3,))),
      R("body_radius_m", 1e5, 1e7, optional=True))
entry("shadow_conical", V("r", -4e7, 4e7, batch=True, min_norm=6.6e6), V("sun_position", -2 * AU, 2 * AU, min_norm=0.5 * AU),
      R("body_radius_m", 1e5, 1e7, optional=True), R("sun_radius_m", 1e8, 1e9, optional=True))
entry("j2_acceleration", V("r", -4e7, 4e7, batch=True, min_norm=6.6e6), R("mu", 3e14, 5e14, optional=True),
      R("radius_m", 6e6, 6.5e6, optional=True), R("j2", 0, 2e-3, optional=True))

# --- pure Python
entry("sun_direction", P("alpha", ANG, bad_scalar_or_array()), P("delta", ANG, bad_scalar_or_array(), optional=True))
RANGE_BAD = st.one_of(st.sampled_from([(1.0, 0.0), (0.0, 0.0), (NAN, 1.0), (0.0, INF), (-1e308, 1e308), (0.0,), "ab", None, 1.0, (0, 1, 2)]),
                      st.tuples(bad_real, st.just(1.0)))
entry("parametric_tensors",
      P("point", st.sampled_from([("fn", "surf_plane"), ("fn", "surf_dish")]),
        st.sampled_from([("fn", "surf_nan"), ("fn", "surf_huge"), ("fn", "surf_tiny"), ("fn", "surf_wrong_shape"), ("fn", "surf_degenerate"),
                         ("fn", "surf_complex"), None, 1.0])),
      P("u_range", st.tuples(_floats(-2, -0.1), _floats(0.1, 2)), RANGE_BAD), P("v_range", st.tuples(_floats(-2, -0.1), _floats(0.1, 2)), RANGE_BAD),
      I("nodes_u", 1, 12, optional=True), I("nodes_v", 1, 12, optional=True),
      P("tangents", st.sampled_from([None, ("fn", "tangents_plane")]), st.sampled_from([("fn", "tangents_nan"), 1.0, "x"]), optional=True))

# --- result records: built with their fields (valid: finite numbers), badly with the wrong fields


def _record_entry(name: str, fields: tuple) -> None:
    good = st.lists(_floats(-1e3, 1e3), min_size=len(fields), max_size=len(fields)).map(
        lambda xs: (call(name, **dict(zip(fields, xs))), True))
    bad = st.one_of(st.just((call(name, *range(len(fields) + 1)), False)),
                    st.just((call(name, bogus=1.0), False)),
                    st.just((call(name), False)),
                    st.just((call(name, 1.0, **{fields[0]: 2.0}), False)))
    entry(name, custom=st.one_of(good, good, bad))


# --------------------------------------------------------------------------------------------
# drawing one call
# --------------------------------------------------------------------------------------------


def draw_call(data: Any, e: Entry) -> tuple:
    """(recipe, all_valid) for one call of entry ``e``."""
    if e.custom is not None:
        return data.draw(e.custom)
    mode = data.draw(st.sampled_from(["good", "good", "one_bad", "one_bad", "many_bad"]))
    n = len(e.params) + (1 if e.recv is not None else 0)
    bad_set: set = set()
    if mode == "one_bad" and n:
        bad_set = {data.draw(st.integers(0, n - 1))}
    elif mode == "many_bad":
        bad_set = {i for i in range(n) if data.draw(st.booleans())}
    joint = data.draw(e.joint) if e.joint is not None else {}
    args, kwargs = [], {}
    omitted = False
    for i, p in enumerate(e.params):
        bad = i in bad_set
        if p.optional and not bad and data.draw(st.booleans()):
            omitted = True
            continue
        if bad:
            v = data.draw(p.bad)
        elif p.name in joint:
            v = joint[p.name]
        else:
            v = data.draw(p.good)
        if p.keyword or kwargs or (p.optional and (omitted or data.draw(st.booleans()))):
            kwargs[p.name] = v  # (after one keyword argument, the rest are keywords too)
        else:
            args.append(v)
    recv = None
    if e.recv is not None:
        recv_bad = len(e.params) in bad_set
        recv = data.draw((e.bad_recv or st.one_of(bad_tensors_recipe, bad_object.filter(lambda x: x is not None)))
                         if recv_bad and e.bad_recv is not None else e.recv)
        if recv_bad and e.bad_recv is None:
            bad_set.discard(len(e.params))
    if e.post is not None and not bad_set:
        e.post(args, kwargs)
    return call(e.tgt, *args, recv=recv, **kwargs), not bad_set


def _register_records() -> None:
    from solarsail import _results

    for name in _results.__all__:
        _record_entry(name, getattr(_results, name)._fields)


_register_records()

# --------------------------------------------------------------------------------------------
# running an entry
# --------------------------------------------------------------------------------------------


@dataclass
class EntryRun:
    name: str
    submitted: int = 0
    reached: int = 0
    returned: int = 0
    good_returned: int = 0
    raised: int = 0
    calls: int = 0
    hard: int = 0
    cut_short: bool = False
    failures: list = field(default_factory=list)


def run_entry(pool: Any, e: Entry, examples: int, book: Any, derandomize: bool = True, seed: Optional[int] = None,
              hard_cap: int = 2) -> EntryRun:
    """Draws ``examples`` calls of ``e`` with hypothesis and runs them on ``pool``; every rule
    violation goes into ``book`` (and the returned record). After ``hard_cap`` crashes or
    timeouts the entry stops (each costs a worker, or the whole time bound)."""
    from hypothesis import HealthCheck, Phase, given, seed as hseed, settings

    rec = EntryRun(e.name)

    def done(outcome: dict, good: bool) -> None:
        rec.calls += outcome.get("calls", 0)
        if outcome.get("reached"):
            rec.reached += 1
        if outcome.get("status") == "ok":
            rec.returned += 1
            rec.good_returned += int(good)
        elif outcome.get("status") == "raised":
            rec.raised += 1
        for f in outcome.get("failures", []):
            if f["kind"] in ("timeout", "crash", "out of memory"):
                rec.hard += 1
            rec.failures.append(f)
            book.add(f)

    @settings(max_examples=examples, deadline=None, database=None, derandomize=derandomize, phases=[Phase.generate],
              suppress_health_check=list(HealthCheck))
    @given(st.data())
    def gen(data: Any) -> None:
        recipe, good = draw_call(data, e)
        if rec.hard >= hard_cap:
            rec.cut_short = True
            return
        rec.submitted += 1
        pool.submit(recipe, lambda o, g=good: done(o, g), good=good)

    if seed is not None and not derandomize:
        gen = hseed(seed)(gen)
    gen()
    pool.drain()
    return rec
