"""Locally optimal attitudes through the wheel (paper 000 section IV)."""

import numpy as np
import pytest

import solarsail as ss


def test_max_force_attitude_single_quadrant_eq_110():
    sail = ss.Sail(ss.SailTensors.quadrant(side=100.0, billow=0.04), ss.Optics.ideal())
    alpha, delta = ss.max_force_attitude(sail, planar=True)
    assert np.degrees(alpha) == pytest.approx(6.0856, abs=5e-4)
    assert delta == pytest.approx(np.pi)
    pts = ss.max_force_stationary_points(sail)
    assert any(p["kind"] == "maximum" and abs(np.degrees(p["alpha"]) - 6.0856) < 5e-4 for p in pts)
    pts3 = ss.max_force_stationary_points(sail, planar=False)
    assert any(p["kind"] == "maximum" and abs(np.degrees(p["alpha"]) - 6.0856) < 5e-4 for p in pts3)
    a3, d3 = ss.max_force_attitude(sail, planar=False)
    f = lambda a, d: np.linalg.norm(sail.force(ss.sun_direction(a, d), ss.AU_M))
    assert f(a3, d3) >= f(alpha, delta) * (1 - 1e-12)


def test_four_quadrant_faces_the_sun(optics):
    sail = ss.Sail(ss.SailTensors.four_quadrant(side=100.0, billow=0.04), optics)
    alpha, _ = ss.max_force_attitude(sail)
    assert alpha == pytest.approx(0.0, abs=1e-9)


def test_energy_law_cubic_eq_105_and_max_energy_alpha(optics):
    t = ss.SailTensors.four_quadrant(side=100.0, billow=0.04)
    p, q = ss.energy_law_cubic(t)
    np.testing.assert_allclose(q, [1.9201, 0, -3.7804, 0], atol=6e-5)
    np.testing.assert_allclose(p, [0, -5.7604, 0, -0.0599], atol=6e-5)
    sail = ss.Sail(t, ss.Optics.ideal())
    e, f = 0.2, 1.1
    a = ss.max_energy_alpha(sail, e * np.sin(f), 1 + e * np.cos(f))
    # the ideal-optics optimum is a root of the eq 105 cubic
    u = np.tan(a)
    c = [e * np.sin(f) * pk + (1 + e * np.cos(f)) * qk for pk, qk in zip(p, q)]
    assert abs(np.polyval(c[::-1], u)) < 1e-9 * max(abs(x) for x in c)


def test_max_dot_attitude_returns_a_consistent_rotation(optics):
    sail = ss.Sail(ss.SailTensors.quadrant(side=100.0, billow=0.04), optics)
    s = np.array([1.0, 0.0, 0.0])
    d = np.array([0.0, 1.0, 0.0])
    out = ss.max_dot_attitude(sail, d, s)
    rot = out["body_to_frame"]
    np.testing.assert_allclose(rot.T @ s, out["r_hat_body"], atol=1e-12)
    f = rot @ sail.force(out["r_hat_body"], ss.AU_M)
    assert f @ d == pytest.approx(out["value_n"], rel=1e-12)
    with pytest.raises(ss.InvalidInputError, match="d"):
        ss.max_dot_attitude(sail, [0, 0, 0], s)


def test_the_guidance_equations_example_reproduces_eqs_105_109_110(tmp_path):
    import pathlib
    import re
    import subprocess
    import sys

    root = pathlib.Path(__file__).resolve().parents[2]
    out = tmp_path / "g.png"
    p = subprocess.run([sys.executable, str(root / "examples" / "guidance_equations.py"), "--out", str(out)],
                       capture_output=True, text=True, timeout=600, env={**__import__("os").environ, "MPLBACKEND": "Agg"})
    assert p.returncode == 0, p.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    text = p.stdout
    # eq 105: every printed coefficient to its 4 decimals
    for printed, ours in re.findall(r"printed ([+-][\d.]+), ours ([+-][\d.]+)", text):
        assert abs(float(printed) - float(ours)) <= 6e-5
    assert len(re.findall(r"printed [+-][\d.]+, ours", text)) == 4
    # eq 109: the printed ratio, and the maximum at 0
    ratio = re.search(r"c0/c2 printed ([\d.]+) .*, ours ([\d.]+);", text)
    assert abs(float(ratio.group(1)) - float(ratio.group(2))) < 5e-4
    assert "whole sail at a = 0.0000 deg" in text
    # eq 110: our quartic's roots beside the printed ones (-6.096 a misprint of -6.0856)
    roots = re.search(r"ours (\S+) and (\S+) deg\n", text)
    assert float(roots.group(1)) == pytest.approx(-6.0856, abs=5e-4)
    assert float(roots.group(2)) == pytest.approx(83.913, abs=5e-3)
