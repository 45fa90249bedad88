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


# ---------------------------------------------------------------------------------------------
# The domain table of the stubs' docstring, probed row by row on both sides of each bound
# ---------------------------------------------------------------------------------------------

STUB = __import__("pathlib").Path(ss.__file__).with_name("_native.pyi")


def table_rows():
    import ast

    doc = ast.get_docstring(ast.parse(STUB.read_text()), clean=True)
    rows = [line for line in doc.splitlines() if line.startswith("| ") and not line.startswith("| argument")]
    return [row.split(" | ")[0].lstrip("| ").strip() for row in rows]


def _plate(**kw):
    args = dict(a0=2e-4, area_to_mass=25.8)
    args.update(kw)
    return ss.FlatPlate(**args)


def _quadrature(n):
    return ss.SailTensors.circular_billowed_quadrature(10.0, 0.2, nodes_r=n, nodes_theta=8)


def _helio(**kw):
    sail = ss.Sail(ss.SailTensors.flat_plate(100.0), ss.Optics.ideal())
    args = dict(mass_kg=50.0, days=0.5, law="fixed", alpha=0.3)
    args.update(kw)
    return ss.heliocentric_run(sail, **args)


def _msis(**kw):
    args = dict(day_of_year=172, seconds_ut=29000.0, altitude_m=400e3, latitude_rad=0.1,
                longitude_rad=0.2, f107_average=150.0, f107_previous_day=150.0, ap=4.0)
    args.update(kw)
    return ss.Nrlmsise00().density(**args)


QUAD = ss.SailTensors.quadrant(10.0, 0.05)
ESC = math.sqrt(2 * ss.MU_SUN_M3_S2 / ss.AU_M)

