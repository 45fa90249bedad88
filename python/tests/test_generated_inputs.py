"""Generated good and bad inputs for every public function and class of solarsail.

Every call runs in a worker process of ``fuzz_harness.Pool`` (RLIMIT_AS 2 GiB, 10 s per call)
and is held to the rules listed in ``fuzz_harness``: no panic, only ValueError / TypeError /
OSError, package ValueErrors name the argument in backticks, no non-finite number in a result,
complex arguments refused, returned objects pickle. The strategy table is
``fuzz_strategies.ENTRIES``; ``test_every_public_callable_has_a_strategy`` fails when a public
name has none. The regression tests below pin specific inputs to the correct behaviour (a
refusal naming the argument, or a finite result). ``scripts/fuzz_python.py`` is the long run.

SOLARSAIL_FUZZ_EXAMPLES sets the examples per table entry (default 150: about 1.5e4 calls).
"""

from __future__ import annotations

import inspect
import math
import os

import numpy as np
import pytest

import solarsail as ss

import fuzz_harness as h
from fuzz_harness import call
from fuzz_strategies import ENTRIES, STUDY_SAIL, run_entry

EXAMPLES = int(os.environ.get("SOLARSAIL_FUZZ_EXAMPLES", "150"))
AU = ss.AU_M
TOTALS: dict = {}


@pytest.fixture(scope="module")
def pool():
    p = h.Pool(workers=2)
    yield p
    p.close()


def planned_examples(name: str) -> int:
    return max(20, round(EXAMPLES * ENTRIES[name].weight))


# ---------------------------------------------------------------------------------------------
# the table covers the API
# ---------------------------------------------------------------------------------------------


def _stub_classes_with_init() -> set:
    import ast
    from pathlib import Path

    src = (Path(ss.__file__).parent / "_native.pyi").read_text()
    out = set()
    for node in ast.parse(src).body:
        if isinstance(node, ast.ClassDef) and any(isinstance(m, ast.FunctionDef) and m.name in ("__init__", "__new__") for m in node.body):
            out.add(node.name)
    return out


def _stub_dunders(cls_name: str) -> list:
    params = h._stub_params()
    return [k.split(".", 1)[1] for k in params if k.startswith(cls_name + ".") and k.split(".", 1)[1].startswith("__")]


def required_entries() -> list:
    """The table keys the public API needs: each function, each constructible class, each public
    method of a class (static or not, and the operators the stub declares), and pickle:Class for
    each class with its own ``__reduce__``."""
    from collections.abc import Mapping

    with_init = _stub_classes_with_init()
    need = []
    for name in ss.__all__:
        obj = getattr(ss, name)
        if isinstance(obj, type) and issubclass(obj, BaseException):
            continue  # the exception classes are raised, not called
        if not callable(obj):
            continue  # constants (test_constants_are_finite)
        if not isinstance(obj, type):
            need.append(name)
            continue
        if issubclass(obj, Mapping):
            need.append(name)  # a result record: its Mapping methods are the same for all,
            # the methods of its own (MissionResult.to_csv) are listed
            need += [f"{name}.{m}" for m, v in vars(obj).items() if not m.startswith("_") and inspect.isfunction(v)]
            continue
        if name in with_init:
            need.append(name)
        for m, v in vars(obj).items():
            if m.startswith("_") or not callable(v) and not isinstance(v, (staticmethod, classmethod)):
                continue
            need.append(f"{name}.{m}")
        # the constructor is the class's own entry; __radd__ is the reflected slot of __add__
        # (b.__radd__(a) is a + b), probed through the __add__ entry
        need += [f"{name}.{m}" for m in _stub_dunders(name) if m not in ("__init__", "__new__", "__reduce__", "__radd__")]
        if "__reduce__" in vars(obj):
            need.append(f"pickle:{name}")
    return need


def test_every_public_callable_has_a_strategy():
    need = required_entries()
    assert len(need) > 80  # the enumeration itself works
    missing = [n for n in need if n not in ENTRIES]
    assert not missing, f"public callables without a strategy in fuzz_strategies.ENTRIES: {missing}"
    stale = [n for n in ENTRIES if n not in need]
    assert not stale, f"strategies for names that are not public callables: {stale}"


