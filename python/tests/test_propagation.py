"""Heliocentric propagation from Python: the contract, the series against numpy, physics
checks (reduced gravity, the initial energy rate), the laws compared, errors, the GIL."""

import threading
import time

import numpy as np
import pytest

import solarsail as ss

DAY = 86400.0
MU = ss.MU_SUN_M3_S2


@pytest.fixture(scope="module")
def study_sail():
    opt = ss.Optics(rho=0.9, s=1.0, b_front=0.8, b_back=0.5, eps_front=0.05, eps_back=0.3)
    t = ss.SailTensors.four_quadrant(side=100.0, billow=0.04)
    return ss.Sail(t, opt, ss.SolarPressure.finite_disk())


@pytest.fixture(scope="module")
def runs(study_sail):
    return {
        law: ss.heliocentric_run(study_sail, mass_kg=80.0, days=365.25, law=law)
        for law in ("max_energy", "flat_sail")
    }


def osculating(r, v, mu):
    """Energy, a and e from states, independently of the library."""
    rn = np.linalg.norm(r, axis=1)
    energy = 0.5 * np.sum(v * v, axis=1) - mu / rn
    e_vec = ((np.sum(v * v, axis=1) - mu / rn)[:, None] * r - np.sum(r * v, axis=1)[:, None] * v) / mu
    return energy, -mu / (2 * energy), np.linalg.norm(e_vec, axis=1)


@pytest.mark.parametrize("law", ["max_energy", "flat_sail"])
def test_contract(runs, law):
    r = runs[law]
    s = r.summary
    for key in ("final_a_au", "final_e", "final_energy_km2_s2"):
        assert np.isfinite(s[key])
    n = len(r)
    assert n == 367  # one sample a day, days 0..365, and the end at 365.25
    assert r.t_s.shape == (n,) and r.r_m.shape == (n, 3) and r.v_m_s.shape == (n, 3)
    assert r.a_m.shape == (n,) and r.e.shape == (n,) and r.energy_j_kg.shape == (n,)
    assert r.t_s[0] == 0.0 and r.t_s[-1] == 365.25 * DAY
    np.testing.assert_allclose(np.diff(r.t_s[:-1]), DAY)
    # The summary is the last sample.
    assert s["final_a_au"] == pytest.approx(r.a_m[-1] / ss.AU_M, rel=1e-15)
    assert s["final_e"] == pytest.approx(r.e[-1], rel=1e-15)
    assert s["final_energy_km2_s2"] == pytest.approx(r.energy_j_kg[-1] / 1e6, rel=1e-15)
    assert s["final_t_s"] == r.t_s[-1]
    assert s["mass_kg"] == 80.0 and s["days"] == 365.25
    assert s["law"] == r.law
    assert repr(r).startswith("HeliocentricRun(law=")


@pytest.mark.parametrize("law", ["max_energy", "flat_sail"])
def test_series_match_numpy_from_the_states(runs, law):
    r = runs[law]
    energy, a, e = osculating(r.r_m, r.v_m_s, MU)
    np.testing.assert_allclose(r.energy_j_kg, energy, rtol=1e-12)
    np.testing.assert_allclose(r.a_m, a, rtol=1e-12)
    np.testing.assert_allclose(r.e, e, atol=1e-12)
    # Start: circular at 1 AU in the ecliptic.
    np.testing.assert_allclose(r.r_m[0], [ss.AU_M, 0.0, 0.0])
    np.testing.assert_allclose(r.v_m_s[0], [0.0, np.sqrt(MU / ss.AU_M), 0.0])
    # Planar laws stay in the ecliptic (to the round-off of the sail's out-of-plane force, which
    # vanishes by symmetry: ~1e-16 of the force, i.e. well under a metre in a year).
    assert np.all(np.abs(r.r_m[:, 2]) < 1.0) and np.all(np.abs(r.v_m_s[:, 2]) < 1e-6)


def test_energy_laws_raise_the_energy_and_differ_little(runs):
    for r in runs.values():
        assert np.all(np.diff(r.energy_j_kg) > 0)  # both are energy-raising at every instant
        assert r.summary["final_a_au"] > 1.0
    gain = runs["flat_sail"].energy_j_kg[-1] - runs["flat_sail"].energy_j_kg[0]
    diff = runs["max_energy"].energy_j_kg[-1] - runs["flat_sail"].energy_j_kg[-1]
    # The two laws differ little: within 0.1 % of the energy gained.
    assert abs(diff) < 1e-3 * gain


def test_max_energy_law_starts_faster(study_sail):
    # Locally optimal: at the common initial state its energy rate is the larger one.
    e = {
        law: ss.heliocentric_run(study_sail, mass_kg=80.0, days=0.25, law=law, sample_days=0.25).energy_j_kg
        for law in ("max_energy", "flat_sail")
    }
    assert e["max_energy"][-1] - e["max_energy"][0] > e["flat_sail"][-1] - e["flat_sail"][0]


