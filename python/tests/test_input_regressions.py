"""The inputs a generated-input campaign once broke the API with, each as it was called then:
each now raises the package's error naming the argument, or returns a finite result."""

import math

import numpy as np
import pytest

import solarsail as ss

AU = ss.AU_M


def sail():
    return ss.Sail(ss.SailTensors.flat_plate(100.0), ss.Optics.ideal())


REFUSED = [
    # (call, exception class, the argument the message names)
    (lambda: ss.Sail(ss.SailTensors.flat_plate(1e308), ss.Optics.ideal()).force([0, 0, -1.0], AU), ss.InvalidInputError, "area_m2"),
    (lambda: ss.SailTensors.quadrant(3.2e114, 0.3), ss.InvalidInputError, "side"),
    (lambda: sail().distance_partials([0, 0, -1.0], 1e308), ss.InvalidInputError, "distance_m"),
    (lambda: ss.FlatPlate(2e-4, 25.79).aero_acceleration([1.0, 0, 0], 1.0, 1e160), ss.InvalidInputError, "speed"),
    (lambda: ss.j2_acceleration([1e-100, 0, 0]), ss.InvalidInputError, "r"),
    (lambda: ss.j2_acceleration([1.0, 0, 0]), ss.InvalidInputError, "r"),
    (lambda: ss.SailTensors.flat_plate(1e308).centres_of_pressure(), ss.InvalidInputError, "area_m2"),
    (lambda: ss.heliocentric_run(sail(), mass_kg=1e-300, days=30, law="max_energy"), ss.InvalidInputError, "mass_kg"),
    (lambda: ss.heliocentric_run(sail(), mass_kg=80, days=30, law="max_energy", mu_m3_s2=1e300), ss.InvalidInputError, "mu_m3_s2"),
    (lambda: ss.Optics(0.9, 1.0, 7.0, 0.5, 0.05, 5.0), ss.InvalidInputError, "b_front"),
    (lambda: ss.Nrlmsise00().density(172, 29000.0, 400e3, 0.1, 0.2, 150.0, 150.0, 1e4), ss.InvalidInputError, "ap"),
    (lambda: ss.julian_date(2000, 2, 30.0), ss.InvalidInputError, "day"),
    (lambda: ss.ExponentialAtmosphere().density(-1000.0), ss.InvalidInputError, "altitude_m"),
    (lambda: ss.SailTensors.circular_billowed_quadrature(1.0, 0.1, 0, 8), ss.InvalidInputError, "nodes_r"),
    (lambda: ss.SailTensors.circular_billowed(1e-300, 0.3), ss.InvalidInputError, "radius"),
    (lambda: ss.SailTensors.flat_rectangle(1e200, 1e200), ss.InvalidInputError, "width_m"),
    (lambda: ss.heliocentric_run(sail(), mass_kg=80, days=30, law="max_energy", r0_m=[1e308, 0, 0], v0_m_s=[0, 3e4, 0]), ss.InvalidInputError, "r0_m"),
    (lambda: ss.Sail.from_parts([(ss.SailTensors.flat_plate(1.0),)]), ss.InvalidInputError, "parts[0]"),
    (lambda: ss.SailTensors.from_stl("/dev/zero"), ss.MeshFileError, None),
    (lambda: ss.SailTensors.from_obj("/dev/zero"), ss.MeshFileError, None),
]


@pytest.mark.parametrize("k", range(len(REFUSED)))
def test_refused_naming_the_argument(k):
    call, cls, name = REFUSED[k]
    with pytest.raises(cls) as info:
        call()
    if name is not None:
        assert f"`{name}`" in str(info.value), str(info.value)


def test_negated_tensors_are_refused():
    t = ss.SailTensors.four_quadrant(100.0, 0.04)
    with pytest.raises(ss.InvalidInputError, match="`j2`"):
        ss.SailTensors.from_arrays(-t.j1, -t.j2, -t.j3, -t.k2, -t.k3, -t.l)


def test_a_vanishing_billow_is_a_flat_sail():
    # four_quadrant(1., 5e-324) once blamed an internal `surface`: the billow is within the
    # domain (≥ 0) and the sail is flat to rounding
    t = ss.SailTensors.four_quadrant(1.0, 5e-324)
    assert t.area_m2 == pytest.approx(1.0, rel=1e-12)
    assert np.allclose(t.j1, [0.0, 0.0, 1.0], atol=1e-12)
    assert np.isfinite(t.k2).all() and np.isfinite(t.l).all()