def test_constants_are_finite():
    for name in ss.__all__:
        obj = getattr(ss, name)
        if isinstance(obj, float):
            assert math.isfinite(obj) and obj > 0, name


def test_ci_run_makes_at_least_ten_thousand_calls():
    assert sum(planned_examples(n) for n in ENTRIES) >= 10_000


# ---------------------------------------------------------------------------------------------
# generated inputs, one test per table entry
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", sorted(ENTRIES))
def test_generated_inputs(name, pool):
    e = ENTRIES[name]
    book = h.FailureBook()
    rec = run_entry(pool, e, planned_examples(name), book)
    TOTALS[name] = rec
    problems = []
    if len(book):
        problems.append(f"{len(book)} failure class(es):\n{book.table()}")
    if rec.cut_short:
        problems.append(f"stopped after {rec.hard} crashes/timeouts ({rec.submitted} of {planned_examples(name)} calls made)")
    elif e.must_succeed and rec.good_returned == 0:
        problems.append("no call with all-valid arguments returned (the valid strategy or the library is wrong)")
    if rec.submitted and rec.reached < 0.3 * rec.submitted:
        problems.append(f"only {rec.reached} of {rec.submitted} calls reached {name} (the receivers keep failing)")
    assert not problems, f"{name}: " + "\n".join(problems)


def test_generated_inputs_ran_at_least_ten_thousand_calls():
    if len(TOTALS) < len(ENTRIES):
        return  # run alone: the plan is checked by test_ci_run_makes_at_least_ten_thousand_calls
    made = sum(r.submitted for r in TOTALS.values())
    cut = [n for n, r in TOTALS.items() if r.cut_short]
    assert made + sum(planned_examples(n) - TOTALS[n].submitted for n in cut) >= 10_000
    print(f"\n{made} generated calls ({sum(r.calls for r in TOTALS.values())} with the nested ones); cut short: {cut}")


# ---------------------------------------------------------------------------------------------
# regressions: specific inputs held to the correct behaviour
# ---------------------------------------------------------------------------------------------


def _show(o: dict) -> str:
    lines = [f"status={o.get('status')} {o.get('exc_type', '')}: {o.get('message', '')[:300]}"]
    if o.get("nested"):
        lines.append(f"nested call raised: {o['nested']}")
    lines += [f"  {f['function']}: {f['kind']} {f.get('exc_type', '')} {f.get('message', '')[:300]}" for f in o.get("failures", [])]
    return "\n".join(lines)


def assert_rules(o: dict, pickles: bool = False) -> None:
    """No rule broken by the call or the calls building its arguments (objects that do not
    pickle are left to test_result_objects_pickle unless ``pickles``)."""
    bad = [f for f in o["failures"] if pickles or f["kind"] != "does not pickle"]
    assert not bad, _show(o)


def assert_refused(o: dict, *names: str) -> None:
    """An InvalidInputError naming one of ``names`` in backticks."""
    assert_rules(o)
    assert o["status"] == "raised" and "InvalidInputError" in o["exc_mro"], _show(o)
    assert h._named(o["message"], list(names)), f"the message names none of {names}: {o['message']}"


def assert_finite_or_refused(o: dict, *names: str) -> None:
    """A finite result, or an InvalidInputError (naming one of ``names`` if given; from the
    call or from the call building its receiver)."""
    assert_rules(o)
    if o["status"] == "raised":
        assert "InvalidInputError" in o["exc_mro"], _show(o)
        if names:
            assert h._named(o["message"], list(names)), f"the message names none of {names}: {o['message']}"
    elif o["status"] == "nested raised":
        assert o["nested"]["exc_type"] == "InvalidInputError", _show(o)
    else:
        assert o["status"] == "ok", _show(o)


R_LIT = [0.0, 0.0, -1.0]