def test_initial_energy_rate_is_the_sails_power(study_sail):
    # dε/dt = v·a_sail; at the start (circular, 1 AU) the flat-sail law points at tan α = 1/√2 and
    # v = v θ̂, so dε/dt = v F_θ / m with F_θ = cos α F_x − sin α F_z (eq 103's third row).
    alpha = np.arctan(np.sqrt(0.5))
    f = study_sail.force(ss.sun_direction(alpha), ss.AU_M)
    v0 = np.sqrt(MU / ss.AU_M)
    power = v0 * (np.cos(alpha) * f[0] - np.sin(alpha) * f[2]) / 80.0
    h = 0.01
    r = ss.heliocentric_run(study_sail, mass_kg=80.0, days=2 * h, law="flat_sail", sample_days=h, rtol=1e-12)
    e0, e1, e2 = r.energy_j_kg
    rate = (-3 * e0 + 4 * e1 - e2) / (2 * h * DAY)  # second-order one-sided difference
    # The difference's error is ~ (h DAY)² ε‴/3 ~ 1e-7 relative here; cancellation in ε
    # (~4e8 J/kg, changing by ~1e4 per step) costs ~1e-16·4e8/1e4 ~ 1e-8.
    assert rate == pytest.approx(power, rel=1e-5)


def test_sun_facing_ideal_sail_is_reduced_gravity():
    area, mass = 1.0e4, 100.0
    sail = ss.Sail(ss.SailTensors.flat_plate(area), ss.Optics.ideal())  # point-source pressure
    beta = 2 * ss.P_1AU_N_M2 * ss.AU_M**2 * area / (mass * MU)
    r = ss.heliocentric_run(sail, mass_kg=mass, days=400.0, law="fixed", alpha=0.0, sample_days=5.0)
    energy_eff, a_eff, e_eff = osculating(r.r_m, r.v_m_s, (1 - beta) * MU)
    # With μ_eff = (1 − β) μ the orbit is a fixed conic: e = β / (1 − β), a = AU / (1 − e).
    np.testing.assert_allclose(energy_eff, energy_eff[0], rtol=1e-9)
    np.testing.assert_allclose(e_eff, beta / (1 - beta), atol=1e-9)
    np.testing.assert_allclose(a_eff, ss.AU_M / (1 - beta / (1 - beta)), rtol=1e-9)
    # With the full μ the energy is not constant: it differs from the μ_eff one by −βμ/r, and r
    # swings between 1 AU and (1 + e)/(1 − e) AU.
    assert np.ptp(r.energy_j_kg) > 1e-2 * abs(r.energy_j_kg[0])


def test_any_initial_state_and_sampling():
    sail = ss.Sail(ss.SailTensors.flat_plate(1.0e4), ss.Optics.ideal())
    r0 = [0.7 * ss.AU_M, 0.0, 0.0]
    v0 = [0.0, np.sqrt(MU / (0.7 * ss.AU_M)), 0.0]
    r = ss.heliocentric_run(sail, mass_kg=1000.0, days=10.0, law="fixed", alpha=0.6, r0_m=r0, v0_m_s=v0, sample_days=3.0)
    np.testing.assert_allclose(r.t_s / DAY, [0, 3, 6, 9, 10])
    np.testing.assert_allclose(r.r_m[0], r0)
    assert r.summary["final_energy_km2_s2"] > r.summary["initial_energy_km2_s2"]


BAD = [
    (dict(mass_kg=0.0), "mass_kg"),
    (dict(mass_kg=-1.0), "mass_kg"),
    (dict(mass_kg=float("nan")), "mass_kg"),
    (dict(days=0.0), "days"),
    (dict(days=-1.0), "days"),
    (dict(days=float("nan")), "days"),
    (dict(days=float("inf")), "days"),
    (dict(law="bogus"), "law"),
    (dict(law="fixed"), "alpha"),
    (dict(law="fixed", alpha=float("nan")), "alpha"),
    (dict(alpha=0.3), "alpha"),
    (dict(rtol=0.0), "rtol"),
    (dict(rtol=float("nan")), "rtol"),
    (dict(mu_m3_s2=-1.0), "mu_m3_s2"),
    (dict(sample_days=0.0), "sample_days"),
    (dict(validity="sometimes"), "validity"),
    (dict(r0_m=[ss.AU_M, 0, 0]), "v0_m_s"),
    (dict(v0_m_s=[0, 3e4, 0]), "r0_m"),
    (dict(r0_m=[0, 0, 0], v0_m_s=[0, 3e4, 0]), "r0_m"),
    (dict(r0_m=[ss.AU_M, 0], v0_m_s=[0, 3e4, 0]), "r0_m"),
    (dict(r0_m=[ss.AU_M, 0, 0], v0_m_s=[0, np.nan, 0]), "v0_m_s"),
]


@pytest.mark.parametrize("kw,name", BAD)
def test_bad_arguments_are_named(study_sail, kw, name):
    args = dict(mass_kg=80.0, days=1.0, law="flat_sail")
    args.update(kw)
    with pytest.raises(ss.InvalidInputError, match=name):
        ss.heliocentric_run(study_sail, **args)


def test_keywords_are_required(study_sail):
    with pytest.raises(TypeError):
        ss.heliocentric_run(study_sail, 80.0, 1.0, "flat_sail")


def test_back_lit_attitude_is_a_model_validity_error(study_sail):
    with pytest.raises(ss.ModelValidityError):
        ss.heliocentric_run(study_sail, mass_kg=80.0, days=1.0, law="fixed", alpha=np.radians(100.0))


def test_run_releases_the_gil(study_sail):
    # The three-dimensional law is slow enough (~0.5 s a year) to watch the main thread run
    # alongside; with the GIL held it would not get a single iteration in.
    done = []
    worker = threading.Thread(
        target=lambda: done.append(ss.heliocentric_run(study_sail, mass_kg=80.0, days=365.25, law="max_energy_3d"))
    )
    worker.start()
    ticks = 0
    while worker.is_alive():
        time.sleep(0.001)
        ticks += 1
    worker.join()
    assert done and np.isfinite(done[0].summary["final_energy_km2_s2"])
    assert ticks >= 20
