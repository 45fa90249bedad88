"""The attitude figure scripts of examples/ (paper 001 Figs 3-8, 12, 13) run on their coarse
grid (--quick): each writes its PNG and prints key numbers that agree with the paper's
statements."""

import pathlib
import re
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def run(script, tmp_path):
    out = tmp_path / (script + ".png")
    p = subprocess.run([sys.executable, str(ROOT / "examples" / (script + ".py")), "--quick", "--out", str(out)],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    assert out.is_file() and out.stat().st_size > 10_000
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return p.stdout


def number(pattern, text):
    m = re.search(pattern, text)
    assert m, (pattern, text)
    return float(m.group(1))


def test_fig8(tmp_path):
    text = run("attitude_fig8", tmp_path)
    assert number(r"fallback (\d+)", text) == 0
    assert number(r"min a_h = (\S+) m/s", text) >= -1e-18
    assert number(r"min a_t = (\S+) m/s", text) >= -1e-18
    # the largest a_h with the Sun straight below: a0 itself
    assert abs(number(r"max a_h = (\S+) m/s\^2", text) - 2e-4) < 1e-9
    assert number(r"beta = (\S+)\n", text.split("max a_h = ")[1]) == pytest.approx(-1.5708, abs=1e-4)
    assert number(r"\(([\d.]+) % of the largest\)", text) < 10.0
    # a_t > 0 only with the Sun behind: alpha between pi/2 and 3 pi/2
    lo = number(r"alpha in \[(\S+),", text)
    hi = number(r"alpha in \[\S+, (\S+)\] rad", text)
    assert 1.5 < lo < hi < 4.75


def test_fig12(tmp_path):
    text = run("attitude_fig12", tmp_path)
    blocks = text.split("\n(")
    assert len(re.findall(r"infeasible 0", text)) == 3
    for b in blocks[:3]:
        nds_to = number(r"all NDS for K <= (\S+);", b)
        full_lo = number(r"full for K in \[(\S+),", b)
        srp_from = number(r"SRP-dominated from K = (\S+)\n", b)
        # NDS where the atmosphere prevails, then the full solution, then SRP-dominated
        assert 1.0 < nds_to < full_lo <= srp_from < 6.0
    assert len(re.findall(r"SRP-dominated (\d+) of \1", text)) == 3


def test_fig13(tmp_path):
    text = run("attitude_fig13", tmp_path)
    lines = [ln for ln in text.splitlines() if ln.startswith("ratio")]
    assert len(lines) == 4
    srp_share = []
    for ln in lines:
        # the full solution is never below the NDS, nor below a feasible SRP-only optimum
        assert number(r"min\(full - NDS\) = (\S+),", ln) >= -1e-12
        m = re.search(r"min\(full - SRP feasible\) = (\S+) ", ln)
        assert m.group(1) == "nan" or float(m.group(1)) >= -1e-12
        assert number(r"fallback (\d+)", ln) == 0
        assert number(r"SRP-only infeasible at (\d+) of", ln) > 0
        srp_share.append(number(r"srp_dominated (\S+);", ln))
    # from the NDS towards the SRP-dominated solution as the ratio grows
    assert srp_share[0] == 0.0 and srp_share[-1] > 0.3


def test_fig3_7(tmp_path):
    text = run("attitude_fig3_7", tmp_path)
    # Fig 3: the Sun above the plane, so the largest downward a_SRP,h beats the upward one,
    # both at alpha_N = alpha_sun = pi/4 (eq 24), and the closed forms match the grid
    assert "downward exceeds upward (Sun above the plane): True" in text
    assert number(r"max a_SRP,h/a0 = \S+ at alpha_N = (\S+)", text) == pytest.approx(0.7854, abs=1e-4)
    assert number(r"min \S+ at alpha_N = (\S+)", text) == pytest.approx(0.7854, abs=1e-4)
    assert 0 <= number(r"closed form minus grid (\S+)\n", text) < 1e-3
    # Fig 5: symmetric / antisymmetric, the optimum at an angle of attack of about 54 deg
    assert number(r"symmetric about alpha_N = 0 to (\S+),", text) < 1e-12
    assert number(r"antisymmetric about beta_N = 0 to (\S+);", text) < 1e-12
    assert number(r"angle of attack (\S+) deg", text) == pytest.approx(54.0, abs=0.1)
    # Fig 6: drag only
    assert number(r"Fig 6: .* in \[\S+, (\S+)\]", text) <= 0.0
    # Fig 7: the printed A/m = 25.79 m^2/kg and 0.5 rho v^2 A/m = 2.63e-2 mm/s^2
    assert number(r"A/m = (\S+) m\^2/kg", text) == pytest.approx(25.79, abs=0.01)
    assert number(r"0.5 rho v\^2 A/m = (\S+) mm/s\^2", text) == pytest.approx(2.63e-2, rel=3e-3)
    assert number(r"against FlatPlate.acceleration: (\S+) m/s\^2", text) < 1e-15
