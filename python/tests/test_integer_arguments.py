"""Integer arguments: one checked path in the binding (``convert::int_in``).

Each takes what ``operator.index`` takes (Python ints, numpy integer scalars); a float is a
TypeError; an integer outside the argument's range, however large, is an InvalidInputError
naming the argument and the range (never an OverflowError or a MemoryError).
"""

import re

import numpy as np
import pytest

import solarsail as ss

R_LIT = [0.0, 0.0, -1.0]


@pytest.fixture(scope="module")
def tensors():
    return ss.SailTensors.four_quadrant(100.0, 0.04)


@pytest.fixture(scope="module")
def sail(tensors):
    return ss.Sail(tensors, ss.Optics.ideal())


def plane(u, v):
    return np.stack([u, v, np.zeros_like(u)], axis=-1)


def refused(fn, name, lo, hi):
    """fn() raises an InvalidInputError naming `name` and the range lo to hi."""
    with pytest.raises(ss.InvalidInputError) as info:
        fn()
    msg = str(info.value)
    assert f"`{name}`" in msg, msg
    assert f"from {lo} to {hi}" in msg, msg
    return msg


# the examples: each raised OverflowError or MemoryError without naming the argument


def test_negative_slice_index(tensors):
    refused(lambda: tensors.slice("j3", -1), "k", 0, 2)


def test_negative_part(sail):
    refused(lambda: sail.force_optics_jacobian(R_LIT, ss.AU_M, part=-1), "part", 0, 0)


def test_negative_month():
    refused(lambda: ss.julian_date(2000, -1, 1.0), "month", 1, 12)


@pytest.mark.parametrize("sign", [2**31, 2**63, -2**63 - 1, 10**30])
def test_huge_sign(sign):
    msg = refused(lambda: ss.srp_only_optimum([0.6, 0.0, 0.8], sign=sign), "sign", -1, 1)
    assert str(sign) in msg


@pytest.mark.parametrize("day", [-1, 0, 367, 2**32, 2**64])
def test_day_of_year_out_of_range(day):
    m = ss.Nrlmsise00()
    for method in (m.density, m.evaluate):
        refused(lambda: method(day, 29000.0, 400e3, 1.0, -1.2, 150.0, 150.0, 4.0), "day_of_year", 1, 366)


@pytest.mark.parametrize("n", [0, -1, 4097, 2**31, 2**62, 2**64, 10**5000], ids=["0", "-1", "4097", "2**31", "2**62", "2**64", "10**5000"])
def test_quadrature_node_counts(n):
    refused(lambda: ss.SailTensors.circular_billowed_quadrature(1.0, 0.1, n, 8), "nodes_r", 1, 4096)
    refused(lambda: ss.SailTensors.circular_billowed_quadrature(1.0, 0.1, 8, n), "nodes_theta", 1, 4096)


def test_a_huge_integer_is_described_not_printed():
    msg = refused(lambda: ss.SailTensors.circular_billowed_quadrature(1.0, 0.1, -(10**5000), 8), "nodes_r", 1, 4096)
    assert "negative integer of" in msg and len(msg) < 200, msg


@pytest.mark.parametrize("n", [float("inf"), float("nan"), 2.0, np.float64(3.0)])
def test_parametric_node_counts_that_are_floats_are_type_errors(n):
    with pytest.raises(TypeError, match="`nodes_u`"):
        ss.parametric_tensors(plane, (0.0, 1.0), (0.0, 1.0), nodes_u=n)


@pytest.mark.parametrize("n", [0, -3, 4097, 2**64])
def test_parametric_node_counts_out_of_range(n):
    refused(lambda: ss.parametric_tensors(plane, (0.0, 1.0), (0.0, 1.0), nodes_v=n), "nodes_v", 1, 4096)


def test_parametric_node_product_is_bounded():
    with pytest.raises(ss.InvalidInputError, match=r"`nodes_u, nodes_v`.*4194304"):
        ss.parametric_tensors(plane, (0.0, 1.0), (0.0, 1.0), nodes_u=4096, nodes_v=2048)


# the other integer arguments


@pytest.mark.parametrize("method", ["force_optics_jacobian", "moment_optics_jacobian"])
@pytest.mark.parametrize("part", [-1, 1, 2**64])
def test_part_of_the_batched_jacobians(sail, method, part):
    refused(lambda: getattr(sail, method)(R_LIT, ss.AU_M, part=part), "part", 0, 0)


