"""NRLMSISE-00 against pymsis (the NRLMSISE-00 Fortran, version=0) on a grid of altitudes,
latitudes, longitudes and times, and the reference test case."""

import numpy as np
import pytest

import solarsail as ss


def test_reference_case_1():
    m = ss.Nrlmsise00()
    out = m.evaluate(172, 29000.0, 400e3, np.radians(60), np.radians(-70), 150.0, 150.0, 4.0, local_solar_time_h=16.0)
    # the reference C test output: RHO = 4.074714E-15 g/cm^3 (without anomalous O), T = 1241.416 K
    assert out["density_without_anomalous_oxygen"] * 1e-3 == pytest.approx(4.074714e-15, rel=1e-6)
    assert out["temperature"] == pytest.approx(1241.416, rel=1e-6)
    assert out["number_densities"].shape == (8,)
    with pytest.raises(ss.InvalidInputError, match="altitude_m"):
        m.density(172, 0.0, -5.0, 0.0, 0.0, 150.0, 150.0, 4.0)
    with pytest.raises(ss.InvalidInputError, match="ap"):
        m.density(172, 0.0, 4e5, 0.0, 0.0, 150.0, 150.0, [4.0, 4.0])


def test_against_pymsis_on_a_grid():
    import pymsis  # installed by scripts/env.sh: the cross-check must run, not skip
    m = ss.Nrlmsise00()
    alts_km = np.array([90.0, 150.0, 250.0, 400.0, 550.0, 700.0, 900.0])
    lats = np.array([-75.0, -30.0, 0.0, 45.0, 80.0])
    lons = np.array([-170.0, -60.0, 0.0, 95.0])
    rows = []
    for doy, sec, f107a, f107, ap in [(15, 3600.0, 90.0, 85.0, 5.0), (172, 43200.0, 150.0, 150.0, 4.0), (300, 80000.0, 220.0, 240.0, 40.0)]:
        date = np.datetime64("2003-01-01T00:00:00") + np.timedelta64(doy - 1, "D") + np.timedelta64(int(sec), "s")
        A, La, Lo = np.meshgrid(alts_km, lats, lons, indexing="ij")
        A, La, Lo = A.ravel(), La.ravel(), Lo.ravel()
        ref = pymsis.calculate(
            np.full(A.size, date), Lo, La, A,
            f107s=np.full(A.size, f107), f107as=np.full(A.size, f107a),
            aps=np.full((A.size, 7), ap), version=0,
        )
        ours = m.evaluate(doy, sec, A * 1e3, np.radians(La), np.radians(Lo), f107a, f107, ap)
        rows.append((ours, ref))
    # pymsis runs the original single-precision (REAL*4) Fortran and returns float32: over this
    # grid it differs from the double-precision model by up to 1.8e-5 relative in density and
    # temperature and 6.6e-5 in the N2 number density at 900 km, where it is e^-35 of its
    # base value (measured), the accumulated float32 rounding; 5e-5 and 2e-4 allow for it while
    # a formula error (leaving out anomalous oxygen alone is 5-45 %) would fail.
    for ours, ref in rows:
        # pymsis's mass density for version 0 is the drag density (with anomalous oxygen)
        np.testing.assert_allclose(ours["density"], ref[:, 0], rtol=5e-5)
        np.testing.assert_allclose(ours["temperature"], ref[:, 10], rtol=5e-5)
        # N2 and O number densities
        np.testing.assert_allclose(ours["number_densities"][:, 2], ref[:, 1], rtol=2e-4)
        np.testing.assert_allclose(ours["number_densities"][:, 1], ref[:, 3], rtol=2e-4)
        # and not the density without anomalous oxygen, which differs by percent at 900 km
        assert np.max(np.abs(ours["density_without_anomalous_oxygen"] / ref[:, 0] - 1)) > 1e-3
