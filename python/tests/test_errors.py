"""Bad input raises a ValueError subclass naming the argument; nothing panics. Every
exception of the package is a SolarsailError."""

import pickle

import numpy as np
import pytest

import solarsail as ss
import solarsail._native as native

# The message the binding has always given: the exception classes do not change it.
AREA_MESSAGE = "invalid `area_m2`: expected a number in [1e-12, 1e14] m² (a square of side in [1e-6, 1e7] m), got -2.0"


def test_exception_hierarchy():
    assert issubclass(ss.InvalidInputError, ValueError)
    assert issubclass(ss.ModelValidityError, ValueError)
    assert issubclass(ss.MeshFileError, ValueError)
    assert issubclass(ss.NumericalError, RuntimeError)


@pytest.mark.parametrize(
    "cls,builtins",
    [
        ("InvalidInputError", (ValueError,)),
        ("ModelValidityError", (ValueError,)),
        ("MeshFileError", (ValueError, OSError)),
        ("NumericalError", (RuntimeError,)),
    ],
)
def test_common_base_and_builtin_bases(cls, builtins):
    exc = getattr(ss, cls)
    assert issubclass(exc, ss.SolarsailError) and issubclass(ss.SolarsailError, Exception)
    for b in builtins:
        assert issubclass(exc, b)
    others = {ValueError, OSError, RuntimeError} - set(builtins)
    assert not any(issubclass(exc, o) for o in others)
    # one class, wherever it is imported from
    assert getattr(native, cls) is exc
    assert exc.__module__ == "solarsail" and exc.__doc__
    e = exc("invalid `x`: expected y, got z")
    assert str(e) == "invalid `x`: expected y, got z" and e.args == ("invalid `x`: expected y, got z",)
    back = pickle.loads(pickle.dumps(e))
    assert type(back) is exc and back.args == e.args
    assert ss.SolarsailError is native.SolarsailError


def test_raised_errors_are_caught_by_every_base():
    for base in (ss.InvalidInputError, ValueError, ss.SolarsailError):
        with pytest.raises(base, match="area_m2"):
            ss.SailTensors.flat_plate(-2.0)
    with pytest.raises(ss.InvalidInputError) as info:
        ss.SailTensors.flat_plate(-2.0)
    assert type(info.value) is ss.InvalidInputError
    assert str(info.value) == AREA_MESSAGE
    sail = ss.Sail(ss.SailTensors.flat_plate(1.0), ss.Optics.ideal())
    for base in (ss.ModelValidityError, ValueError, ss.SolarsailError):
        with pytest.raises(base, match="back-lit|lit"):
            sail.force([0, 0, 1], ss.AU_M)


def test_mesh_file_errors_are_os_errors(tmp_path):
    missing = tmp_path / "missing.obj"
    for base in (ss.MeshFileError, OSError, ValueError, ss.SolarsailError):
        with pytest.raises(base, match="missing.obj"):
            ss.SailTensors.from_obj(missing)
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nf 1 2 9\n")
    with pytest.raises(ss.MeshFileError) as info:
        ss.SailTensors.from_obj(bad)
    assert isinstance(info.value, OSError) and str(info.value) == info.value.args[0]


def test_python_side_checks_raise_the_same_classes():
    with pytest.raises(ss.SolarsailError, match="alpha"):
        ss.sun_direction(float("nan"))
    with pytest.raises(ss.InvalidInputError, match="nodes_u"):
        ss.parametric_tensors(lambda u, v: np.stack([u, v, 0 * u], axis=1), (0, 1), (0, 1), nodes_u=0)


@pytest.mark.parametrize(
    "field,value",
    [("rho", 1.5), ("rho", float("nan")), ("s", -0.1), ("b_front", -1.0), ("b_back", float("inf")), ("eps_front", -0.5), ("eps_back", -1.0)],
)
def test_optics_out_of_range(field, value):
    kw = dict(rho=0.9, s=1.0, b_front=0.8, b_back=0.5, eps_front=0.05, eps_back=0.3)
    kw[field] = value
    with pytest.raises(ss.InvalidInputError, match=field):
        ss.Optics(**kw)


@pytest.mark.parametrize("r_hat", [[0, 0, 0], [np.nan, 0, -1], [np.inf, 0, 0]])
def test_bad_r_hat(r_hat):
    sail = ss.Sail(ss.SailTensors.flat_plate(1.0), ss.Optics.ideal())
    with pytest.raises(ss.InvalidInputError, match="r_hat"):
        sail.force(r_hat, ss.AU_M)
    with pytest.raises(ss.InvalidInputError, match="r_hat"):
        sail.moment(r_hat, ss.AU_M)


