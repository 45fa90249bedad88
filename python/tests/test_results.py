"""Results with several fields are small read-only classes: fields by attribute and by key,
pickle round trips, a readable repr, and complete type annotations."""

import pickle
import typing

import numpy as np
import pytest

import solarsail as ss
from solarsail import _results

MU = ss.MU_EARTH


def _state():
    return ss.state_from_keplerian(7.1e6, 0.05, 0.9, 0.4, 1.2, 2.0)


def _sail(optics):
    return ss.Sail(ss.SailTensors.quadrant(side=100.0, billow=0.04), optics)


def make_results(optics):
    """(class, result) for every function returning a result class."""
    sail = _sail(optics)
    r, v = _state()
    msis = ss.Nrlmsise00()
    args = (172, 29000.0, 400e3, np.radians(60), np.radians(-70), 150.0, 150.0, 4.0)
    run = ss.heliocentric_run(ss.Sail(ss.SailTensors.flat_plate(1e4), optics), mass_kg=80.0, days=5.0, law="flat_sail")
    return [
        (ss.MaxDotAttitude, ss.max_dot_attitude(sail, [0.0, 1.0, 0.0], [1.0, 0.0, 0.0])),
        (ss.StationaryPoint, ss.max_force_stationary_points(sail)[0]),
        (ss.OpticsDependences, ss.optics_dependences(optics)),
        (ss.TensorPartials, sail.tensor_partials(ss.sun_direction(0.4, 0.3), ss.AU_M)),
        (ss.RunSummary, run.summary),
        (ss.KeplerianElements, ss.keplerian_from_state(r, v)),
        (ss.EquinoctialElements, ss.equinoctial_from_state(r, v)),
        (ss.KeplerianRates, ss.keplerian_rates(r, v, [1e-6, 2e-6, 3e-6])),
        (ss.EquinoctialRates, ss.equinoctial_rates(r, v, [1e-6, 2e-6, 3e-6])),
        (ss.Nrlmsise00Output, msis.evaluate(*args)),
        (ss.Nrlmsise00Output, msis.evaluate(172, [0.0, 3600.0], [300e3, 400e3], 0.1, 0.2, 150.0, 150.0, 4.0)),
        (ss.MissionResult, ss.Mission.leo_inclination(700e3, 2e-4, 0.05).run()),
        (ss.AttitudeResult, ss.optimal_attitude(ss.FlatPlate(2e-4, 25.8), [-0.6, 0.5, 0.62449979983984], density=1e-13,
                                                speed=7.5e3, radius=7.07e6, cos_theta=0.5)),
        (ss.AttitudeBatchResult, ss.optimal_attitudes(ss.FlatPlate(2e-4, 25.8), [[-0.6, 0.5, 0.62449979983984]] * 2,
                                                      density=1e-13, speed=7.5e3, radius=7.07e6, cos_theta=[0.5, -0.5])),
        (ss.TensorAttitudeResult, ss.optimal_attitude_tensor(ss.Sail(ss.SailTensors.flat_plate(100.0), ss.Optics.ideal()), 2.0,
                                                             [-0.6, 0.5, 0.62449979983984], density=1e-13, speed=7.5e3,
                                                             radius=7.07e6, cos_theta=0.5)),
        (ss.TensorAttitudeBatchResult, ss.optimal_attitudes_tensor(
            ss.Sail(ss.SailTensors.flat_plate(100.0), ss.Optics.ideal()), 2.0, [[-0.6, 0.5, 0.62449979983984]] * 2,
            density=1e-13, speed=7.5e3, radius=7.07e6, cos_theta=[0.5, -0.5])),
    ]


def same(a, b):
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return np.array_equal(a, b)
    return a == b


def test_every_result_class_is_returned_and_exported(optics):
    returned = {type(res) for _, res in make_results(optics)}
    assert returned == {getattr(ss, n) for n in _results.__all__}
    for cls in returned:
        assert getattr(ss, cls.__name__) is cls and cls.__doc__


