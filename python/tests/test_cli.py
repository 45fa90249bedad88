"""The `solarsail` command (python -m solarsail): each subcommand's success path, and the
user's mistakes: a non-zero exit, one line on stderr, no traceback."""

from __future__ import annotations

import json
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import solarsail as ss

ROOT = pathlib.Path(__file__).resolve().parents[2]

# a billowed square, 2 m side, the dish opening towards +z (counter-clockwise seen from +z)
OBJ = """\
v -1 -1 0
v 1 -1 0
v 1 1 0
v -1 1 0
v 0 0 -0.1
f 1 2 5
f 2 3 5
f 3 4 5
f 4 1 5
"""


def run(*args, cwd=None, env=None):
    e = dict(os.environ, MPLBACKEND="Agg")
    e.update(env or {})
    return subprocess.run([sys.executable, "-m", "solarsail", *map(str, args)], capture_output=True, text=True, cwd=cwd,
                          env=e, timeout=300)


def assert_user_error(res, *fragments):
    assert res.returncode != 0, res.stdout
    assert "Traceback" not in res.stderr, res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1, res.stderr
    assert lines[0].startswith("solarsail: error: "), lines[0]
    for f in fragments:
        assert f in lines[0], lines[0]


@pytest.fixture(scope="module")
def sail_json(tmp_path_factory):
    d = tmp_path_factory.mktemp("cli")
    (d / "dish.obj").write_text(OBJ)
    res = run("tensors", d / "dish.obj", "-o", d / "dish.json", "--check")
    assert res.returncode == 0, res.stderr
    return d, res.stdout


def test_help_of_every_subcommand():
    res = run("--help")
    assert res.returncode == 0 and "tensors" in res.stdout and "reproduce" in res.stdout
    for cmd in ["tensors", "force", "steer", "mission", "reproduce"]:
        res = run(cmd, "--help")
        assert res.returncode == 0 and res.stdout.startswith(f"usage: solarsail {cmd}"), (cmd, res.stderr)


def test_console_script_is_installed():
    script = pathlib.Path(sys.executable).with_name("solarsail")
    assert script.exists(), "pyproject.toml [project.scripts] solarsail = solarsail.cli:main"
    res = subprocess.run([str(script), "--version"], capture_output=True, text=True)
    assert res.returncode == 0 and res.stdout.strip() == f"solarsail {ss.__version__}"


def test_no_command_and_unknown_command_are_one_line_errors():
    assert_user_error(run(), "a command is needed")
    assert_user_error(run("fly"), "invalid choice")


def test_tensors_saves_what_the_mesh_reader_gives(sail_json):
    d, out = sail_json
    want = ss.SailTensors.from_obj(d / "dish.obj")
    got = ss.SailTensors.load(d / "dish.json")
    for name in ["j1", "j2", "j3", "k2", "k3", "l"]:
        assert np.array_equal(getattr(got, name), getattr(want, name)), name
    assert got.has_facets
    assert f"area: {want.area_m2:.9e} m^2" in out
    assert "validity: every facet lit (the tensor model exact) for sun angle alpha <= " in out
    edge = float(out.split("alpha <= ")[1].split()[0])
    # the steepest facet is tilted by atan(0.1 / 1) = 5.71 deg: lit up to 90 - 5.71 deg
    assert abs(edge - (90.0 - np.degrees(np.arctan(0.1)))) <= 0.25


def test_tensors_about_a_point(sail_json, tmp_path):
    d, _ = sail_json
    res = run("tensors", d / "dish.obj", "--about", "0,0,1", "-o", tmp_path / "about.json")
    assert res.returncode == 0, res.stderr
    got = ss.SailTensors.load(tmp_path / "about.json")
    want = ss.SailTensors.from_obj(d / "dish.obj").about([0.0, 0.0, 1.0])
    assert np.array_equal(got.k2, want.k2) and np.array_equal(got.reference_point, [0.0, 0.0, 1.0])


def test_tensors_user_errors(sail_json, tmp_path):
    d, _ = sail_json
    assert_user_error(run("tensors", tmp_path / "missing.obj"), "missing.obj")
    assert_user_error(run("tensors", d / "dish.json"), ".obj or .stl")
    assert_user_error(run("tensors", d / "dish.obj", "--about", "1,2"), "x,y,z")
    (tmp_path / "broken.stl").write_text("solid x\nfacet normal 0 0 1\n")
    assert_user_error(run("tensors", tmp_path / "broken.stl"), "broken.stl")


