"""Mission files (Mission.from_toml, Mission.from_dict, load_mission) and the result writers
(MissionResult.to_csv, MissionResult.to_parquet)."""

from __future__ import annotations

import csv
import importlib.util
import re
import sys

import numpy as np
import pytest

import solarsail as ss

FULL = """\
schema_version = 1

[orbit]
altitude_m = 650e3

[sail]
a0 = 3e-4

[law]
name = "no_drag"
attitude = "held"
hold_s = 120

[environment]
shadow = "conical"
j2 = true
atmosphere = "nrlmsise00"
sun_longitude_deg = 30.0
f107 = 120.0
f107_average = 110.0
ap = 9.0

[run]
days = 0.5
mode = "full"
sample_days = 0.1
floor_altitude_m = 1e5
rtol = 1e-9
"""
FULL_KWARGS = dict(altitude_m=650e3, a0=3e-4, days=0.5, law="no_drag", attitude="held", hold_s=120.0, shadow="conical",
                   j2=True, atmosphere="nrlmsise00", sun_longitude_deg=30.0, f107=120.0, f107_average=110.0, ap=9.0,
                   floor_altitude_m=1e5, sample_days=0.1, rtol=1e-9)


def state(m):
    return m.__reduce__()[1][0]


def test_every_key_maps_to_its_argument(tmp_path):
    p = tmp_path / "m.toml"
    p.write_text(FULL)
    want = ss.Mission.leo_inclination(**FULL_KWARGS)
    for m in (ss.Mission.from_toml(p), ss.Mission.from_toml(str(p)), ss.load_mission(p)):
        assert state(m) == state(want)


def test_the_schema_has_every_argument_of_leo_inclination():
    import inspect

    from solarsail import _mission_file

    schema = _mission_file.schema()
    args = [argument for _, _, argument, _ in schema]
    assert sorted(args) == sorted(inspect.signature(ss.Mission.leo_inclination).parameters)
    assert {kind for *_, kind in schema} == {"number", "string", "boolean"}


def test_an_empty_document_is_the_default_mission(tmp_path):
    p = tmp_path / "empty.toml"
    p.write_text("")
    assert state(ss.Mission.from_toml(p)) == state(ss.Mission.leo_inclination())
    assert state(ss.Mission.from_dict({})) == state(ss.Mission.leo_inclination())


def test_from_dict_runs_like_leo_inclination():
    d = {"orbit": {"altitude_m": 700e3}, "law": {"name": "srp_only"}, "run": {"days": 0.2}}
    a = ss.Mission.from_dict(d).run()
    b = ss.Mission.leo_inclination(altitude_m=700e3, law="srp_only", days=0.2).run()
    assert a == b


@pytest.mark.parametrize(
    "doc, key",
    [
        ({"orbit": {"altitude": 7e5}}, "orbit.altitude"),
        ({"vehicle": {}}, "vehicle"),
        ({"orbit": {"altitude_m": "700 km"}}, "orbit.altitude_m"),
        ({"sail": {"a0": True}}, "sail.a0"),
        ({"environment": {"j2": 1}}, "environment.j2"),
        ({"law": {"name": 3}}, "law.name"),
        ({"orbit": 3}, "orbit"),
        ({"schema_version": 2}, "schema_version"),
        ({"run": {"days": 10**400}}, "run.days"),
        ({"run": {"days": -1.0}}, "run.days"),  # out of range: leo_inclination's error, renamed
        ({"orbit": {"altitude_m": -5.0}}, "orbit.altitude_m"),
        ({"law": {"name": "bogus"}}, "law.name"),
        ({"law": {"attitude": "held", "hold_s": 0.0}}, "law.hold_s"),
        ({"run": {"sample_days": float("nan")}}, "run.sample_days"),
        ({"run": {"rtol": 1.0}}, "run.rtol"),
        ({"environment": {"shadow": "umbra"}}, "environment.shadow"),
        (3, "d"),
    ],
)
def test_bad_documents_are_refused_naming_the_key(doc, key):
    with pytest.raises(ss.InvalidInputError, match=re.escape(f"`{key}`")):
        ss.Mission.from_dict(doc)


def test_bad_toml_files_are_refused(tmp_path):
    p = tmp_path / "bad.toml"
    p.write_text("[orbit\naltitude_m = = 1\n")
    with pytest.raises(ss.InvalidInputError, match="`path`.*TOML"):
        ss.Mission.from_toml(p)
    p.write_text("[orbit]\naltitude_m = 700e3\nperiod = 3\n")
    with pytest.raises(ss.InvalidInputError, match=re.escape("`orbit.period`")):
        ss.load_mission(p)
    with pytest.raises(FileNotFoundError):
        ss.Mission.from_toml(tmp_path / "missing.toml")
    with pytest.raises(ss.InvalidInputError, match="`path`"):
        ss.Mission.from_toml(3)