def test_quadrature_with_2_pow_62_radial_nodes_is_refused(pool):
    assert_refused(pool.run(call("SailTensors.circular_billowed_quadrature", 1.0, 0.1, 2**62, 1)), "nodes_r")


def test_quadrature_with_2_pow_31_radial_nodes_is_refused(pool):
    assert_refused(pool.run(call("SailTensors.circular_billowed_quadrature", 1.0, 0.1, 2**31, 1)), "nodes_r")


@pytest.mark.parametrize("method", ["from_stl", "from_obj"])
def test_mesh_file_dev_zero_is_refused(pool, method):
    o = pool.run(call(f"SailTensors.{method}", "/dev/zero"))
    assert_rules(o)  # no hang, no abort
    assert o["status"] == "raised" and {"SolarsailError", "ValueError"} <= set(o["exc_mro"]), _show(o)


def test_heliocentric_run_with_mu_1e300_stops_or_is_refused(pool):
    o = pool.run(call("heliocentric_run", STUDY_SAIL, mass_kg=80.0, days=30.0, law="max_energy", mu_m3_s2=1e300))
    assert_finite_or_refused(o, "mu_m3_s2")
    if o["status"] == "ok":  # a run that ends early (marked stopped), not one that pretends to reach day 30
        assert o["snapshot"]["summary"]["final_t_s"] < 30 * 86400.0, _show(o)


def test_from_mesh_groups_with_1e5_groups_is_fast(pool):
    o = pool.run(call("h:mesh_groups_call", 100_000))
    assert_rules(o)
    assert o["status"] == "ok" and o["elapsed"] < 2.0, f"{o.get('elapsed')} s; " + _show(o)


def test_tensor_slice_with_negative_index_is_refused(pool):
    assert_refused(pool.run(call("SailTensors.slice", "j3", -1, recv=call("SailTensors.four_quadrant", 100.0, 0.04))), "k")


def test_force_optics_jacobian_with_negative_part_is_refused(pool):
    assert_refused(pool.run(call("Sail.force_optics_jacobian", R_LIT, AU, part=-1, recv=STUDY_SAIL)), "part")


def test_julian_date_with_negative_month_is_refused(pool):
    assert_refused(pool.run(call("julian_date", 2000, -1, 1.0)), "month")


@pytest.mark.parametrize("sign", [2**31, 2**63], ids=["2**31", "2**63"])
def test_srp_only_optimum_with_a_huge_sign_is_refused(pool, sign):
    assert_refused(pool.run(call("srp_only_optimum", [0.6, 0.0, 0.8], sign=sign)), "sign")


def test_force_of_a_1e308_m2_plate_is_finite_or_refused(pool):
    o = pool.run(call("Sail.force", R_LIT, AU, recv=call("Sail", call("SailTensors.flat_plate", 1e308), call("Optics.ideal"))))
    assert_finite_or_refused(o)


def test_quadrant_of_side_3_2e114_has_finite_k2_or_is_refused(pool):
    assert_finite_or_refused(pool.run(call("h:attribute", call("SailTensors.quadrant", 3.2e114, 0.3), "k2")))


def test_distance_partials_at_1e308_m_are_finite_or_refused(pool):
    assert_finite_or_refused(pool.run(call("Sail.distance_partials", R_LIT, 1e308, recv=STUDY_SAIL)), "distance_m")


def test_aero_acceleration_at_speed_1e160_is_finite_or_refused(pool):
    o = pool.run(call("FlatPlate.aero_acceleration", [1.0, 0.0, 0.0], 1.0, 1e160, recv=call("FlatPlate", 2e-4, 25.79)))
    assert_finite_or_refused(o, "speed", "density")


def test_j2_acceleration_at_1e_100_m_is_finite_or_refused(pool):
    assert_finite_or_refused(pool.run(call("j2_acceleration", [1e-100, 0.0, 0.0])), "r")


def test_centres_of_pressure_of_a_1e308_m2_plate_are_finite_or_refused(pool):
    o = pool.run(call("SailTensors.centres_of_pressure", recv=call("SailTensors.flat_plate", 1e308)))
    assert_finite_or_refused(o)


