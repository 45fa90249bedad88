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


# the values a user keeps besides sails: plate, atmosphere, centres of pressure, runs


def _plate():
    return ss.FlatPlate(2e-4, 25.79, sigma_n=0.7, sigma_t=0.9, vb_over_v=1.0 / 30.0)


def _centres():
    return ss.SailTensors.four_quadrant(100.0, 0.04).centres_of_pressure()


@pytest.fixture(scope="module")
def run():
    sail = ss.Sail(ss.SailTensors.four_quadrant(100.0, 0.04), ss.Optics(0.9, 1.0, 0.8, 0.5, 0.05, 0.3))
    return ss.heliocentric_run(sail, mass_kg=80.0, days=1.0 / 3.0, law="flat_sail", sample_days=0.1)


def bits(x):
    return np.asarray(x, dtype=float).view(np.uint64).tolist()


def test_flat_plate_comes_back_bit_for_bit():
    p = _plate()
    q = roundtrip(p)
    for name in ("a0", "area_to_mass", "sigma_n", "sigma_t", "vb_over_v"):
        assert bits(getattr(q, name)) == bits(getattr(p, name)), name
    n, s = [0.6, 0.0, 0.8], [0.0, 0.6, -0.8]
    assert bits(q.acceleration(n, s, 3e-12, 7.6e3)) == bits(p.acceleration(n, s, 3e-12, 7.6e3))


def test_nrlmsise00_comes_back_the_same_model():
    m = ss.Nrlmsise00()
    back = roundtrip(m)
    assert type(back) is ss.Nrlmsise00
    args = (172, 29000.0, 400e3, 1.0, -1.2, 150.0, 150.0, 4.0)
    assert bits(back.density(*args)) == bits(m.density(*args))


def test_centres_of_pressure_come_back_bit_for_bit():
    c = _centres()
    back = roundtrip(c)
    for name in ("r_l", "residual_l", "r_l_iso", "lambda_l", "residual_l_iso", "r_k2", "residual_k2", "r_k3", "residual_k3"):
        assert bits(getattr(back, name)) == bits(getattr(c, name)), name
    assert (back.rank_k2, back.rank_k3) == (c.rank_k2, c.rank_k3)
    t = ss.SailTensors.four_quadrant(100.0, 0.04)
    np.testing.assert_array_equal(t.reduced(back).k3, t.reduced(c).k3)


def test_heliocentric_run_comes_back_bit_for_bit(run):
    back = roundtrip(run)
    assert len(back) == len(run) > 2
    for name in ("t_s", "r_m", "v_m_s", "a_m", "e", "energy_j_kg"):
        assert bits(getattr(back, name)) == bits(getattr(run, name)), name
    assert back.law == run.law
    a, b = dict(run.summary), dict(back.summary)
    assert a.keys() == b.keys()
    for k in a:
        assert type(a[k]) is type(b[k]) and (a[k] == b[k] if isinstance(a[k], (str, int)) else bits(a[k]) == bits(b[k])), k


def test_new_states_are_json_documents(run):
    for obj, kind in [(_plate(), "flat_plate"), (ss.Nrlmsise00(), "nrlmsise00"), (_centres(), "centres_of_pressure"),
                      (run, "heliocentric_run")]:
        fn, (state,) = obj.__reduce__()
        assert fn == type(obj)._from_state
        doc = json.loads(state)
        assert doc["schema_version"] == 1 and doc["type"] == kind
        # read back as text and as UTF-8 bytes
        assert fn(state.encode()).__reduce__()[1][0] == state


@pytest.mark.parametrize(
    "make, edit, field",
    [
        (_plate, lambda d: d["data"].__setitem__("a0", float("nan")), "a0"),
        (_plate, lambda d: d["data"].__setitem__("area_to_mass", -1.0), "area_to_mass"),
        (_plate, lambda d: d["data"].__setitem__("sigma_t", 1.5), "sigma_t"),
        (_plate, lambda d: d["data"].pop("vb_over_v"), "data"),
        (ss.Nrlmsise00, lambda d: d["data"].__setitem__("switches", [1] * 24), "switches"),
        (_centres, lambda d: d["data"]["r_k2"].__setitem__(1, float("nan")), "r_k2[1]"),
        (_centres, lambda d: d["data"]["r_l"].append(1.0), "r_l"),
        (_centres, lambda d: d["data"].__setitem__("residual_k3", -0.5), "residual_k3"),
        (_centres, lambda d: d["data"].__setitem__("rank_k2", 4), "rank_k2"),
        (_centres, lambda d: d["data"].__setitem__("rank_k3", -1), "rank_k3"),
        (_centres, lambda d: d["data"].__setitem__("lambda_l", "x"), "lambda_l"),
    ],
)
def test_crafted_plate_atmosphere_and_centre_states_name_the_field(make, edit, field):
    fn, state = craft(make(), edit)
    with pytest.raises(ss.InvalidInputError, match=re.escape(f"`{field}")):
        fn(state)


@pytest.mark.parametrize(
    "edit, field",
    [
        (lambda d: d["data"]["t_s"].__setitem__(1, float("nan")), "t_s[1]"),
        (lambda d: d["data"]["r_m"][2].__setitem__(0, float("inf")), "r_m[2]"),
        (lambda d: d["data"]["a_m"].pop(), "a_m"),
        (lambda d: d["data"]["v_m_s"].append([0.0, 0.0, 0.0]), "v_m_s"),
        (lambda d: d["data"]["t_s"].__setitem__(2, d["data"]["t_s"][1]), "t_s[2]"),
        (lambda d: d["data"]["t_s"].__setitem__(0, -1.0), "t_s[0]"),
        (lambda d: d["data"]["e"].__setitem__(0, -0.1), "e[0]"),
        (lambda d: d["data"].__setitem__("mass_kg", 0.0), "mass_kg"),
        (lambda d: d["data"].__setitem__("days", float("-inf")), "days"),
        (lambda d: d["data"]["summary"].__setitem__("final_e", float("nan")), "summary.final_e"),
        (lambda d: d["data"]["summary"]["stats"].__setitem__("accepted", -3), "summary.stats.accepted"),
        (lambda d: d["data"]["summary"].__setitem__("law", ""), "summary.law"),
        (lambda d: [d["data"][k].clear() for k in ("t_s", "r_m", "v_m_s", "a_m", "e", "energy_j_kg")], "t_s"),
    ],
)
def test_crafted_run_states_name_the_field(run, edit, field):
    fn, state = craft(run, edit)
    with pytest.raises(ss.InvalidInputError, match=re.escape(f"`{field}")):
        fn(state)


@pytest.mark.parametrize("garbage", ["", "garbage", "[1, 2]", "{}", b"\xff\xfe", 3.0, None])
def test_garbage_states_of_the_new_classes_are_invalid_input(garbage):
    for cls in (ss.FlatPlate, ss.Nrlmsise00, ss.CentresOfPressure, ss.HeliocentricRun):
        with pytest.raises(ss.InvalidInputError, match="`state`"):
            cls._from_state(garbage)


def test_a_state_of_another_type_names_type(run):
    plate_state = _plate().__reduce__()[1][0]
    for cls in (ss.Nrlmsise00, ss.CentresOfPressure, ss.HeliocentricRun, ss.SailTensors):
        with pytest.raises(ss.InvalidInputError, match="`type`"):
            cls._from_state(plate_state)