def test_bad_r_hat_row_is_named():
    sail = ss.Sail(ss.SailTensors.flat_plate(1.0), ss.Optics.ideal())
    with pytest.raises(ss.InvalidInputError, match=r"r_hat\[1\]"):
        sail.force([[0, 0, -1], [0, 0, 0]], ss.AU_M)


@pytest.mark.parametrize("bad", [[1, 2], [[1, 2, 3, 4]], "abc", [[[0, 0, 1]]]])
def test_bad_shapes(bad):
    sail = ss.Sail(ss.SailTensors.flat_plate(1.0), ss.Optics.ideal())
    with pytest.raises(ss.InvalidInputError, match="r_hat"):
        sail.force(bad, ss.AU_M)


@pytest.mark.parametrize("d", [0.0, -1.0, float("nan"), 1e8])
def test_bad_distance(d):
    sail = ss.Sail(ss.SailTensors.flat_plate(1.0), ss.Optics.ideal())
    with pytest.raises(ss.InvalidInputError, match="distance_m"):
        sail.force([0, 0, -1], d)


def test_bad_meshes():
    v = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0]]
    with pytest.raises(ss.InvalidInputError, match=r"triangles\[1\]"):
        ss.SailTensors.from_mesh(v, [[0, 1, 2], [0, 1, 7]])
    with pytest.raises(ss.InvalidInputError, match=r"triangles\[0\]"):
        ss.SailTensors.from_mesh(v, [[0, 1, 3]])  # collinear: degenerate
    with pytest.raises(ss.InvalidInputError, match=r"triangles\[0\]"):
        ss.SailTensors.from_mesh(v, [[0, 0, 1]])
    with pytest.raises(ss.InvalidInputError, match=r"triangles\[0\]"):
        ss.SailTensors.from_mesh(v, [[0, -1, 2]])
    with pytest.raises(ss.InvalidInputError, match=r"triangles\[0\]"):
        ss.SailTensors.from_mesh(v, [[0, 1.5, 2]])
    with pytest.raises(ss.InvalidInputError, match=r"vertices\[2\]"):
        ss.SailTensors.from_mesh([[0, 0, 0], [1, 0, 0], [np.nan, 1, 0]], [[0, 1, 2]])
    with pytest.raises(ss.InvalidInputError, match="triangles"):
        ss.SailTensors.from_mesh(v, [[0, 1]])
    with pytest.raises(ss.InvalidInputError, match="groups"):
        ss.SailTensors.from_mesh_groups(v, [[0, 1, 2]], [0, 1])


def test_bad_shape_parameters():
    with pytest.raises(ss.InvalidInputError, match="billow"):
        ss.SailTensors.four_quadrant(side=100.0, billow=0.7)
    with pytest.raises(ss.InvalidInputError, match="side"):
        ss.SailTensors.quadrant(side=-1.0, billow=0.04)
    with pytest.raises(ss.InvalidInputError, match="radius"):
        ss.SailTensors.circular_billowed(radius=0.0, alpha_max=-0.1)
    with pytest.raises(ss.InvalidInputError, match="alpha_max"):
        ss.SailTensors.circular_billowed(radius=1.0, alpha_max=float("nan"))
    with pytest.raises(ss.InvalidInputError, match="area_m2"):
        ss.SailTensors.flat_plate(-2.0)
    with pytest.raises(ss.InvalidInputError, match="rotation"):
        ss.SailTensors.flat_plate(1.0).rotated(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ss.InvalidInputError, match="validity"):
        ss.Sail(ss.SailTensors.flat_plate(1.0), ss.Optics.ideal()).force([0, 0, -1], ss.AU_M, validity="maybe")
    with pytest.raises(ss.InvalidInputError, match="p_1au_n_m2"):
        ss.SolarPressure.finite_disk(-1.0)


@pytest.mark.parametrize(
    "call",
    [
        lambda s: s.force(np.array([0, 0, -1], dtype=complex), ss.AU_M),
        lambda s: s.force(np.array([0, 0, -1 + 1e-3j]), ss.AU_M),
        lambda s: s.force([0.0, 0.0, -1.0], np.array(ss.AU_M, dtype=complex)),
        lambda s: ss.sun_direction(0.1 + 0.2j),
        lambda s: ss.j2_acceleration(np.array([7e6, 0, 0], dtype=np.complex64)),
    ],
)
def test_complex_input_is_refused_not_cast(call, optics):
    sail = ss.Sail(ss.SailTensors.flat_plate(100.0), optics)
    with pytest.raises(ss.InvalidInputError, match="complex"):
        call(sail)