def test_heliocentric_run_with_mass_1e_300_is_finite_or_refused(pool):
    o = pool.run(call("heliocentric_run", STUDY_SAIL, mass_kg=1e-300, days=30.0, law="max_energy"))
    assert_finite_or_refused(o, "mass_kg")


def test_optics_with_b_front_7_and_eps_back_5_is_refused(pool):
    assert_refused(pool.run(call("Optics", 0.9, 1.0, 7.0, 0.5, 0.05, 5.0)), "b_front", "eps_back")


def test_from_arrays_of_negated_tensors_is_refused(pool):
    t = call("SailTensors.four_quadrant", 100.0, 0.04)
    names = ["j1", "j2", "j3", "k2", "k3", "l"]
    o = pool.run(call("SailTensors.from_arrays", *[call("h:negated", t, n) for n in names]))
    assert_refused(o, *names)


FACETS = ("data", "regions", 0, "facets")
CONE = ("data", "regions", 0, "normals")
TRIANGLE = call("SailTensors.from_mesh", [[0, 0, 0], [1, 0, 0], [0, 1, 0.2]], [[0, 1, 2]])
SHORT_RUN = call("heliocentric_run", STUDY_SAIL, mass_kg=80.0, days=0.5, law="flat_sail", sample_days=0.1)


@pytest.mark.parametrize(
    "cls, base, ops, field",
    [
        # a NaN is written as the token NaN (Python's json); the core reads no NaN from a state
        pytest.param("SailTensors", TRIANGLE, [("set", FACETS + ("areas", 0), float("nan"))], "regions[0].facets.areas[0]",
                     id="nan-facet-area"),
        pytest.param("SailTensors", TRIANGLE, [("set", FACETS + ("areas", 0), 10**400)], "regions[0].facets.areas[0]",
                     id="huge-facet-area"),
        pytest.param("SailTensors", TRIANGLE, [("set", FACETS + ("areas", 0), -1.0)], "regions[0].facets.areas[0]",
                     id="negative-facet-area"),
        pytest.param("SailTensors", TRIANGLE, [("set", FACETS + ("areas",), [0.5, 0.5, 0.5])], "regions[0].facets",
                     id="mismatched-facet-arrays"),
        pytest.param("SailTensors", call("SailTensors.circular_billowed", 5.0, 0.2), [("set", CONE + ("half_angle",), float("nan"))],
                     "regions[0].normals.half_angle", id="nan-cone-half-angle"),
        pytest.param("SailTensors", call("SailTensors.circular_billowed", 5.0, 0.2), [("set", CONE + ("half_angle",), 2.0)],
                     "regions[0].normals.half_angle", id="wide-cone-half-angle"),
        pytest.param("SailTensors", TRIANGLE, [("set", ("schema_version",), 2)], "schema_version", id="another-schema"),
        pytest.param("SailTensors", TRIANGLE, [("text", "{not json")], "state", id="garbage-text"),
        pytest.param("Sail", STUDY_SAIL, [("set", ("data", "parts", 0, "optics", "rho"), 1.5)], "parts[0].optics.rho",
                     id="sail-optics-rho"),
        pytest.param("FlatPlate", call("FlatPlate", 2e-4, 25.79), [("set", ("data", "sigma_n"), float("inf"))], "sigma_n",
                     id="plate-infinite-sigma_n"),
        pytest.param("FlatPlate", call("FlatPlate", 2e-4, 25.79), [("set", ("data", "area_to_mass"), -2.0)], "area_to_mass",
                     id="plate-negative-area_to_mass"),
        pytest.param("Nrlmsise00", call("Nrlmsise00"), [("set", ("data", "switches"), [1] * 24)], "switches",
                     id="msis-unknown-field"),
        pytest.param("CentresOfPressure", call("SailTensors.centres_of_pressure", recv=call("SailTensors.four_quadrant", 100.0, 0.04)),
                     [("set", ("data", "r_k3", 2), float("nan"))], "r_k3[2]", id="centres-nan"),
        pytest.param("CentresOfPressure", call("SailTensors.centres_of_pressure", recv=call("SailTensors.four_quadrant", 100.0, 0.04)),
                     [("set", ("data", "rank_k2"), 7)], "rank_k2", id="centres-rank"),
        pytest.param("HeliocentricRun", SHORT_RUN, [("set", ("data", "e", 1), float("nan"))], "e[1]", id="run-nan"),
        pytest.param("HeliocentricRun", SHORT_RUN, [("resize", 3, 2)], "r_m", id="run-mismatched-columns"),
        pytest.param("HeliocentricRun", SHORT_RUN, [("set", ("data", "t_s", 2), 0.0)], "t_s[2]", id="run-time-backwards"),
    ],
)
def test_crafted_pickle_state_is_refused(pool, cls, base, ops, field):
    o = pool.run(call(f"pickle:{cls}", base, ops))
    assert_refused(o, *h.param_names(f"pickle:{cls}"), *h._crafted_keys((base, ops)))
    # the very field: a path into the state (or the state itself)
    assert f"`{field}`" in o["message"] or f"`{field}[" in o["message"] or f"`{field}." in o["message"], _show(o)