@pytest.mark.parametrize("method", ["tensor_partials", "centre_partials"])
def test_part_of_the_partials(method):
    t = ss.SailTensors.flat_plate(1.0)
    two = ss.Sail.from_parts([(t, ss.Optics.ideal()), (t, ss.Optics.ideal())])
    refused(lambda: getattr(two, method)(R_LIT, ss.AU_M, part=2), "part", 0, 1)
    getattr(two, method)(R_LIT, ss.AU_M, part=np.int64(1))  # the last part is accepted


@pytest.mark.parametrize("fn", [ss.srp_only_optimum, ss.no_drag_solution])
def test_sign_of_the_optima(fn):
    refused(lambda: fn([0.6, 0.0, 0.8], sign=-2), "sign", -1, 1)
    with pytest.raises(ss.InvalidInputError, match="`sign`"):
        fn([0.6, 0.0, 0.8], sign=0)
    assert np.array_equal(fn([0.6, 0.0, 0.8], sign=np.int8(-1)), fn([0.6, 0.0, 0.8], sign=-1))


def test_sign_of_the_aerodynamic_optimum():
    refused(lambda: ss.aero_only_optimum(sign=2**63), "sign", -1, 1)
    assert ss.aero_only_optimum(sign=np.int32(-1)) == ss.aero_only_optimum(sign=-1)


@pytest.mark.parametrize("year", [1582, 10000, -(2**63), 2**63])
def test_year(year):
    refused(lambda: ss.julian_date(year, 1, 1.0), "year", 1583, 9999)


@pytest.mark.parametrize("k", [3, 2**64])
def test_slice_index_above_two(tensors, k):
    refused(lambda: tensors.slice("k3", k), "k", 0, 2)


# what is accepted, and the wrong types


def test_numpy_integers_and_python_bools_are_integers(tensors):
    assert np.array_equal(tensors.slice("j3", np.int64(1)), tensors.slice("j3", 1))
    assert np.array_equal(tensors.slice("j3", np.uint8(2)), tensors.slice("j3", 2))
    assert np.array_equal(tensors.slice("j3", True), tensors.slice("j3", 1))  # operator.index(True) == 1
    assert ss.julian_date(np.int16(2000), np.int64(1), 1.5) == ss.julian_date(2000, 1, 1.5) == 2451545.0
    a = ss.SailTensors.circular_billowed_quadrature(1.0, 0.1, np.int64(6), np.uint16(12))
    b = ss.SailTensors.circular_billowed_quadrature(1.0, 0.1, 6, 12)
    assert np.array_equal(a.j3, b.j3)


def test_default_node_counts_are_kept():
    a = ss.SailTensors.circular_billowed_quadrature(1.0, 0.1)
    b = ss.SailTensors.circular_billowed_quadrature(1.0, 0.1, 48, 96)
    assert np.array_equal(a.j2, b.j2) and np.array_equal(a.k3, b.k3)


@pytest.mark.parametrize("k", [1.0, 1.5, float("nan"), np.float64(1.0), np.bool_(True), "1", None, [1]])
def test_non_integers_are_type_errors_naming_the_argument(tensors, k):
    with pytest.raises(TypeError, match="`k`") as info:
        tensors.slice("j3", k)
    assert not isinstance(info.value, ValueError)


def test_the_type_error_names_numpy_types(tensors):
    with pytest.raises(TypeError, match=re.escape("got a numpy.bool")):
        tensors.slice("j3", np.bool_(False))


# index arrays: the same ranges, naming the row


def test_triangle_indices_name_the_row_and_the_range():
    v = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0]]
    for tris in ([[0, 1, 2], [0, 1, 4]], [[0, 1, 2], [0, -1, 2]], np.array([[0, 1, 2], [2**63, 0, 1]], dtype=np.uint64),
                 [[0, 1, 2], [0, 1, 2.5]]):
        refused(lambda: ss.SailTensors.from_mesh(v, tris), "triangles[1]", 0, 3)
    # integral floats are read as indices
    assert ss.SailTensors.from_mesh(v, [[0.0, 1.0, 2.0]]).area_m2 == ss.SailTensors.from_mesh(v, [[0, 1, 2]]).area_m2


def test_group_labels_name_the_row_and_the_range():
    v = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]
    t = [[0, 1, 2], [1, 3, 2]]
    for groups in ([0, 2**40], [0, -1], np.array([0, 2**64 - 1], dtype=np.uint64), [0, 0.5]):
        refused(lambda: ss.SailTensors.from_mesh_groups(v, t, groups), "groups[1]", 0, 1)
    assert len(ss.SailTensors.from_mesh_groups(v, t, np.array([1, 0], dtype=np.int8))) == 2
