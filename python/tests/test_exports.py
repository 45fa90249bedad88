"""The top-level names: one list drives both the imports and ``__all__``, and no name that the
package exported before the list was derived from the native module goes missing."""

import importlib

import solarsail
import solarsail._native as native

# The package's ``__all__`` as it was written out by hand (60 names); each must stay.
PINNED = [
    "AU_M", "MU_SUN_M3_S2", "P_1AU_N_M2", "R_SUN_M", "CentresOfPressure", "HeliocentricRun",
    "InvalidInputError", "MeshFileError", "ModelValidityError", "NumericalError", "Optics",
    "Sail", "SailTensors", "SolarPressure", "__version__", "energy_law_cubic", "heliocentric_run",
    "max_dot_attitude", "max_energy_alpha", "max_force_attitude", "max_force_stationary_points",
    "optics_dependences", "optics_rank", "planar_attitude", "parametric_tensors", "sun_direction",
    "ETA_PAPER", "J2_EARTH", "MU_EARTH", "MU_EARTH_PAPER", "OBLIQUITY_PAPER_RAD",
    "OMEGA_EARTH_RAD_S", "R_EARTH_M", "R_EARTH_PAPER_M", "TROPICAL_YEAR_S",
    "ExponentialAtmosphere", "FlatPlate", "Nrlmsise00", "aero_force_moment", "aero_only_optimum",
    "angles_from_normal", "equinoctial_from_state", "equinoctial_rates", "j2_acceleration",
    "julian_date", "keplerian_from_state", "keplerian_rates", "low_precision_sun",
    "no_drag_solution", "normal_from_angles", "paper_sun_direction", "relative_velocity",
    "rth_frame", "shadow_conical", "shadow_cylindrical", "srp_only_optimum",
    "state_from_equinoctial", "state_from_keplerian", "sun_tnh", "tnh_frame",
]

RESULT_CLASSES = [
    "MaxDotAttitude", "StationaryPoint", "OpticsDependences", "TensorPartials", "RunSummary",
    "KeplerianElements", "EquinoctialElements", "KeplerianRates", "EquinoctialRates",
    "Nrlmsise00Output",
]


def test_pinned_names_are_importable_and_exported():
    assert len(PINNED) == len(set(PINNED)) == 60
    for name in PINNED:
        mod = importlib.import_module("solarsail")
        assert getattr(mod, name) is not None, name
        assert name in solarsail.__all__, name


def test_new_names_are_exported():
    for name in ["SolarsailError", *RESULT_CLASSES]:
        assert hasattr(solarsail, name) and name in solarsail.__all__, name


def test_all_has_no_duplicates_and_only_real_names():
    assert len(solarsail.__all__) == len(set(solarsail.__all__))
    for name in solarsail.__all__:
        assert hasattr(solarsail, name), name


def test_star_import_gives_every_exported_name():
    ns: dict = {}
    exec("from solarsail import *", ns)
    assert set(solarsail.__all__) <= set(ns)
    assert ns["Sail"] is solarsail.Sail and ns["__version__"] == native.__version__


def test_native_all_is_every_registered_name():
    # pyo3 appends each class, function and constant the binding adds to `_native.__all__`;
    # the package re-exports all of them.
    public = {n for n in dir(native) if not n.startswith("_")} | {"__version__"}
    assert set(native.__all__) == public
    assert set(native.__all__) <= set(solarsail.__all__)
    for name in native.__all__:
        assert getattr(solarsail, name) is getattr(native, name), name