def test_crafted_pickle_ops_change_the_json_document():
    t = ss.SailTensors.from_mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0.2]], [[0, 1, 2]])
    doc = h.state_of(t)
    leaves = [p for p in h._json_paths(doc) if not isinstance(h._at(doc, p), (dict, list))]
    assert leaves[0] == ("schema_version",) and ("data", "regions", 0, "facets", "exact") in leaves
    # each op reaches the core: the state it writes is refused naming what it broke
    for ops, field in [([("leaf", 0, 7)], "schema_version"), ([("leaf", 1, "optics")], "type"),
                       ([("drop", 2)], "data"), ([("resize", 0, 2)], "j1")]:
        with pytest.raises(ss.InvalidInputError, match=f"`{field}"):
            h.rebuild(t, ops)
    # an unchanged document reads back to the same tensors
    assert np.array_equal(h.rebuild(t, []).k3, t.k3)


def test_nrlmsise_with_ap_1e4_is_finite_or_refused(pool):
    o = pool.run(call("Nrlmsise00.density", 172, 29000.0, 400e3, 1.0, -1.2, 150.0, 150.0, 1e4, recv=call("Nrlmsise00")))
    assert_finite_or_refused(o, "ap")
    if o["status"] == "ok":
        assert 0.0 < o["snapshot"] < 1e-6, _show(o)


def test_julian_date_of_february_30_is_refused(pool):
    assert_refused(pool.run(call("julian_date", 2000, 2, 30.0)), "day")


def test_exponential_atmosphere_below_sea_level_is_refused(pool):
    assert_refused(pool.run(call("ExponentialAtmosphere.density", -1000.0, recv=call("ExponentialAtmosphere"))), "altitude_m")


def test_j2_acceleration_inside_the_earth_is_refused(pool):
    assert_refused(pool.run(call("j2_acceleration", [1.0, 0.0, 0.0])), "r")


Z = np.array([0.0, 0.0, -1.0 + 0.5j])


@pytest.mark.parametrize(
    "recipe",
    [
        pytest.param(call("Sail.force", Z, AU, recv=STUDY_SAIL), id="Sail.force"),
        pytest.param(call("SolarPressure.pressure", np.array([AU + 1e9j]), recv=call("SolarPressure.point_source")),
                     id="SolarPressure.pressure"),
        pytest.param(call("j2_acceleration", np.array([7e6 + 1j, 0.0, 0.0])), id="j2_acceleration"),
        pytest.param(call("SailTensors.from_mesh", np.array([[0, 0, 0], [1, 0, 0], [0, 1, 1j]]), [[0, 1, 2]]),
                     id="SailTensors.from_mesh"),
        pytest.param(call("tnh_frame", np.array([7e6, 0.0, 1j]), [0.0, 7.5e3, 0.0]), id="tnh_frame"),
    ],
)
def test_complex_arrays_are_refused(pool, recipe):
    o = pool.run(recipe)
    assert_rules(o)  # among them: "complex argument silently cast"
    assert o["status"] == "raised" and ("TypeError" in o["exc_mro"] or "InvalidInputError" in o["exc_mro"]), _show(o)