def test_force_prints_the_library_values(sail_json):
    d, _ = sail_json
    res = run("force", d / "dish.json", "--alpha", 20, "--delta", 10, "--distance", 1.5, "--jacobians")
    assert res.returncode == 0, res.stderr
    t = ss.SailTensors.load(d / "dish.json")
    sail = ss.Sail(t, ss.Optics(0.9, 1.0, 0.8, 0.5, 0.05, 0.3))
    r = ss.sun_direction(np.radians(20.0), np.radians(10.0))
    f = sail.force(r, 1.5 * ss.AU_M)
    line = next(x for x in res.stdout.splitlines() if x.startswith("force: "))
    printed = [float(v) for v in line.split("[")[1].split("]")[0].split(",")]
    assert np.allclose(printed, f, rtol=1e-9, atol=0)
    assert "dF/dr_hat [N]:" in res.stdout and "dF/doptics [N]:" in res.stdout


def test_force_user_errors(sail_json, tmp_path):
    d, _ = sail_json
    assert_user_error(run("force", tmp_path / "missing.json", "--alpha", 0), "missing.json")
    assert_user_error(run("force", d / "dish.obj", "--alpha", 0), "SailTensors.save")
    assert_user_error(run("force", d / "dish.json", "--alpha", 0, "--rho", 2), "`rho`")
    assert_user_error(run("force", d / "dish.json"), "--alpha")
    assert_user_error(run("force", d / "dish.json", "--alpha", "ten"), "--alpha")
    assert_user_error(run("force", d / "dish.json", "--alpha", 0, "--distance", -1), "distance_m")
    # lit from behind: refused by the validity check (the facet sum is an option)
    assert_user_error(run("force", d / "dish.json", "--alpha", 89), "ModelValidityError")
    assert run("force", d / "dish.json", "--alpha", 89, "--validity", "facet_sum").returncode == 0


def test_steer_matches_optimal_attitude():
    res = run("steer", "--altitude-km", 700, "--a0", 2e-4, "--sun-alpha-deg", 200, "--sun-beta-deg", -17)
    assert res.returncode == 0, res.stderr
    assert "status: optimal  branch: srp_dominated" in res.stdout
    line = next(x for x in res.stdout.splitlines() if x.startswith("a_tnh: "))
    a_h = float(line.split("[")[1].split("]")[0].split(",")[2])
    assert f"{a_h * 1e3:.5f}" == "0.10279"  # the README's example


def test_steer_user_errors():
    assert_user_error(run("steer", "--altitude-km", -5, "--a0", 2e-4, "--sun-alpha-deg", 0, "--sun-beta-deg", 0), "--altitude-km")
    assert_user_error(run("steer", "--altitude-km", 700, "--a0", -1, "--sun-alpha-deg", 0, "--sun-beta-deg", 0), "`a0`")
    assert_user_error(run("steer", "--altitude-km", 700), "required")
    assert_user_error(run("steer", "--altitude-km", 700, "--a0", 2e-4, "--sun-alpha-deg", 0, "--sun-beta-deg", 0,
                          "--cos-theta", 3), "cos_theta")


MISSION = """\
[orbit]
altitude_m = 700e3
[law]
name = "srp_only"
[run]
days = 0.3
sample_days = 0.05
"""


