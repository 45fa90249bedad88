"""Every argument has a domain: outside it, an InvalidInputError (or, for a file, a
MeshFileError) names the argument as the caller spelled it; inside it, results are finite.

Each case here is an input that was once accepted (or refused under another name)."""

import math

import numpy as np
import pytest

import solarsail as ss

R = [7.0e6, 0.0, 0.0]
V = [0.0, 7.5e3, 0.0]


def names(info, name):
    return f"`{name}`" in str(info.value)


def test_from_arrays_holds_tensors_to_the_identities_of_a_surface():
    t = ss.SailTensors.quadrant(100.0, 0.04).about([1.0, 2.0, 3.0])
    arrays = [t.j1, t.j2, t.j3, t.k2, t.k3, t.l]
    back = ss.SailTensors.from_arrays(*arrays, reference_point=t.reference_point)
    assert back.area_m2 == pytest.approx(t.area_m2, rel=1e-15)
    with pytest.raises(ss.InvalidInputError) as info:
        ss.SailTensors.from_arrays(*[-a for a in arrays])
    assert names(info, "j2")
    j3 = t.j3.copy()
    j3[0, 1, 1] += 1e-5 * t.area_m2  # breaks the full symmetry (and J3_ijj = J1_i)
    with pytest.raises(ss.InvalidInputError) as info:
        ss.SailTensors.from_arrays(t.j1, t.j2, j3, t.k2, t.k3, t.l)
    assert names(info, "j3")
    k2 = t.k2 + 1e-5 * np.abs(t.k2).max() * np.eye(3)  # tr K2 = 0 since (p x n) . n = 0
    with pytest.raises(ss.InvalidInputError) as info:
        ss.SailTensors.from_arrays(t.j1, t.j2, t.j3, k2, t.k3, t.l, reference_point=t.reference_point)
    assert names(info, "k2")
    r = t.reduced()  # the reduced-moment tensors (eq 33) come back too
    ss.SailTensors.from_arrays(r.j1, r.j2, r.j3, r.k2, r.k3, r.l, reference_point=r.reference_point)


@pytest.mark.parametrize("method, name", [("about", "point"), ("translated", "offset")])
def test_points_of_the_body_frame_are_bounded(method, name):
    t = ss.SailTensors.circular_billowed(1.9, -0.275)
    with pytest.raises(ss.InvalidInputError) as info:
        getattr(t, method)([0.75, 2.0, 1e308])
    assert names(info, name)
    moved = getattr(t, method)([0.75, 2.0, 9e6])
    assert np.isfinite(moved.l).all() and np.isfinite(moved.k3).all()


def test_from_facets_names_the_python_arrays():
    with pytest.raises(ss.InvalidInputError) as info:
        ss.SailTensors.from_facets([[0.0, 0.0, 1.0]] * 3, [1.0, 1.0], [[0.0, 0.0, 0.0]] * 3)
    assert names(info, "normals, areas, centroids")
    with pytest.raises(ss.InvalidInputError) as info:
        ss.SailTensors.from_facets([[math.nan, 0.0, 0.0]], [1.0], [[0.0, 0.0, 0.0]])
    assert names(info, "normals[0]")
    with pytest.raises(ss.InvalidInputError) as info:
        ss.SailTensors.from_facets([[0.0, 0.0, 1.0]], [1.0], [[0.0, 2e7, 0.0]])
    assert names(info, "centroids[0]")


@pytest.mark.parametrize(
    "text",
    [
        "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
        "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n",  # collinear: a degenerate triangle
    ],
)
def test_bad_geometry_in_a_mesh_file_names_the_file(tmp_path, text):
    path = tmp_path / "bad.obj"
    path.write_text(text)
    with pytest.raises(ss.MeshFileError) as info:
        ss.SailTensors.from_obj(str(path))
    assert str(path) in str(info.value)
    assert "vertices[0]" in str(info.value) or "triangles[0]" in str(info.value)


def test_model_validity_errors_name_the_arguments():
    sail = ss.Sail(ss.SailTensors.quadrant(100.0, 0.04), ss.Optics.ideal())
    with pytest.raises(ss.ModelValidityError) as info:
        sail.angle_partials(math.radians(100.0), 0.0, ss.AU_M)
    assert "`alpha`" in str(info.value) and "`delta`" in str(info.value)
    t = ss.SailTensors.four_quadrant(100.0, 0.2)
    with pytest.raises(ss.ModelValidityError) as info:
        ss.aero_force_moment(t, [7.5e3, 0.0, 0.0], 1e-12)  # edge-on flow meets both sides
    assert "`velocity`" in str(info.value)


def test_from_parts_names_the_bad_pair():
    t = ss.SailTensors.flat_plate(1.0)
    with pytest.raises(ss.InvalidInputError) as info:
        ss.Sail.from_parts([(t, ss.Optics.ideal()), (t,)])
    assert names(info, "parts[1]")
    with pytest.raises(TypeError, match=r"parts\[0\]"):
        ss.Sail.from_parts([(ss.Optics.ideal(), t)])


