"""Every user-facing object pickles (for process pools and Dask sweeps) and comes back equal."""

import pickle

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