def test_mission_writes_csv_parquet_plot_and_prints_the_summary(tmp_path):
    (tmp_path / "short.toml").write_text(MISSION)
    res = run("mission", tmp_path / "short.toml", "--out", tmp_path / "o")
    assert res.returncode == 0, res.stderr
    out = tmp_path / "o"
    want = ss.Mission.from_toml(tmp_path / "short.toml").run()
    data = np.loadtxt(out / "short.csv", delimiter=",", skiprows=1, usecols=range(7))
    assert data[:, 1].tobytes() == want.a.tobytes()
    assert (out / "short.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    try:
        import pyarrow  # noqa: F401

        assert (out / "short.parquet").exists()
    except ImportError:
        assert "parquet: skipped (pyarrow not installed)" in res.stdout
    assert f"  delta_i_rad = {want.summary['delta_i_rad']}" in res.stdout
    assert "  end = completed" in res.stdout
    assert "day 0.3 / 0.3" in res.stderr  # the progress line


def test_mission_user_errors(tmp_path):
    assert_user_error(run("mission", tmp_path / "missing.toml"), "missing.toml")
    (tmp_path / "bad.toml").write_text("[orbit]\naltitude = 700e3\n")
    assert_user_error(run("mission", tmp_path / "bad.toml"), "`orbit.altitude`")
    (tmp_path / "range.toml").write_text("[run]\ndays = -1\n")
    assert_user_error(run("mission", tmp_path / "range.toml"), "`run.days`")
    (tmp_path / "garbage.toml").write_text("[orbit\n")
    assert_user_error(run("mission", tmp_path / "garbage.toml"), "TOML")


def test_reproduce_lists_the_examples_of_the_checkout():
    res = run("reproduce", "--list", cwd=ROOT)
    assert res.returncode == 0, res.stderr
    names = [line.split()[0] for line in res.stdout.splitlines()[1:]]
    assert {"four_quadrant", "heliocentric_study"} <= set(names)
    assert str(ROOT / "examples") in res.stdout.splitlines()[0]


def test_reproduce_runs_one_and_writes_the_report(tmp_path):
    res = run("reproduce", "--only", "four_quadrant", "--out", tmp_path, cwd=ROOT / "crates")  # found in a parent
    assert res.returncode == 0, res.stderr
    assert (tmp_path / "four_quadrant.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    report = (tmp_path / "REPORT.md").read_text()
    assert "![four_quadrant](four_quadrant.png)" in report
    assert "| `four_quadrant` | ok |" in report
    assert "R_K2  = [  0.       0.     -88.5367]" in report  # the script's output, in the report


def test_reproduce_quick_passes_each_script_its_short_form(tmp_path):
    res = run("reproduce", "--quick", "--only", "attitude_fig8,leo_mission,four_quadrant", "--out", tmp_path, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    report = (tmp_path / "REPORT.md").read_text()
    assert "attitude_fig8.py --out attitude_fig8.png --quick`" in report  # a script with --quick
    assert "leo_mission.py --out leo_mission.png --days 10`" in report  # a mission script: --days
    assert "four_quadrant.py --out four_quadrant.png`" in report  # neither: as it is
    assert report.count("not the paper's setting") == 2
    for name in ("attitude_fig8", "leo_mission", "four_quadrant"):
        assert (tmp_path / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_reproduce_reports_a_failing_script(tmp_path):
    ex = tmp_path / "examples"
    ex.mkdir()
    (ex / "good.py").write_text('"""Writes a file."""\nimport sys, pathlib\nout = sys.argv[sys.argv.index("--out") + 1]\n'
                                'pathlib.Path(out).write_bytes(b"png")\nprint("made it")\n')
    (ex / "bad.py").write_text('"""Fails."""\n# takes --out\nraise SystemExit("broken on purpose")\n')
    (ex / "helper.py").write_text("X = 1\n")  # no --out: not a reproduction
    res = run("reproduce", "--out", tmp_path / "o", "--examples", ex)
    assert res.returncode == 1
    assert "1 of 2 reproductions failed: bad" in res.stderr and "Traceback" not in res.stderr
    report = (tmp_path / "o" / "REPORT.md").read_text()
    assert "| `good` | ok |" in report and "| `bad` | failed (exit status 1) |" in report
    assert "broken on purpose" in report and "helper" not in report
    listed = run("reproduce", "--list", "--examples", ex)
    assert [x.split()[0] for x in listed.stdout.splitlines()[1:]] == ["bad", "good"]


def test_reproduce_user_errors(tmp_path):
    assert_user_error(run("reproduce", "--only", "nope", cwd=ROOT), "unknown reproduction 'nope'", "four_quadrant")
    assert_user_error(run("reproduce", "--list", cwd=tmp_path, env={"SOLARSAIL_EXAMPLES": ""}),
                      "no reproduction scripts found", "not in the wheel")
    assert_user_error(run("reproduce", "--examples", tmp_path / "none"), "--examples")


def test_the_tensor_file_is_the_pickle_state(sail_json):
    d, _ = sail_json
    doc = json.loads((d / "dish.json").read_text())
    assert doc["schema_version"] == 1 and doc["type"] == "sail_tensors"