@pytest.mark.parametrize(
    "make, kind",
    [
        pytest.param(call("SailTensors.centres_of_pressure", recv=call("SailTensors.four_quadrant", 100.0, 0.04)), "centres_of_pressure",
                     id="CentresOfPressure"),
        pytest.param(call("FlatPlate", 2e-4, 25.79), "flat_plate", id="FlatPlate"),
        pytest.param(call("FlatPlate", 1e-5, 2.0, 0.3, 1.0, 0.0), "flat_plate", id="FlatPlate-gas"),
        pytest.param(call("Nrlmsise00"), "nrlmsise00", id="Nrlmsise00"),
        pytest.param(call("heliocentric_run", STUDY_SAIL, mass_kg=80.0, days=2.0, law="flat_sail"), "heliocentric_run",
                     id="HeliocentricRun"),
        pytest.param(call("heliocentric_run", STUDY_SAIL, mass_kg=80.0, days=0.7, law="fixed", alpha=0.5, sample_days=0.3),
                     "heliocentric_run", id="HeliocentricRun-fixed"),
        pytest.param(STUDY_SAIL, "sail", id="Sail"),
    ],
)
def test_result_objects_pickle(pool, make, kind):
    o = pool.run(call("h:roundtrip_snapshot", make))
    assert_rules(o, pickles=True)
    assert o["status"] == "ok", _show(o)
    before, after = o["snapshot"]
    assert h._snap_equal(before, after), f"{before}\n!=\n{after}"
    # the state is the core's JSON document of that type
    doc = pool.run(call("h:state_of", make))
    assert doc["status"] == "ok" and doc["snapshot"]["type"] == kind and doc["snapshot"]["schema_version"] == 1, _show(doc)


# messages


def test_quadrature_with_zero_radial_nodes_names_nodes_r(pool):
    assert_refused(pool.run(call("SailTensors.circular_billowed_quadrature", 1.0, 0.1, 0, 8)), "nodes_r")


@pytest.mark.parametrize(
    "recipe",
    [
        pytest.param(call("SailTensors.four_quadrant", 1.0, 5e-324), id="four_quadrant-denormal-billow"),
        pytest.param(call("SailTensors.circular_billowed", 1e-300, 0.3), id="circular_billowed-tiny-radius"),
    ],
)
def test_shape_errors_do_not_blame_an_internal_surface(pool, recipe):
    o = pool.run(recipe)
    assert_finite_or_refused(o, *h.param_names(recipe[1]))
    assert "`surface" not in o.get("message", ""), _show(o)


def test_flat_rectangle_1e200_does_not_blame_centre(pool):
    o = pool.run(call("SailTensors.flat_rectangle", 1e200, 1e200))
    assert_finite_or_refused(o, "width_m", "height_m")
    assert "`centre" not in o.get("message", ""), _show(o)


def test_heliocentric_run_from_1e308_m_does_not_blame_atol(pool):
    o = pool.run(call("heliocentric_run", STUDY_SAIL, mass_kg=80.0, days=30.0, law="max_energy", r0_m=[1e308, 0.0, 0.0],
                        v0_m_s=[0.0, 29.78e3, 0.0]))
    assert_finite_or_refused(o, "r0_m")
    assert "atol" not in o.get("message", ""), _show(o)


def test_from_parts_with_a_one_element_part_names_parts(pool):
    o = pool.run(call("Sail.from_parts", [(call("SailTensors.flat_plate", 1.0),)]))
    assert_rules(o)
    assert o["status"] == "raised" and ("ValueError" in o["exc_mro"] or "TypeError" in o["exc_mro"]), _show(o)
    assert h._named(o["message"], ["parts"]) or "'parts'" in o["message"], _show(o)