#: row key -> [(name the error must give, call outside the domain, call just inside)]
PROBES = {
    "``area_m2``, facet ``areas`` (their sum)": [
        ("area_m2", lambda: ss.SailTensors.flat_plate(1.1e14), lambda: ss.SailTensors.flat_plate(1e14)),
        ("areas", lambda: ss.SailTensors.from_facets([[0, 0, 1.0]] * 2, [0.4e-13] * 2, [[0, 0, 0.0]] * 2),
         lambda: ss.SailTensors.from_facets([[0, 0, 1.0]] * 2, [0.5e-13] * 2, [[0, 0, 0.0]] * 2)),
    ],
    "sail lengths (``side``, ``radius``, ``width_m``, ``height_m``)": [
        ("side", lambda: ss.SailTensors.quadrant(0.9e-6, 0.01), lambda: ss.SailTensors.quadrant(1e-6, 0.01)),
        ("radius", lambda: ss.SailTensors.circular_billowed(1.1e7, 0.1), lambda: ss.SailTensors.circular_billowed(1e7, 0.1)),
    ],
    "body-frame points (``vertices``, ``centroids``, ``centre``, ``point``, ``offset``, ``reference_point``)": [
        ("point", lambda: QUAD.about([0, 0, 1.1e7]), lambda: QUAD.about([0, 0, 1e7])),
        ("centre", lambda: ss.SailTensors.flat_rectangle(1.0, 1.0, centre=[1.1e7, 0, 0]),
         lambda: ss.SailTensors.flat_rectangle(1.0, 1.0, centre=[9.9e6, 0, 0])),
    ],
    "tensors of ``SailTensors.from_arrays`` and of pickled states": [
        ("j2", lambda: ss.SailTensors.from_arrays(QUAD.j1, -QUAD.j2, QUAD.j3, QUAD.k2, QUAD.k3, QUAD.l),
         lambda: ss.SailTensors.from_arrays(QUAD.j1, QUAD.j2, QUAD.j3, QUAD.k2, QUAD.k3, QUAD.l)),
    ],
    "``rho``, ``s``, ``b_front``, ``b_back``, ``eps_front``, ``eps_back``": [
        ("b_front", lambda: ss.Optics(0.9, 1.0, 1.01, 0.5, 0.05, 0.3), lambda: ss.Optics(0.9, 1.0, 1.0, 0.5, 0.05, 0.3)),
        ("eps_back", lambda: ss.Optics(0.9, 1.0, 0.8, 0.5, 0.05, -0.01), lambda: ss.Optics(0.9, 1.0, 0.8, 0.5, 0.05, 0.0)),
    ],
    "``p_1au_n_m2``": [
        ("p_1au_n_m2", lambda: ss.SolarPressure.point_source(1.01), lambda: ss.SolarPressure.point_source(1.0)),
    ],
    "``distance_m`` (from the Sun)": [
        ("distance_m", lambda: ss.Sail(QUAD, ss.Optics.ideal()).force([0, 0, -1.0], 1.1e14),
         lambda: ss.Sail(QUAD, ss.Optics.ideal()).force([0, 0, -1.0], 1e14)),
    ],
    "``mass_kg``": [
        ("mass_kg", lambda: _helio(mass_kg=0.9e-6), lambda: _helio(mass_kg=1e3)),
    ],
    "``mu``, ``mu_m3_s2``": [
        ("mu", lambda: ss.keplerian_from_state(R, V, mu=1.1e22), lambda: ss.keplerian_from_state(R, V, mu=1e22)),
        ("mu", lambda: ss.keplerian_from_state(R, V, mu=0.9e-6), lambda: ss.keplerian_from_state([1.0, 0, 0], [0, 1e-3, 0], mu=1e-6)),
        ("mu_m3_s2", lambda: _helio(mu_m3_s2=0.0), lambda: _helio(mu_m3_s2=1.327e20)),
    ],
    "orbit states ``r``, ``v``": [
        ("r", lambda: ss.keplerian_from_state([1.1e14, 0, 0], [0, 10.0, 0]),
         lambda: ss.keplerian_from_state([1e14, 0, 0], [0, 10.0, 0])),
        ("v", lambda: ss.rth_frame(R, [0, 1.01e6, 0]), lambda: ss.rth_frame(R, [0, 1e6, 0])),
        ("r, v", lambda: ss.keplerian_from_state(R, [0, 7.5e3, 0], mu=7.5e3**2 * R[0] / 2),
         lambda: ss.keplerian_from_state(R, [0, 7.5e3, 0], mu=7.5e3**2 * R[0] / 2 * 1.001)),
    ],
    "``r0_m``, ``v0_m_s`` (heliocentric start)": [
        ("r0_m", lambda: _helio(r0_m=[900.0, 0, 0], v0_m_s=[0, 1.0, 0]),
         lambda: _helio(r0_m=[ss.AU_M, 0, 0], v0_m_s=[0, 3e4, 0])),
        ("v0_m_s", lambda: _helio(r0_m=[ss.AU_M, 0, 0], v0_m_s=[0, ESC, 0]),
         lambda: _helio(r0_m=[ss.AU_M, 0, 0], v0_m_s=[0, 0.999 * ESC, 0])),
    ],
    "element sets (``e``; ``f``, ``g``; ``h``, ``k``)": [
        ("e", lambda: ss.state_from_keplerian(-1e7, 1.1e6, 0.1, 0, 0, 0.0), lambda: ss.state_from_keplerian(-1e7, 1e6, 0.1, 0, 0, 0.0)),
        ("h, k", lambda: ss.state_from_equinoctial(7e6, 0, 0, 0, 1.1e8, 0.3), lambda: ss.state_from_equinoctial(7e6, 0, 0, 0, 1e8, 0.3)),
        ("f, g", lambda: ss.state_from_equinoctial(7e18, 1.1e6, 0, 0, 0, 0.0), lambda: ss.state_from_equinoctial(7e18, 1e6, 0, 0, 0, 0.0)),
        ("a", lambda: ss.state_from_keplerian(7e20, 0.5, 0.1, 0, 0, 0.0), lambda: ss.state_from_keplerian(7e6, 0.5, 0.1, 0, 0, 0.0)),
    ],
    "``acceleration`` (Gauss' equations)": [
        ("acceleration", lambda: ss.keplerian_rates(R, V, [1.01e4, 0, 0]), lambda: ss.keplerian_rates(R, V, [1e4, 0, 0])),
    ],
    "``omega`` (atmosphere rotation)": [
        ("omega", lambda: ss.relative_velocity(R, V, omega=1.01), lambda: ss.relative_velocity(R, V, omega=1.0)),
    ],
    "flow ``speed``, \\|``velocity``\\|": [
        ("speed", lambda: _plate().aero_acceleration([1.0, 0, 0], 1e-12, 1.01e6),
         lambda: _plate().aero_acceleration([1.0, 0, 0], 1e-12, 1e6)),
    ],
    "``density``": [
        ("density", lambda: _plate().aero_acceleration([1.0, 0, 0], 1.01e3, 7e3),
         lambda: _plate().aero_acceleration([1.0, 0, 0], 1e3, 7e3)),
    ],
    "``a0`` (flat plate)": [
        ("a0", lambda: _plate(a0=1.01), lambda: _plate(a0=1.0)),
    ],
    "``area_to_mass``": [
        ("area_to_mass", lambda: _plate(area_to_mass=1.01e6), lambda: _plate(area_to_mass=1e6)),
    ],
    "``eta``; ``p_n_m2`` (``FlatPlate.area_to_mass_from_a0``)": [
        ("eta", lambda: ss.FlatPlate.area_to_mass_from_a0(2e-4, eta=0.9e-3), lambda: ss.FlatPlate.area_to_mass_from_a0(2e-4, eta=1e-3)),
        ("p_n_m2", lambda: ss.FlatPlate.area_to_mass_from_a0(2e-4, p_n_m2=1.01), lambda: ss.FlatPlate.area_to_mass_from_a0(2e-4, p_n_m2=1.0)),
        ("a0", lambda: ss.FlatPlate.area_to_mass_from_a0(1.7976931348623157e308, 0.1), lambda: ss.FlatPlate.area_to_mass_from_a0(1.0, 1e-3, 1e-9)),
    ],
    "``sigma_n``, ``sigma_t``, ``vb_over_v``": [
        ("sigma_t", lambda: _plate(sigma_t=1.01), lambda: _plate(sigma_t=1.0)),
    ],
    "``altitude_m``": [
        ("altitude_m", lambda: ss.ExponentialAtmosphere().density(-1.0), lambda: ss.ExponentialAtmosphere().density(0.0)),
        ("altitude_m", lambda: _msis(altitude_m=3.01e6), lambda: _msis(altitude_m=3e6)),
    ],
    "NRLMSISE-00 ``ap``; ``f107_average``, ``f107_previous_day``": [
        ("ap", lambda: _msis(ap=251.0), lambda: _msis(ap=250.0)),
        ("f107_average", lambda: _msis(f107_average=351.0, f107_previous_day=350.0),
         lambda: _msis(f107_average=350.0, f107_previous_day=350.0)),
        ("f107_previous_day", lambda: _msis(f107_previous_day=59.0, f107_average=60.0),
         lambda: _msis(f107_previous_day=60.0, f107_average=60.0)),
        ("f107_previous_day, f107_average", lambda: _msis(f107_previous_day=60.0, f107_average=261.0),
         lambda: _msis(f107_previous_day=60.0, f107_average=260.0)),
    ],
    "dates (``year``, ``month``, ``day``)": [
        ("day", lambda: ss.julian_date(2001, 2, 29.0), lambda: ss.julian_date(2000, 2, 29.0)),
        ("year", lambda: ss.julian_date(1582, 12, 1.0), lambda: ss.julian_date(1583, 1, 1.0)),
    ],
    "``period_s`` (paper's Sun)": [
        ("period_s", lambda: ss.paper_sun_direction(1e3, period_s=0.99), lambda: ss.paper_sun_direction(1e3, period_s=1.0)),
    ],
    "J2: ``radius_m``, ``j2``; ``r``": [
        ("j2", lambda: ss.j2_acceleration(R, j2=1.01), lambda: ss.j2_acceleration(R, j2=1.0)),
        ("r", lambda: ss.j2_acceleration([6.3e6, 0, 0]), lambda: ss.j2_acceleration([6.4e6, 0, 0])),
    ],
    "shadow: ``body_radius_m``, ``sun_radius_m``; ``r``": [
        ("body_radius_m", lambda: ss.shadow_cylindrical(R, [1.0, 0, 0], body_radius_m=900.0),
         lambda: ss.shadow_cylindrical(R, [1.0, 0, 0], body_radius_m=1e3)),
    ],
    "quadrature ``nodes_r``, ``nodes_theta``, ``nodes_u``, ``nodes_v``": [
        ("nodes_r", lambda: _quadrature(4097), lambda: _quadrature(4096)),
    ],
}