def test_files_are_read_without_tomllib_or_tomli(tmp_path, monkeypatch):
    # the document is parsed by sail-core, on every Python version
    p = tmp_path / "m.toml"
    p.write_text(FULL)
    monkeypatch.setitem(sys.modules, "tomllib", None)
    monkeypatch.setitem(sys.modules, "tomli", None)
    assert state(ss.Mission.from_toml(p)) == state(ss.Mission.leo_inclination(**FULL_KWARGS))


def test_a_syntax_error_names_the_file_line_and_column(tmp_path):
    p = tmp_path / "bad.toml"
    p.write_text("[run]\ndays = 3\n\n[orbit\n")
    with pytest.raises(ss.InvalidInputError) as e:
        ss.Mission.from_toml(p)
    msg = str(e.value)
    assert "line 4" in msg and str(p) in msg and "\n" not in msg


def test_integers_are_numbers_and_a_dict_needs_str_keys():
    a = ss.Mission.from_dict({"orbit": {"altitude_m": 650_000}, "run": {"days": 2}})
    assert state(a) == state(ss.Mission.leo_inclination(altitude_m=650e3, days=2.0))
    with pytest.raises(ss.InvalidInputError, match="`orbit`"):
        ss.Mission.from_dict({"orbit": {1: 2.0}})
    with pytest.raises(ss.InvalidInputError, match=re.escape("`run.days`")):
        ss.Mission.from_dict({"run": {"days": [1.0]}})


@pytest.fixture(scope="module")
def results():
    full = ss.Mission.leo_inclination(altitude_m=700e3, days=0.3, sample_days=0.05).run()
    averaged = ss.Mission.leo_inclination(altitude_m=700e3, days=3.0, law="no_drag", mode="averaged").run()
    return full, averaged


COLUMNS = ["t_s", "a_m", "e", "i_rad", "raan_rad", "argp_rad", "perigee_altitude_m"]
FULL_ONLY = ["a_t_m_s2", "a_n_m_s2", "a_h_m_s2", "normal_alpha_rad", "normal_beta_rad", "region"]


def test_csv_has_units_in_the_header_and_round_trips(tmp_path, results):
    full, averaged = results
    p = tmp_path / "full.csv"
    full.to_csv(p)
    with open(p) as f:
        header = next(csv.reader(f))
    assert header == COLUMNS + FULL_ONLY
    data = np.loadtxt(p, delimiter=",", skiprows=1, usecols=range(12))
    for k, field in enumerate(["t", "a", "e", "i", "raan", "argp", "perigee_altitude", "normal_alpha", "normal_beta"]):
        assert data[:, k if k < 7 else k + 3].tobytes() == getattr(full, field).tobytes(), field
    assert np.ascontiguousarray(data[:, 7:10]).tobytes() == np.ascontiguousarray(full.acceleration_tnh).tobytes()
    regions = np.loadtxt(p, delimiter=",", skiprows=1, usecols=[12], dtype=str)
    assert list(regions) == list(full.region) and set(regions) <= {"no_drag", "full", "srp_dominated", "fallback"}
    q = tmp_path / "averaged.csv"
    averaged.to_csv(str(q))
    with open(q) as f:
        assert next(csv.reader(f)) == COLUMNS  # no acceleration in the averaged mode
    assert np.loadtxt(q, delimiter=",", skiprows=1).shape == (len(averaged.t), 7)


@pytest.mark.parametrize("bad", [None, 3, "", b"x.csv"])
def test_result_writers_refuse_bad_paths(results, bad):
    for write in (results[0].to_csv, results[0].to_parquet):
        with pytest.raises(ss.InvalidInputError, match="`path`"):
            write(bad)


HAVE_PYARROW = importlib.util.find_spec("pyarrow") is not None


def test_parquet_round_trips_or_says_it_needs_pyarrow(tmp_path, results):
    full, _ = results
    p = tmp_path / "full.parquet"
    if not HAVE_PYARROW:  # the error path, not a skip
        with pytest.raises(ImportError, match="pyarrow"):
            full.to_parquet(p)
        return
    import pyarrow.parquet as pq

    full.to_parquet(p)
    table = pq.read_table(p)
    assert table.column_names == COLUMNS + FULL_ONLY
    assert table.column("region").to_pylist() == list(full.region)
    assert table.column("a_m").to_numpy().tobytes() == full.a.tobytes()
    assert table.column("a_h_m_s2").to_numpy().tobytes() == np.ascontiguousarray(full.acceleration_tnh[:, 2]).tobytes()
    assert table.schema.metadata[b"summary.end"] == b"completed"


def test_parquet_without_pyarrow_says_what_to_install(tmp_path, results, monkeypatch):
    monkeypatch.setitem(sys.modules, "pyarrow", None)
    monkeypatch.setitem(sys.modules, "pyarrow.parquet", None)
    with pytest.raises(ImportError, match="pip install pyarrow"):
        results[0].to_parquet(tmp_path / "x.parquet")
