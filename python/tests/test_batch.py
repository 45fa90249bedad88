"""Batched calls: every batched method, on a batch large enough to run in parallel, equals its
row-by-row calls bit for bit, names the first failing row, broadcasts single arguments, and
gives the same bits with one thread as with two."""

import os
import pathlib
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import solarsail as ss
import solarsail._native as native

PAR = native._PARALLEL_ROWS  # the larger of the two thresholds (cheap rows, costly rows)
N = PAR + 600  # parallel for every method, in several chunks, the last one short
RNG = np.random.default_rng(20240607)

OPTICS = ss.Optics(rho=0.9, s=1.0, b_front=0.8, b_back=0.5, eps_front=0.05, eps_back=0.3)
QUADRANT = ss.SailTensors.four_quadrant(100.0, 0.04)
SAIL = ss.Sail(QUADRANT, OPTICS)
DISK = ss.Sail(QUADRANT, OPTICS, ss.SolarPressure.finite_disk())
PLATE = ss.FlatPlate(a0=2e-4, area_to_mass=25.79)
ATMOSPHERE = ss.ExponentialAtmosphere()
MSIS = ss.Nrlmsise00()


def unit(n):
    v = RNG.normal(size=(n, 3))
    return v / np.linalg.norm(v, axis=1)[:, None]


# Sun directions on which the four-quadrant sail is lit (alpha below 60 degrees).
R_HAT = ss.sun_direction(RNG.uniform(0.0, 1.0, N), RNG.uniform(0.0, 2 * np.pi, N))
DIST = ss.AU_M * RNG.uniform(0.3, 2.0, N)
NORMALS = unit(N)
SUNS = unit(N)
RHO = 10.0 ** RNG.uniform(-14, -10, N)
SPEED = RNG.uniform(7.0e3, 8.0e3, N)
VEL = unit(N) * 7.6e3
R_POS = unit(N) * RNG.uniform(6.6e6, 7.5e6, N)[:, None]
ALT = RNG.uniform(100e3, 900e3, N)
ALPHA = RNG.uniform(0.0, 2 * np.pi, N)
BETA = RNG.uniform(-1.5, 1.5, N)
T_S = RNG.uniform(0.0, 3.0e7, N)
SECONDS = RNG.uniform(0.0, 86400.0, N)
LAT = RNG.uniform(-1.5, 1.5, N)
LON = RNG.uniform(-3.1, 3.1, N)
SUN_POS = np.array([1.0, 0.3, 0.1]) * ss.AU_M
# a sail that is back-lit for some directions (is_lit and back_lit_count vary)
MESH_V = np.array([[0, 0, 0], [1, 0, 0.2], [0, 1, -0.2], [1, 1, 0.1]], float)
MESH = ss.SailTensors.from_mesh(MESH_V, np.array([[0, 1, 3], [0, 3, 2]]))
ANY_DIR = unit(N)