def test_fields_by_attribute_and_by_key(optics):
    for cls, res in make_results(optics):
        assert type(res) is cls
        keys = list(res.keys())
        assert keys == list(cls._fields) == list(res) and len(res) == len(keys)
        for k in keys:
            assert k in res
            assert same(getattr(res, k), res[k]), (cls.__name__, k)
        assert list(res.to_dict()) == keys and dict(res).keys() == res.to_dict().keys()
        assert "no_such_field" not in res
        with pytest.raises(KeyError):
            res["no_such_field"]
        with pytest.raises(AttributeError):
            res.no_such_field
        with pytest.raises(AttributeError):
            setattr(res, keys[0], 1.0)


def test_pickle_round_trip_and_equality(optics):
    for cls, res in make_results(optics):
        back = pickle.loads(pickle.dumps(res))
        assert type(back) is cls and back == res, cls.__name__
        assert not (back != res)
    a = ss.optics_dependences(optics)
    b = ss.optics_dependences(ss.Optics(rho=0.8, s=0.9, b_front=0.7, b_back=0.5, eps_front=0.05, eps_back=0.3))
    assert a != b and a != a.to_dict()


def test_repr_names_the_class_and_the_fields(optics):
    for cls, res in make_results(optics):
        text = repr(res)
        assert text.startswith(cls.__name__ + "(") and text.endswith(")")
        assert "\n" not in text and len(text) < 1000, text
        for k in res:
            assert f"{k}=" in text
    p = ss.max_force_stationary_points(_sail(optics))[0]
    assert repr(p) == f"StationaryPoint(alpha={p.alpha!r}, delta={p.delta!r}, value={p.value!r}, kind={p.kind!r})"
    m = ss.max_dot_attitude(_sail(optics), [0.0, 1.0, 0.0], [1.0, 0.0, 0.0])
    assert "r_hat_body=array([" in repr(m) and "body_to_frame=array([[" in repr(m)
    tp = _sail(optics).tensor_partials(ss.sun_direction(0.4, 0.3), ss.AU_M)
    assert "d_j3=<array shape=(3, 3, 3, 3) dtype=float64>" in repr(tp)


def test_every_field_is_annotated():
    for name in _results.__all__:
        cls = getattr(ss, name)
        hints = typing.get_type_hints(cls)
        assert set(cls._fields) <= set(hints), name


def test_values_are_those_of_the_computation(optics):
    sail = _sail(optics)
    out = ss.max_dot_attitude(sail, [0.0, 1.0, 0.0], [1.0, 0.0, 0.0])
    f = out.body_to_frame @ sail.force(out.r_hat_body, ss.AU_M)
    assert f[1] == pytest.approx(out.value_n, rel=1e-12)
    for p in ss.max_force_stationary_points(sail):
        assert p.kind in ("maximum", "minimum", "saddle")
        assert np.linalg.norm(sail.force(ss.sun_direction(p.alpha, p.delta), ss.AU_M)) == pytest.approx(p.value, rel=1e-12)
    r, v = _state()
    k = ss.keplerian_from_state(r, v)
    assert (k.a, k.e, k.i) == pytest.approx((7.1e6, 0.05, 0.9), rel=1e-10)
    q = ss.equinoctial_from_state(r, v)
    r2, v2 = ss.state_from_equinoctial(**q)
    np.testing.assert_allclose(r2, r, rtol=1e-12)
    r3, _ = ss.state_from_equinoctial(q.p, q.f, q.g, q.h, q.k, q.l)
    np.testing.assert_array_equal(r3, r2)


def test_constructor_checks_the_fields():
    c = ss.OpticsDependences(c_b_back=1.0, c_eps_front=2.0, c_eps_back=3.0)
    assert c == ss.OpticsDependences(1.0, 2.0, 3.0)
    with pytest.raises(TypeError, match="missing"):
        ss.OpticsDependences(c_b_back=1.0)
    with pytest.raises(TypeError, match="no field"):
        ss.OpticsDependences(1.0, 2.0, 3.0, extra=4.0)
