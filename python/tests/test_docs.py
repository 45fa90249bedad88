"""README examples run and print what the README says; the main job runs."""

import contextlib
import io
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


def python_blocks(text):
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


def test_readme_python_blocks_print_what_they_claim():
    blocks = python_blocks((ROOT / "README.md").read_text())
    assert blocks, "README has python examples"
    for code in blocks:
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            exec(compile(code, "README.md", "exec"), {})
        printed = [line.split() for line in out.getvalue().splitlines()]
        claims = [c.strip() for c in re.findall(r"print\(.*\)\s+#\s*(.*)", code)]
        assert len(printed) == len(claims)
        for got, claim in zip(printed, claims):
            assert got == claim.split(), f"README claims {claim!r}, printed {' '.join(got)!r}"


def test_main_job_runs_and_saves_the_plot(tmp_path):
    png = tmp_path / "fq.png"
    res = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "four_quadrant.py"), "--out", str(png)],
        capture_output=True,
        text=True,
        check=True,
    )
    assert png.stat().st_size > 10_000
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "R_K2  = [  0.       0.     -88.5367]" in res.stdout
    assert "at alpha = 0: |F| = 8.358247e-02 N" in res.stdout


def test_heliocentric_study_example(tmp_path):
    png = tmp_path / "study.png"
    res = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "heliocentric_study.py"), "--out", str(png)],
        capture_output=True,
        text=True,
        check=True,
    )
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    rows = {line.split()[0]: line.split() for line in res.stdout.splitlines() if line.split()[:1] in (["max_energy"], ["flat_sail"])}
    assert set(rows) == {"max_energy", "flat_sail"}
    a = {k: float(v[1]) for k, v in rows.items()}
    # both laws raise the orbit to about 1.87 AU in a year; they differ by well under 0.1 %
    assert all(1.8 < x < 1.95 for x in a.values())
    assert abs(a["max_energy"] - a["flat_sail"]) < 1e-3 * a["flat_sail"]
