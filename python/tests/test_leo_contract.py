"""The LEO Python contract (paper 001 quantities), exactly as promised, plus batches and errors."""

import numpy as np
import pytest

import solarsail as ss

Q_700 = 0.5 * 3.614e-14 * (3.9860e14 / (6378.16e3 + 700e3)) * 25.7998  # ½ρv²A/m at 700 km


def test_contract_calls():
    plate = ss.FlatPlate(a0=2e-4, area_to_mass=25.79, sigma_n=0.8, sigma_t=0.8, vb_over_v=0.05)
    normal_tnh = ss.normal_from_angles(2.5, -0.6)
    sun_tnh = ss.normal_from_angles(np.pi / 4, np.pi / 6)
    a = plate.srp_acceleration(normal_tnh, sun_tnh)
    assert a.shape == (3,)
    c = normal_tnh @ sun_tnh
    np.testing.assert_allclose(a, -2e-4 * c * abs(c) * normal_tnh, rtol=1e-14, atol=0)
    rho = ss.ExponentialAtmosphere().density(700e3)
    assert rho == 3.614e-14
    v = np.sqrt(ss.MU_EARTH_PAPER / (ss.R_EARTH_PAPER_M + 700e3))
    b = plate.aero_acceleration(normal_tnh, rho, v)
    assert b.shape == (3,) and b[0] < 0  # drag
    n = ss.srp_only_optimum(sun_tnh, sign=+1)
    assert n.shape == (3,) and abs(np.linalg.norm(n) - 1) < 1e-14
    alpha_n, beta_n = ss.aero_only_optimum(sigma_n=0.8, sigma_t=0.8, vb_over_v=0.05)
    assert alpha_n == 0.0 and abs(np.degrees(beta_n) + 36.03) < 0.005
    nds = ss.no_drag_solution(sun_tnh, sign=+1)
    assert abs(nds[0]) < 1e-15 and nds @ sun_tnh >= 0


def test_700km_check_value():
    am = ss.FlatPlate.area_to_mass_from_a0(2e-4)
    assert abs(am - 25.7998) < 5e-5
    rho = ss.ExponentialAtmosphere().density(700e3)
    v2 = ss.MU_EARTH_PAPER / (ss.R_EARTH_PAPER_M + 700e3)
    assert abs(0.5 * rho * v2 * am * 1e3 - 2.6254e-2) < 0.5e-6


def test_batches():
    plate = ss.FlatPlate(a0=2e-4, area_to_mass=25.79)
    rng = np.random.default_rng(1)
    normals = rng.normal(size=(50, 3))
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    sun = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    a = plate.srp_acceleration(normals, sun)
    assert a.shape == (50, 3)
    for k in (0, 17, 49):
        np.testing.assert_array_equal(a[k], plate.srp_acceleration(normals[k], sun))
    rho = np.linspace(1e-14, 1e-12, 50)
    b = plate.aero_acceleration(normals, rho, 7500.0)
    assert b.shape == (50, 3)
    np.testing.assert_array_equal(b[3], plate.aero_acceleration(normals[3], rho[3], 7500.0))
    suns = rng.normal(size=(20, 3))
    assert ss.srp_only_optimum(suns).shape == (20, 3)
    assert ss.no_drag_solution(suns, sign=-1).shape == (20, 3)
    dens = ss.ExponentialAtmosphere().density(np.array([100e3, 400e3, 700e3]))
    assert dens.shape == (3,) and np.all(np.diff(dens) < 0)


def test_errors_name_the_argument():
    with pytest.raises(ss.InvalidInputError, match="sigma_n"):
        ss.FlatPlate(a0=2e-4, area_to_mass=25.79, sigma_n=1.5)
    with pytest.raises(ss.InvalidInputError, match="area_to_mass"):
        ss.FlatPlate(a0=2e-4, area_to_mass=0.0)
    plate = ss.FlatPlate(a0=2e-4, area_to_mass=25.79)
    with pytest.raises(ss.InvalidInputError, match="normal_tnh"):
        plate.srp_acceleration([0, 0, 0], [1, 0, 0])
    with pytest.raises(ss.InvalidInputError, match=r"normal_tnh\[1\]"):
        plate.srp_acceleration([[1, 0, 0], [np.nan, 0, 0]], [1, 0, 0])
    with pytest.raises(ss.InvalidInputError, match="sun_tnh"):
        plate.srp_acceleration([1, 0, 0], [0, 0, 0])
    with pytest.raises(ss.InvalidInputError, match="density"):
        plate.aero_acceleration([1, 0, 0], -1.0, 7500.0)
    with pytest.raises(ss.InvalidInputError, match="speed"):
        plate.aero_acceleration([1, 0, 0], 1e-12, np.inf)
    with pytest.raises(ss.InvalidInputError, match="sign"):
        ss.srp_only_optimum([1, 0, 0], sign=2)
    with pytest.raises(ss.InvalidInputError, match="vb_over_v"):
        ss.aero_only_optimum(sigma_n=1.0, sigma_t=1.0, vb_over_v=0.0)
    with pytest.raises(ss.InvalidInputError, match="altitude_m"):
        ss.ExponentialAtmosphere().density(np.nan)
    with pytest.raises(ss.InvalidInputError, match=r"altitude_m\[1\]"):
        ss.ExponentialAtmosphere().density([1e5, -1e6])
    with pytest.raises(ss.InvalidInputError, match="frame"):
        ss.keplerian_rates([7e6, 0, 0], [0, 7.5e3, 0], [0, 0, 1e-6], frame="xyz")
    assert issubclass(ss.InvalidInputError, ValueError)