# name -> (batched call on row arrays, the row arrays, the error argument, the bad row value)
# Each call is made with the arrays, and with row i of every array for the row-by-row check.
CASES = {
    "Sail.force": (lambda r, d: SAIL.force(r, d), (R_HAT, DIST), "r_hat", [0, 0, 0]),
    "Sail.moment": (lambda r, d: SAIL.moment(r, d), (R_HAT, DIST), "r_hat", [0, 0, 0]),
    "Sail.force_and_moment": (lambda r, d: DISK.force_and_moment(r, d), (R_HAT, DIST), "r_hat", [np.nan, 0, -1]),
    "Sail.moment_about": (lambda r, d: SAIL.moment_about(r, d, [1.0, 2.0, 3.0]), (R_HAT, DIST), "r_hat", [0, 0, 0]),
    "Sail.centre_of_pressure_line": (lambda r, d: SAIL.centre_of_pressure_line(r, d), (R_HAT, DIST), "r_hat", [0, 0, 0]),
    "Sail.force_jacobian": (lambda r, d: SAIL.force_jacobian(r, d), (R_HAT, DIST), "r_hat", [0, 0, 0]),
    "Sail.moment_jacobian": (lambda r, d: SAIL.moment_jacobian(r, d), (R_HAT, DIST), "r_hat", [0, 0, 0]),
    "Sail.force_optics_jacobian": (lambda r, d: SAIL.force_optics_jacobian(r, d), (R_HAT, DIST), "r_hat", [0, 0, 0]),
    "Sail.moment_optics_jacobian": (lambda r, d: SAIL.moment_optics_jacobian(r, d), (R_HAT, DIST), "r_hat", [0, 0, 0]),
    "Sail.distance_partials": (lambda r, d: DISK.distance_partials(r, d), (R_HAT, DIST), "distance_m", -1.0),
    "SailTensors.is_lit": (lambda r: MESH.is_lit(r), (ANY_DIR,), "r_hat", [0, 0, 0]),
    "SailTensors.back_lit_count": (lambda r: MESH.back_lit_count(r), (ANY_DIR,), "r_hat", [0, 0, 0]),
    "SolarPressure.pressure": (lambda d: ss.SolarPressure.finite_disk().pressure(d), (DIST,), "distance_m", -1.0),
    "SolarPressure.derivative": (lambda d: ss.SolarPressure.point_source().derivative(d), (DIST,), "distance_m", np.nan),
    "FlatPlate.srp_acceleration": (lambda n, s: PLATE.srp_acceleration(n, s), (NORMALS, SUNS), "normal_tnh", [0, 0, 0]),
    "FlatPlate.aero_acceleration": (lambda n, r, v: PLATE.aero_acceleration(n, r, v), (NORMALS, RHO, SPEED), "density", -1.0),
    "FlatPlate.aero_acceleration_relative": (
        lambda n, w: PLATE.aero_acceleration_relative(n, 1e-12, w), (NORMALS, VEL), "normal_tnh", [0, 0, 0]),
    "FlatPlate.acceleration": (lambda n, s: PLATE.acceleration(n, s, 1e-12, 7.6e3), (NORMALS, SUNS), "sun_tnh", [0, 0, 0]),
    "srp_only_optimum": (lambda s: ss.srp_only_optimum(s), (SUNS,), "sun_tnh", [0, 0, 0]),
    "no_drag_solution": (lambda s: ss.no_drag_solution(s, sign=-1), (SUNS,), "sun_tnh", [np.inf, 0, 0]),
    "normal_from_angles": (lambda a, b: ss.normal_from_angles(a, b), (ALPHA, BETA), "alpha", np.nan),
    "angles_from_normal": (lambda v: ss.angles_from_normal(v), (NORMALS,), "v", [0, 0, 0]),
    "aero_force_moment": (lambda w, r: ss.aero_force_moment(QUADRANT, w, r, validity="unchecked"), (VEL, RHO), "density", -1.0),
    "ExponentialAtmosphere.density": (lambda h: ATMOSPHERE.density(h), (ALT,), "altitude_m", -1e6),
    "ExponentialAtmosphere.scale_height": (lambda h: ATMOSPHERE.scale_height(h), (ALT,), "altitude_m", np.nan),
    "paper_sun_direction": (lambda t: ss.paper_sun_direction(t), (T_S,), "t_s", np.nan),
    "shadow_cylindrical": (lambda r: ss.shadow_cylindrical(r, [1.0, 0.0, 0.0]), (R_POS,), "r", [np.nan, 0, 0]),
    "shadow_conical": (lambda r: ss.shadow_conical(r, SUN_POS), (R_POS,), "r", [np.nan, 0, 0]),
    "j2_acceleration": (lambda r: ss.j2_acceleration(r), (R_POS,), "r", [0, 0, 0]),
    "Nrlmsise00.density": (
        lambda t, h, la, lo: MSIS.density(172, t, h, la, lo, 150.0, 150.0, 4.0), (SECONDS, ALT, LAT, LON), "altitude_m", -5.0),
    "Nrlmsise00.evaluate": (
        lambda t, h, la, lo: MSIS.evaluate(172, t, h, la, lo, 150.0, 150.0, [4.0] * 7), (SECONDS, ALT, LAT, LON), "latitude_rad", np.nan),
}


def parts(out):
    """The arrays of a result: itself, the items of a tuple, or the fields of a record."""
    if isinstance(out, tuple):
        return list(out)
    if hasattr(out, "_fields"):
        return [getattr(out, f) for f in out._fields]
    if hasattr(out, "keys"):
        return [out[k] for k in out.keys()]
    return [out]


def row(arrays, i):
    return [a[i] for a in arrays]


@pytest.mark.parametrize("name", list(CASES))
def test_batch_equals_rows_bit_for_bit(name):
    call, arrays, _, _ = CASES[name]
    batch = parts(call(*arrays))
    assert len(batch[0]) == N
    rows = [parts(call(*row(arrays, i))) for i in range(N)]
    for k, b in enumerate(batch):
        expected = np.array([r[k] for r in rows])
        assert b.shape == expected.shape, (name, k)
        assert np.array_equal(b, expected), (name, k)


# which row array the error argument of each case is (the first one if not listed)
BAD_ARRAY = {"Sail.distance_partials": 1, "FlatPlate.aero_acceleration": 1, "FlatPlate.acceleration": 1,
             "aero_force_moment": 1, "Nrlmsise00.density": 1, "Nrlmsise00.evaluate": 2}


def with_bad_rows(name, ks):
    _, arrays, _, bad = CASES[name]
    args = [a.copy() for a in arrays]
    for k in ks:
        args[BAD_ARRAY.get(name, 0)][k] = bad
    return args


@pytest.mark.parametrize("name", list(CASES))
@pytest.mark.parametrize("k", [5, N - 3])
def test_error_names_the_row(name, k):
    call, _, arg, _ = CASES[name]
    with pytest.raises(ss.InvalidInputError, match=rf"`{arg}\[{k}\]`"):
        call(*with_bad_rows(name, [k]))


@pytest.mark.parametrize("name", ["Sail.force_and_moment", "FlatPlate.srp_acceleration", "j2_acceleration", "Nrlmsise00.density"])
def test_first_failing_row_is_reported(name):
    call, _, arg, _ = CASES[name]
    # bad rows in four chunks, computed by either thread: the lowest one is reported
    args = with_bad_rows(name, [N - 2, PAR + 300, 1100, 400])
    for _ in range(5):
        with pytest.raises(ss.InvalidInputError, match=rf"`{arg}\[400\]`"):
            call(*args)