def test_every_row_of_the_domain_table_is_probed():
    # the step budget takes 10^6 steps to reach: the Rust suite runs it with a budget of 3
    # (domains.rs); here a run that finishes says so
    rows = [r for r in table_rows() if r not in ("mesh files", "heliocentric step budget")]
    assert sorted(rows) == sorted(PROBES)
    assert _helio().summary.stop == "completed"


def test_mesh_files_must_be_regular_files(tmp_path):
    with pytest.raises(ss.MeshFileError, match="not a regular file"):
        ss.SailTensors.from_stl(str(tmp_path))
    with pytest.raises(ss.MeshFileError, match="not a regular file"):
        ss.SailTensors.from_obj("/dev/zero")


@pytest.mark.parametrize("row", sorted(PROBES))
def test_domain_table_row(row):
    for name, outside, inside in PROBES[row]:
        with pytest.raises(ss.InvalidInputError) as info:
            outside()
        assert names(info, name), (row, str(info.value))
        got = inside()
        values = got.values() if hasattr(got, "values") else [got]
        for x in values:
            if x is not None and not isinstance(x, (ss.SailTensors, ss.Optics, ss.SolarPressure, ss.FlatPlate, ss.HeliocentricRun)):
                assert np.isfinite(np.asarray(x, dtype=float)).all(), (row, name)