def test_orbit_functions_use_the_python_names():
    with pytest.raises(ss.InvalidInputError) as info:
        ss.keplerian_from_state(R, V, mu=0.0)
    assert names(info, "mu")
    with pytest.raises(ss.InvalidInputError) as info:
        ss.equinoctial_from_state(R, V, mu=-1.0)
    assert names(info, "mu")
    escape = math.sqrt(2 * 3.986004418e14 / R[0])
    with pytest.raises(ss.InvalidInputError) as info:  # a parabola: no Keplerian elements
        ss.keplerian_from_state(R, [0.0, escape, 0.0])
    assert names(info, "r, v")
    with pytest.raises(ss.InvalidInputError) as info:  # a hyperbola: no bound-orbit rates
        ss.keplerian_rates(R, [0.0, 2 * escape, 0.0], [0.0, 1e-4, 0.0])
    assert names(info, "r, v")


@pytest.mark.parametrize("rates", [ss.keplerian_rates, ss.equinoctial_rates])
def test_accelerations_are_bounded(rates):
    with pytest.raises(ss.InvalidInputError) as info:
        rates(R, V, [1e308, 1e308, 1e308])
    assert names(info, "acceleration")
    out = rates(R, V, [1e4 / math.sqrt(3)] * 3)
    assert all(x is None or math.isfinite(x) for x in out.values())


def test_states_are_bounded():
    with pytest.raises(ss.InvalidInputError) as info:
        ss.keplerian_from_state([1e15, 0.0, 0.0], V)
    assert names(info, "r")
    with pytest.raises(ss.InvalidInputError) as info:
        ss.tnh_frame(R, [0.0, 2e6, 0.0])
    assert names(info, "v")


def test_rotation_rate_of_the_atmosphere_is_bounded():
    with pytest.raises(ss.InvalidInputError) as info:
        ss.relative_velocity(R, V, omega=1e300)
    assert names(info, "omega")
    assert np.isfinite(ss.relative_velocity(R, V, omega=-1.0)).all()


def test_j2_body_parameters_are_bounded():
    for kwargs, name in [
        (dict(mu=1e300), "mu"),
        (dict(radius_m=1e-300), "radius_m"),
        (dict(j2=1e300), "j2"),
    ]:
        with pytest.raises(ss.InvalidInputError) as info:
            ss.j2_acceleration(R, **kwargs)
        assert names(info, name), kwargs
    with pytest.raises(ss.InvalidInputError) as info:
        ss.j2_acceleration([1e15, 0.0, 0.0])
    assert names(info, "r")


def test_planar_attitude_needs_an_orthonormal_triad():
    with pytest.raises(ss.InvalidInputError) as info:
        ss.planar_attitude([math.nan, 0, 0], [0, 1.0, 0], [0, 0, 1.0], 0.0)
    assert names(info, "r_hat, theta_hat, h_hat")
    with pytest.raises(ss.InvalidInputError):  # left-handed
        ss.planar_attitude([1.0, 0, 0], [0, 1.0, 0], [0, 0, -1.0], 0.0)
    q = ss.planar_attitude([1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0], 0.3)
    assert np.allclose(q.T @ q, np.eye(3), atol=1e-15)


def test_a_parabolic_initial_state_is_refused():
    sail = ss.Sail(ss.SailTensors.flat_plate(0.001), ss.Optics.ideal())
    mu, r = 6.6356220009e19, 448793612099.0
    with pytest.raises(ss.InvalidInputError) as info:
        ss.heliocentric_run(
            sail, mass_kg=20.0, days=0.05, law="max_energy", mu_m3_s2=mu,
            r0_m=[r, 0.0, 0.0], v0_m_s=[0.0, math.sqrt(2 * mu / r), 0.0],
        )
    assert names(info, "v0_m_s")


def test_parametric_node_counts_are_checked_integers():
    def dish(u, v):
        return np.stack([u, v, (u * u + v * v) / 40.0], axis=1)

    with pytest.raises(TypeError, match="nodes_u"):
        ss.parametric_tensors(dish, (-1.0, 1.0), (-1.0, 1.0), nodes_u=float("inf"))
    for bad, name in [(dict(nodes_u=10**6), "nodes_u"), (dict(nodes_v=0), "nodes_v"),
                      (dict(nodes_u=4096, nodes_v=4096), "nodes_u, nodes_v")]:
        with pytest.raises(ss.InvalidInputError) as info:
            ss.parametric_tensors(dish, (-1.0, 1.0), (-1.0, 1.0), **bad)
        assert names(info, name), bad
    small = ss.parametric_tensors(dish, (-1.0, 1.0), (-1.0, 1.0), nodes_u=np.int64(4), nodes_v=4)
    assert small.area_m2 == pytest.approx(4.0, rel=1e-3)
    with pytest.raises(ss.InvalidInputError) as info:  # a surface 1e9 m across
        ss.parametric_tensors(lambda u, v: dish(u, v) * 1e9, (-1.0, 1.0), (-1.0, 1.0))
    assert names(info, "point")