def test_many_mesh_groups_take_linear_time():
    # 10^5 groups over 10^5 facets once took 17 s (a scan per group); the grouping is now one
    # pass, and this call is under the generated-input suite's time bound
    n = 100_000
    xs = np.arange(n, dtype=float)
    v = np.concatenate([np.stack([xs, np.zeros(n), np.zeros(n)], 1),
                        np.stack([xs + 0.5, np.ones(n), np.zeros(n)], 1),
                        np.stack([xs, np.ones(n), np.zeros(n)], 1)])
    tri = np.stack([np.arange(n), np.arange(n) + n, np.arange(n) + 2 * n], 1)
    groups = ss.SailTensors.from_mesh_groups(v, tri, np.arange(n))
    assert len(groups) == n
    assert math.isclose(sum(g.area_m2 for g in groups[:10]), 10 * 0.25, rel_tol=1e-12)


# the findings of a 10^5-call long run (scripts/fuzz_python.py), each as it was called


def test_a_huge_finite_longitude_is_reduced_before_degrees():
    d = ss.Nrlmsise00().density(170, 0.0, 0, -0.6076593722204021, 1.7976931348623157e308, 61.0, 97.83836978141485, 54.384114086789836)
    assert math.isfinite(d) and d > 0


@pytest.mark.parametrize("make", [
    lambda: ss.SailTensors.circular_billowed(1.0, 2.7396591921957825e-160),
    lambda: ss.SailTensors.circular_billowed(1e7, -1e-300),
    lambda: ss.SailTensors.four_quadrant(1e7, 0.07961698407149959),
    lambda: ss.SailTensors.four_quadrant(np.float32(1e7), 0.06346075758615394).reduced(),
])
def test_shapes_at_the_ends_of_their_domains_pickle(make):
    import pickle

    t = make()
    back = pickle.loads(pickle.dumps(t))
    assert np.array_equal(back.j3, t.j3) and back.area_m2 == t.area_m2


def test_facet_sum_without_facets_names_validity():
    import json

    t = ss.SailTensors.quadrant(1.0, 0.05)
    rebuild, (state,) = t.__reduce__()
    doc = json.loads(state)
    doc["data"]["regions"][0]["facets"] = None  # the normals kept, the facets dropped
    bare = rebuild(json.dumps(doc))
    assert not bare.has_facets
    with pytest.raises(ss.ModelValidityError, match="validity"):
        ss.Sail(bare, ss.Optics.ideal()).force([0.0, 1.0, 0.0], AU, validity="facet_sum")  # edge-on: part back-lit


@pytest.mark.parametrize("call, name", [
    (lambda: ss.equinoctial_from_state([-36731132.06202137, 1.624131383069276e-147, -6614184.907489043],
                                       [1.1798540463914721e-151, 2668.341689821711, 3.819676223522384e-298], 5e-324), "mu"),
    (lambda: ss.keplerian_from_state([1e-100, 1e-100, 1e-100], [4519.512710774429, 3481.343100761031, -2064.041015959237],
                                     500000000000000.0), "r"),
    (lambda: ss.state_from_equinoctial(27273205.924140085, 0, 0.6, 0, 5.395316199835823e197, -1.3032360973633255e-131), "h, k"),
])
def test_orbit_inputs_beyond_their_domains(call, name):
    with pytest.raises(ss.InvalidInputError) as info:
        call()
    assert f"`{name}`" in str(info.value), str(info.value)


def test_the_no_drag_solution_of_a_sun_almost_along_t():
    n = ss.no_drag_solution([1.9, 2.2250738585072014e-308, -2.225073858507203e-309])
    assert np.isfinite(n).all() and abs(np.linalg.norm(n) - 1) < 1e-15 and n[0] == 0.0


def test_emissivities_summing_to_zero_name_both():
    with pytest.raises(ss.InvalidInputError, match="`eps_front, eps_back`"):
        ss.Optics(0.9, 1.0, 0.8, 0.5, 0.0, 0.0)