# ---------------------------------------------------------------------------------------------
# the instrument itself: each kind of misbehaviour is caught and named
# ---------------------------------------------------------------------------------------------


def _kinds(o: dict) -> list:
    return [(f["function"], f["kind"]) for f in o["failures"]]


@pytest.mark.parametrize("helper, signal_name", [("selftest_abort", "SIGABRT"), ("selftest_segfault", "SIGSEGV")])
def test_harness_names_a_dying_call_and_replaces_the_worker(pool, helper, signal_name):
    o = pool.run(call(f"h:{helper}"))
    assert o["status"] == "died" and _kinds(o) == [(f"h:{helper}", "crash")], _show(o)
    assert o["failures"][0]["exc_type"] == signal_name
    assert o["failures"][0]["reproducer"] == f"fuzz_harness.{helper}()"
    again = pool.run(call("julian_date", 2000, 1, 1.5))
    assert again["status"] == "ok" and again["snapshot"] == 2451545.0, _show(again)


def test_harness_names_the_nested_call_that_dies(pool):
    o = pool.run(call("Sail.force", R_LIT, AU, recv=call("Sail", call("h:selftest_abort"), call("Optics.ideal"))))
    assert _kinds(o) == [("h:selftest_abort", "crash")], _show(o)


def test_harness_names_a_hang():
    p = h.Pool(workers=1, timeout_s=1.0)
    try:
        o = p.run(call("h:selftest_sleep", 30.0))
        assert _kinds(o) == [("h:selftest_sleep", "timeout")], _show(o)
        assert o["failures"][0]["reproducer"] == "fuzz_harness.selftest_sleep(30.0)"
        assert p.run(call("h:selftest_sleep", 0.0))["status"] == "ok"
    finally:
        p.close()


def test_harness_caps_memory(pool):
    o = pool.run(call("h:selftest_allocate", 3 << 30))  # over RLIMIT_AS = 2 GiB
    assert _kinds(o) == [("h:selftest_allocate", "wrong exception type")] and o["exc_type"] == "MemoryError", _show(o)
    assert pool.run(call("h:selftest_allocate", 100 << 20))["status"] == "ok"


def test_harness_names_a_panic(pool):
    o = pool.run(call("h:selftest_panic"))
    assert _kinds(o) == [("h:selftest_panic", "panic")], _show(o)


@pytest.mark.parametrize(
    "value, where",
    [
        (float("nan"), "result = nan"),
        ([1.0, (2.0, float("inf"))], "result[1][1] = inf"),
        (np.array([[0.0, 1.0], [np.nan, 2.0]]), "result[1, 0]"),
        (ss.KeplerianRates(a=1.0, e=0.0, i=0.0, raan=None, argp=None, true_anomaly=None, mean_anomaly=None,
                           argument_of_latitude=None, perigee_radius=float("-inf")), "result.perigee_radius"),
        ({"x": np.array([1.0, np.inf])}, "result['x'][1]"),
    ],
)
def test_harness_finds_non_finite_numbers(pool, value, where):
    o = pool.run(call("h:selftest_value", value))
    assert _kinds(o) == [("h:selftest_value", "non-finite result")], _show(o)
    assert o["failures"][0]["message"].startswith(where), o["failures"][0]["message"]


def test_harness_accepts_finite_results_and_none(pool):
    value = ss.KeplerianRates(a=1.0, e=0.0, i=0.0, raan=None, argp=None, true_anomaly=None, mean_anomaly=None,
                              argument_of_latitude=None, perigee_radius=2.0)
    o = pool.run(call("h:selftest_value", [value, np.zeros(3), 5, "text", None]))
    assert o["status"] == "ok" and not o["failures"], _show(o)


def test_harness_walks_returned_objects(pool):
    o = pool.run(call("SailTensors.quadrant", 3.2e114, 0.3))  # k2 is NaN today; a fix may refuse it
    if o["status"] == "ok":
        assert o["snapshot"]["__type__"] == "SailTensors" and "k2" in o["snapshot"] and "area_m2" in o["snapshot"]


