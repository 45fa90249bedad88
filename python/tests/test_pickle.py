"""Every user-facing object pickles (for process pools and Dask sweeps) and comes back equal."""

import json
import pickle
import re

import numpy as np
import pytest

import solarsail as ss


def roundtrip(x):
    return pickle.loads(pickle.dumps(x))


def test_optics_and_pressure(optics):
    assert roundtrip(optics) == optics
    for p in (ss.SolarPressure.point_source(4.0e-6), ss.SolarPressure.finite_disk()):
        q = roundtrip(p)
        assert q.kind == p.kind and q.p_1au_n_m2 == p.p_1au_n_m2


@pytest.mark.parametrize(
    "make",
    [
        lambda: ss.SailTensors.four_quadrant(side=100.0, billow=0.04),
        lambda: ss.SailTensors.circular_billowed(radius=10.0, alpha_max=-0.1),
        lambda: ss.SailTensors.flat_rectangle(2.0, 3.0, [1.0, 0.5, 0.0]).about([0.2, 0.1, 0.0]),
        lambda: ss.SailTensors.from_mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0.2]], [[0, 1, 2]]),
    ],
)
def test_tensors_and_sails_keep_everything(make, optics):
    t = make()
    u = roundtrip(t)
    for name in ("j1", "j2", "j3", "k2", "k3", "l", "reference_point"):
        np.testing.assert_array_equal(getattr(u, name), getattr(t, name))
    assert u.has_facets == t.has_facets
    rs = ss.sun_direction(np.radians(np.linspace(0, 89, 30)), 0.7)
    np.testing.assert_array_equal(u.is_lit(rs), t.is_lit(rs))
    np.testing.assert_array_equal(u.back_lit_count(rs), t.back_lit_count(rs))
    sail = ss.Sail(t, optics, ss.SolarPressure.finite_disk())
    back = roundtrip(sail)
    np.testing.assert_array_equal(back.force(rs, ss.AU_M, validity="facet_sum"), sail.force(rs, ss.AU_M, validity="facet_sum"))
    np.testing.assert_array_equal(back.moment(rs, ss.AU_M, validity="facet_sum"), sail.moment(rs, ss.AU_M, validity="facet_sum"))
    assert back.pressure.kind == "finite_disk"


def test_bad_state_is_a_value_error():
    with pytest.raises(ss.InvalidInputError, match="state"):
        ss.SailTensors._from_state({"j1": [0, 0, 1]})


def test_state_is_the_cores_json_document():
    t = ss.SailTensors.four_quadrant(side=100.0, billow=0.04)
    fn, (state,) = t.__reduce__()
    assert fn == ss.SailTensors._from_state and isinstance(state, str)
    doc = json.loads(state)
    assert doc["schema_version"] == 1 and doc["type"] == "sail_tensors"
    assert fn(state.encode()).j1.tolist() == t.j1.tolist()
    for obj, cls in [
        (ss.Optics(0.9, 0.8, 0.8, 0.5, 0.05, 0.3), ss.Optics),
        (ss.SolarPressure.finite_disk(), ss.SolarPressure),
        (ss.Sail(t, ss.Optics.ideal()), ss.Sail),
    ]:
        fn, (state,) = obj.__reduce__()
        assert fn == cls._from_state and json.loads(state)["schema_version"] == 1


def craft(obj, edit):
    fn, (state,) = obj.__reduce__()
    doc = json.loads(state)
    edit(doc)
    return fn, json.dumps(doc)  # NaN is written as the token NaN, as Python's json does


def facets(doc):
    return doc["data"]["regions"][0]["facets"]


@pytest.mark.parametrize(
    "edit, field",
    [
        (lambda d: facets(d)["areas"].__setitem__(0, float("nan")), "regions[0].facets.areas[0]"),
        (lambda d: facets(d)["areas"].__setitem__(0, -1.0), "regions[0].facets.areas[0]"),
        (lambda d: facets(d)["areas"].append(1.0), "regions[0].facets"),
        (lambda d: facets(d)["centroids"].pop(), "regions[0].facets"),
        (lambda d: facets(d)["normals"].__setitem__(0, [0.0, 0.0, 2.0]), "regions[0].facets.normals[0]"),
        (lambda d: d["data"]["j2"].__setitem__(0, "x"), "j2[0]"),
        (lambda d: d.__setitem__("schema_version", 99), "schema_version"),
        (lambda d: d.__setitem__("type", "sail"), "type"),
        (lambda d: d["data"].__setitem__("extra", 1), "extra"),
    ],
)
def test_crafted_tensor_states_name_the_field(edit, field):
    fn, state = craft(ss.SailTensors.flat_plate(2.0), edit)
    with pytest.raises(ss.InvalidInputError, match=re.escape(f"`{field}`")):
        fn(state)


@pytest.mark.parametrize("half_angle", [float("nan"), 1.6, -0.1, None])
def test_crafted_cone_half_angle_names_the_field(half_angle):
    t = ss.SailTensors.circular_billowed(radius=10.0, alpha_max=-0.1)
    fn, state = craft(t, lambda d: d["data"]["regions"][0]["normals"].__setitem__("half_angle", half_angle))
    with pytest.raises(ss.InvalidInputError, match=re.escape("`regions[0].normals.half_angle`")):
        fn(state)


def test_crafted_sail_optics_and_pressure_states_name_the_field(optics):
    sail = ss.Sail(ss.SailTensors.flat_plate(2.0), optics)
    fn, state = craft(sail, lambda d: d["data"]["parts"][0]["optics"].__setitem__("rho", 1.5))
    with pytest.raises(ss.InvalidInputError, match=re.escape("`parts[0].optics.rho`")):
        fn(state)
    fn, state = craft(sail, lambda d: d["data"]["pressure"].__setitem__("p_1au_n_m2", float("nan")))
    with pytest.raises(ss.InvalidInputError, match=re.escape("`pressure.p_1au_n_m2`")):
        fn(state)
    fn, state = craft(optics, lambda d: d["data"].__setitem__("s", -0.5))
    with pytest.raises(ss.InvalidInputError, match="`s`"):
        fn(state)
    fn, state = craft(ss.SolarPressure.point_source(), lambda d: d["data"].__setitem__("kind", "lamp"))
    with pytest.raises(ss.InvalidInputError, match="`kind`"):
        fn(state)


@pytest.mark.parametrize("garbage", ["", "garbage", "[1, 2]", "{}", b"\xff\xfe", 3.0, None, {"j1": [0, 0, 1]}])
def test_garbage_states_are_invalid_input(garbage):
    for cls in (ss.SailTensors, ss.Sail, ss.Optics, ss.SolarPressure):
        with pytest.raises(ss.InvalidInputError, match="`state`"):
            cls._from_state(garbage)