def test_single_inputs_return_single_outputs():
    f, m = SAIL.force_and_moment(R_HAT[0], DIST[0])
    assert f.shape == m.shape == (3,)
    assert isinstance(ATMOSPHERE.density(400e3), float)
    assert isinstance(MESH.is_lit(ANY_DIR[0]), bool)
    assert isinstance(MESH.back_lit_count(ANY_DIR[0]), int)
    assert ss.SolarPressure.point_source().pressure(DIST[:6].reshape(2, 3)).shape == (2, 3)


def test_single_vector_broadcasts_against_rows():
    sun = SUNS[7]
    assert np.array_equal(PLATE.srp_acceleration(NORMALS, sun), PLATE.srp_acceleration(NORMALS, np.tile(sun, (N, 1))))
    assert np.array_equal(PLATE.srp_acceleration(sun, NORMALS), PLATE.srp_acceleration(np.tile(sun, (N, 1)), NORMALS))
    # a single Sun direction against N distances, and N directions at one distance
    f = SAIL.force(R_HAT[3], DIST)
    assert f.shape == (N, 3)
    assert np.array_equal(f, SAIL.force(np.tile(R_HAT[3], (N, 1)), DIST))
    assert np.array_equal(SAIL.force(R_HAT, ss.AU_M), SAIL.force(R_HAT, np.full(N, ss.AU_M)))
    a = PLATE.aero_acceleration(NORMALS[0], RHO, 7.6e3)
    assert np.array_equal(a, PLATE.aero_acceleration(np.tile(NORMALS[0], (N, 1)), RHO, np.full(N, 7.6e3)))
    d = MSIS.density(172, 0.0, ALT, 0.1, 0.2, 150.0, 150.0, 4.0)
    assert d.shape == (N,)


def test_mismatched_lengths_name_the_argument_and_length():
    with pytest.raises(ss.InvalidInputError, match=rf"`sun_tnh`.*\({N}, 3\)"):
        PLATE.srp_acceleration(NORMALS, SUNS[:-1])
    with pytest.raises(ss.InvalidInputError, match=rf"`distance_m`.*length {N}"):
        SAIL.force(R_HAT, DIST[:-2])
    with pytest.raises(ss.InvalidInputError, match=rf"`speed`.*length {N}"):
        PLATE.aero_acceleration(NORMALS, RHO, SPEED[:10])
    with pytest.raises(ss.InvalidInputError, match=rf"`density`.*length {N}"):
        ss.aero_force_moment(QUADRANT, VEL, RHO[:5])
    with pytest.raises(ss.InvalidInputError, match=rf"`longitude_rad`.*length {N}"):
        MSIS.density(172, SECONDS, ALT, LAT, LON[:3], 150.0, 150.0, 4.0)


# Computes a few batches and a failing batch in a fresh interpreter and saves them.
SCRIPT = textwrap.dedent(
    """
    import sys
    import numpy as np
    sys.path.insert(0, {tests!r})
    import test_batch as t
    out = {{}}
    for name in {names!r}:
        call, arrays, _, _ = t.CASES[name]
        for k, a in enumerate(t.parts(call(*arrays))):
            out[f"{{name}}:{{k}}"] = np.asarray(a)
    r = t.R_HAT.copy()
    for k in (t.N - 2, t.PAR + 9, 900):
        r[k] = 0.0
    try:
        t.SAIL.force(r, t.DIST)
    except t.ss.InvalidInputError as e:
        out["error"] = np.array(str(e))
    np.savez(sys.argv[1], **out)
    """
)

THREAD_CASES = ["Sail.force_and_moment", "Sail.force_jacobian", "SailTensors.back_lit_count",
                "FlatPlate.aero_acceleration", "aero_force_moment", "j2_acceleration", "Nrlmsise00.evaluate"]


def run_with_threads(threads, path):
    env = dict(os.environ, RAYON_NUM_THREADS=str(threads))
    script = SCRIPT.format(tests=str(pathlib.Path(__file__).parent), names=THREAD_CASES)
    subprocess.run([sys.executable, "-c", script, str(path)], env=env, check=True)
    with np.load(path) as z:
        return {k: z[k] for k in z.files}


def test_one_thread_and_two_threads_give_the_same_bits(tmp_path):
    one = run_with_threads(1, tmp_path / "one.npz")
    two = run_with_threads(2, tmp_path / "two.npz")
    assert one.keys() == two.keys() and len(one) > len(THREAD_CASES)
    for k in one:
        assert one[k].dtype == two[k].dtype and np.array_equal(one[k], two[k]), k
    assert "r_hat[900]" in str(one["error"]) and str(one["error"]) == str(two["error"])
    # and the same as in this process, on the default pool
    for name in THREAD_CASES:
        call, arrays, _, _ = CASES[name]
        for k, a in enumerate(parts(call(*arrays))):
            assert np.array_equal(one[f"{name}:{k}"], a), name