@pytest.mark.parametrize(
    "kind, message, names, violation",
    [
        ("invalid", "invalid `r_hat[3]`: expected a unit vector", ["r_hat", "distance_m"], None),
        ("invalid", "invalid `r, v`: expected non-parallel vectors", ["r", "v", "mu"], None),
        ("invalid", "invalid `surface`: expected a regular surface", ["side", "billow"], "message names no argument"),
        ("invalid", "invalid `f, g`: expected an ellipse", ["r", "v", "mu"], "message names no argument"),
        ("invalid", "invalid r_hat: no backticks", ["r_hat"], "message names no argument"),
        ("invalid", "invalid `nodes_u`: expected at least 1 node", ["nodes_r"], "message names no argument"),
        ("value", "a plain ValueError from numpy", ["x"], None),
        ("type", "wrong type", ["x"], None),
        ("runtime", "numerical failure", ["x"], "wrong exception type"),
        ("overflow", "can't convert negative int to unsigned", ["x"], "wrong exception type"),
    ],
)
def test_harness_exception_rules(kind, message, names, violation):
    import solarsail as _ss

    exc = {"invalid": _ss.InvalidInputError, "value": ValueError, "runtime": RuntimeError, "type": TypeError,
           "overflow": OverflowError}[kind](message)
    h._PARAMS = dict(h._stub_params(), _selftest=names)
    try:
        got = h.judge_exception("_selftest", exc, (), {}, good=False)
    finally:
        h._PARAMS = None
    assert [f["kind"] for f in got] == ([violation] if violation else []), got


def test_harness_flags_type_errors_for_valid_argument_types():
    got = h.judge_exception("julian_date", TypeError("x"), (), {}, good=True)
    assert [f["kind"] for f in got] == ["TypeError on valid argument types"]


def test_harness_flags_a_silently_cast_complex_argument(pool):
    o = pool.run(call("ExponentialAtmosphere.density", np.array(1000.0 + 0j), recv=call("ExponentialAtmosphere")))
    assert not o["failures"], _show(o)  # a zero imaginary part is a real number
    o = pool.run(call("ExponentialAtmosphere.density", np.array(1000.0 + 5j), recv=call("ExponentialAtmosphere")))
    if o["status"] == "ok":
        assert _kinds(o) == [("ExponentialAtmosphere.density", "complex argument silently cast")], _show(o)


def test_crafted_pickle_reproducers_are_python():
    r = call("pickle:Optics", call("Optics.ideal"), [("set", ("data", "rho"), 0.5)])
    assert h.render(r) == "fuzz_harness.rebuild(ss.Optics.ideal(), [('set', ('data', 'rho'), 0.5)])"
    assert eval(h.render(r), {"np": np, "ss": ss, "fuzz_harness": h}).rho == 0.5
    bad = call("pickle:FlatPlate", call("FlatPlate", 2e-4, 25.79), [("set", ("data", "a0"), float("nan"))])
    assert h.render(bad) == "fuzz_harness.rebuild(ss.FlatPlate(0.0002, 25.79), [('set', ('data', 'a0'), float('nan'))])"
    with pytest.raises(ss.InvalidInputError, match="`a0`"):  # the reproducer makes the same call
        eval(h.render(bad), {"np": np, "ss": ss, "fuzz_harness": h})


def test_reproducers_are_python():
    r = call("Sail.force", np.array([0.0, float("nan"), -1.0]), AU, validity="facet_sum",
             recv=call("Sail", call("SailTensors.from_obj", ("file", "valid_obj")), call("Optics.ideal")))
    src = h.render(r)
    assert src == ("ss.Sail(ss.SailTensors.from_obj(fuzz_harness.crafted_file('valid_obj')), ss.Optics.ideal())"
                   f".force(np.array([0.0, float('nan'), -1.0], dtype='float64'), {AU!r}, validity='facet_sum')")
    with pytest.raises(ss.InvalidInputError, match="`r_hat`"):  # the reproducer makes the same call
        eval(src, {"np": np, "ss": ss, "fuzz_harness": h})
