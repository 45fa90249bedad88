"""The LEO mission examples of paper 001 (Table 1, Figs 14-16) run for a few days, print
their tables and save their PNGs; the printed numbers are the runs' own."""

from __future__ import annotations

import math
import pathlib
import subprocess
import sys

import solarsail as ss

ROOT = pathlib.Path(__file__).resolve().parents[2]

def run(script: str, png: pathlib.Path, *args: str) -> str:
    res = subprocess.run(
        [sys.executable, str(ROOT / "examples" / script), "--out", str(png), *args],
        capture_output=True,
        text=True,
        check=True,
        env={"MPLBACKEND": "Agg", **__import__("os").environ},
    )
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return res.stdout

def test_table1_example(tmp_path):
    out = run("table1.py", tmp_path / "t1.png", "--days", "1", "--json", str(tmp_path / "t1.json"))
    lines = [line for line in out.splitlines() if line[:6].strip() in ("500", "600", "700")]
    assert len(lines) == 9
    cells = __import__("json").loads((tmp_path / "t1.json").read_text())
    want = ss.table1(1.0)
    for line, got, ref in zip(lines, cells, want):
        assert got == ref  # the example's cells are ss.table1's
        assert float(line.split("|")[1].split()[0]) == round(ref["di_deg"], 4)

def test_fig14_example(tmp_path):
    out = run("fig14_elements.py", tmp_path / "f14.png", "--days", "1")
    lines = [line.split() for line in out.splitlines() if line[:6].strip() in ("500", "600", "700")]
    assert len(lines) == 3
    for (h, di, *_), alt in zip(lines, (500e3, 600e3, 700e3)):
        s = ss.Mission.leo_inclination(alt, 2e-4, 1.0, sample_days=0.5).run().summary
        assert float(di) == round(math.degrees(s["delta_i_rad"]), 4)

def test_fig15_example(tmp_path):
    out = run("fig15_eccentricity.py", tmp_path / "f15.png", "--days", "1")
    lines = [line.split() for line in out.splitlines() if line[:6].strip() in ("500", "600", "700")]
    assert len(lines) == 3
    for h, e_max, angle, perigee in lines:
        assert 0 < float(e_max) < 0.01 and 0 <= float(angle) <= 180 and float(perigee) < float(h)

def test_fig16_example(tmp_path):
    out = run("fig16_perigee.py", tmp_path / "f16.png", "--days", "1")
    lines = [line.split() for line in out.splitlines() if line[:6].strip() in ("500", "600", "700")]
    assert len(lines) == 3
    for h, perigee, day, end, impact in lines:
        assert end == "completed" and impact == "-"
        assert float(perigee) < float(h) and 0 <= float(day) <= 1


def test_leo_mission_example_with_progress(tmp_path):
    out = run("leo_mission.py", tmp_path / "lm.png", "--days", "2")
    line = next(x for x in out.splitlines() if x.startswith("completed after"))
    s = ss.Mission.leo_inclination(700e3, 2e-4, 2.0, sample_days=0.1).run().summary
    assert f"di = {math.degrees(s['delta_i_rad']):.4f} deg" in line
    assert f"da = {s['delta_a_m'] / 1e3:.2f} km" in line


def test_sweep_map_example(tmp_path):
    out = run("sweep_map.py", tmp_path / "map.png", "--days", "2", "--altitudes", "400,600,3", "--a0", "0.1,0.3,2")
    rows = [line.split() for line in out.splitlines() if line[:6].strip() in ("400", "500", "600")]
    assert len(rows) == 3
    for row, h in zip(rows, (400e3, 500e3, 600e3)):
        for cell, a0 in zip(row[1:], (1e-4, 3e-4)):
            s = ss.Mission.leo_inclination(altitude_m=h, a0=a0, days=2.0, mode="averaged").run().summary
            assert float(cell.rstrip("*")) == round(math.degrees(s["delta_i_rad"]), 3)
            assert cell.endswith("*") == (s["end"] == "impact")
    assert "6 missions of 2 days (averaged)" in out
