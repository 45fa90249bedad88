"""The studies around Table 1 of paper 001: how much each modelling choice the paper leaves
open moves the nine one-year cells, and the variants it suggests or that a mission planner
needs. Writes a Markdown report (and the cells as JSON) and prints it.

    .venv/bin/python scripts/leo_studies.py --out out/leo_studies.md           # all, one year
    .venv/bin/python scripts/leo_studies.py --only baseline,shadow --days 30

Variants (each the whole table unless said):
  baseline   the study's conventions (ss.Mission.leo_inclination defaults)
  held       the attitude held over 60 s intervals instead of recomputed at every evaluation
  rtol       the integrator's tolerance 100x looser and 100x tighter than the default
  sun_phase  the Sun starting at ecliptic longitude 90 deg instead of 0
  perigee    the law's constraint d(a(1 - e))/dt >= 0 instead of da/dt >= 0 (paper 001 §V), at
             500 km / 0.3 and 700 km / 0.2, both laws with the attitude held over 300 s (the
             general solver takes milliseconds a solve, too slow to solve at every evaluation
             for a year)
  shadow     a cylindrical Earth shadow
  averaged   the orbit-averaged mode
  msis       NRLMSISE-00 (F10.7 = 150, Ap = 15) instead of the exponential table, 700 km / 0.2

Only on request (--only perigee_recomputed; about 18 minutes for the year on one core):
  perigee_recomputed  d(a(1 - e))/dt >= 0 against da/dt >= 0 at 700 km / 0.2, the attitude
             recomputed at every evaluation
"""

from __future__ import annotations

import argparse
import json
import math
import pathlib
import time

import solarsail as ss

DEFAULT_RTOL = 1e-9  # ss.Mission.leo_inclination's default rtol


def variants(days: float) -> dict:
    return {
        "baseline": [("baseline", {})],
        "held": [("held 60 s", {"attitude": "held", "hold_s": 60.0})],
        "rtol": [(f"rtol {DEFAULT_RTOL * 100:g}", {"rtol": DEFAULT_RTOL * 100}), (f"rtol {DEFAULT_RTOL / 100:g}", {"rtol": DEFAULT_RTOL / 100})],
        "sun_phase": [("Sun from L = 90 deg", {"sun_longitude_deg": 90.0})],
        "shadow": [("cylindrical shadow", {"shadow": "cylindrical"})],
        "averaged": [("orbit-averaged", {"mode": "averaged"})],
    }


def run_table(days: float, options: dict) -> tuple:
    start = time.perf_counter()
    cells = ss.table1(days, **options)
    return cells, time.perf_counter() - start


def msis_cell(days: float) -> tuple:
    start = time.perf_counter()
    out = {}
    for atm in ("exponential", "nrlmsise00"):
        s = ss.Mission.leo_inclination(700e3, 2e-4, days, atmosphere=atm).run().summary
        out[atm] = {"di_deg": math.degrees(s["delta_i_rad"]), "da_km": s["delta_a_m"] / 1e3, "final_e": s["final_e"],
                    "min_perigee_km": s["min_perigee_altitude_m"] / 1e3, "end": s["end"]}
    return out, time.perf_counter() - start


PERIGEE_CELLS = [(500e3, 3e-4), (700e3, 2e-4)]
PERIGEE_HOLD_S = 300.0


def _cell(s: dict) -> dict:
    return {"di_deg": math.degrees(s["delta_i_rad"]), "da_km": s["delta_a_m"] / 1e3, "final_e": s["final_e"],
            "min_perigee_km": s["min_perigee_altitude_m"] / 1e3, "min_perigee_day": s["min_perigee_t_s"] / 86400.0,
            "end": s["end"]}


def perigee_cells(days: float) -> tuple:
    start = time.perf_counter()
    missions = [ss.Mission.leo_inclination(h, a0, days, law=law, attitude="held", hold_s=PERIGEE_HOLD_S)
                for h, a0 in PERIGEE_CELLS for law in ("paper", "paper_perigee")]
    runs = ss.sweep(missions)
    out = []
    for k, (h, a0) in enumerate(PERIGEE_CELLS):
        out.append({"altitude_km": h / 1e3, "a0_mm_s2": a0 * 1e3, "paper": _cell(runs[2 * k].summary),
                    "paper_perigee": _cell(runs[2 * k + 1].summary)})
    return out, time.perf_counter() - start


def perigee_recomputed_cell(days: float) -> tuple:
    start = time.perf_counter()
    out = {law: _cell(ss.Mission.leo_inclination(700e3, 2e-4, days, law=law).run().summary)
           for law in ("paper", "paper_perigee")}
    return out, time.perf_counter() - start


def perigee_recomputed_md(cell: dict, wall: float) -> str:
    lines = [f"### d(a(1 - e))/dt >= 0 against da/dt >= 0, 700 km, 0.2 mm/s², the attitude recomputed at every "
             f"evaluation ({wall:.1f} s wall)", "",
             "| law | Δi deg | Δa km | final e | min perigee km (day) | end |",
             "|---|---:|---:|---:|---:|---|"]
    for law, x in cell.items():
        lines.append(f"| {law} | {x['di_deg']:.4f} | {x['da_km']:.1f} | {x['final_e']:.5f} | "
                     f"{x['min_perigee_km']:.3f} ({x['min_perigee_day']:.0f}) | {x['end']} |")
    return "\n".join(lines) + "\n"


def perigee_md(cells: list, wall: float) -> str:
    lines = [f"### d(a(1 - e))/dt >= 0 against da/dt >= 0, attitude held over {PERIGEE_HOLD_S:g} s ({wall:.1f} s wall)", "",
             "| h0 km | a0 mm/s² | law | Δi deg | Δa km | final e | min perigee km (day) | end |",
             "|---:|---:|---|---:|---:|---:|---:|---|"]
    for c in cells:
        for law in ("paper", "paper_perigee"):
            x = c[law]
            lines.append(f"| {c['altitude_km']:.0f} | {c['a0_mm_s2']:.1f} | {law} | {x['di_deg']:.4f} | {x['da_km']:.1f} | "
                         f"{x['final_e']:.5f} | {x['min_perigee_km']:.1f} ({x['min_perigee_day']:.0f}) | {x['end']} |")
    return "\n".join(lines) + "\n"


def table_md(title: str, cells: list, base: list, wall: float) -> str:
    lines = [f"### {title} ({wall:.1f} s wall)", "",
             "| h0 km | a0 mm/s² | Δi deg | vs baseline | Δa km | vs baseline | min perigee km (day) | end |",
             "|---:|---:|---:|---:|---:|---:|---:|---|"]
    for c, b in zip(cells, base):
        lines.append(f"| {c['altitude_km']:.0f} | {c['a0_mm_s2']:.1f} | {c['di_deg']:.4f} | {c['di_deg'] - b['di_deg']:+.4f} | "
                     f"{c['da_km']:.1f} | {c['da_km'] - b['da_km']:+.1f} | {c['min_perigee_km']:.1f} ({c['min_perigee_day']:.0f}) | {c['end']} |")
    return "\n".join(lines) + "\n"


def baseline_md(cells: list, wall: float) -> str:
    lines = [f"### Baseline beside the printed Table 1 ({wall:.1f} s wall)", "",
             "| h0 km | a0 mm/s² | Δi deg | printed | diff | Δa km | printed | diff | min perigee km (day) | end |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for c in cells:
        star = " *" if c["printed_impact"] else ""
        # a cell printed at Earth impact is not comparable as a percentage
        ddi = "—" if star else f"{100 * (c['di_deg'] / c['printed_di_deg'] - 1):+.1f} %"
        dda = "—" if star else f"{100 * (c['da_km'] / c['printed_da_km'] - 1):+.1f} %"
        lines.append(f"| {c['altitude_km']:.0f} | {c['a0_mm_s2']:.1f} | {c['di_deg']:.4f} | {c['printed_di_deg']:.4f}{star} | "
                     f"{ddi} | {c['da_km']:.1f} | {c['printed_da_km']:.1f}{star} | {dda} | "
                     f"{c['min_perigee_km']:.1f} ({c['min_perigee_day']:.0f}) | {c['end']} |")
    lines.append("")
    lines.append("\\* printed at Earth impact")
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--days", type=float, default=365.25)
    parser.add_argument("--only", default="", help="comma-separated variant names (default: all)")
    parser.add_argument("--out", default="out/leo_studies.md")
    args = parser.parse_args()

    table = variants(args.days)
    extra = ["perigee", "msis"]
    on_request = ["perigee_recomputed"]
    names = [n for n in args.only.split(",") if n] or list(table) + extra
    unknown = set(names) - set(table) - set(extra) - set(on_request)
    if unknown:
        parser.error(f"unknown variants {sorted(unknown)}; choose from {list(table) + extra + on_request}")
    report = [
        f"# Table 1 studies: {args.days:g} days",
        "",
        f"Run on {time.strftime('%Y-%m-%d', time.gmtime())} with solarsail {ss.__version__} and the "
        "defaults of the README's Table 1 (the full run at rtol\n1e-9, the law's branches held "
        "between located switches; its baseline is that table, from the\nsame code). "
        "`python scripts/leo_studies.py` re-runs it.",
        "",
    ]
    results: dict = {}
    base, wall = run_table(args.days, {})
    results["baseline"] = base
    print(f"baseline: {wall:.1f} s", flush=True)
    report.append(baseline_md(base, wall))
    for name in names:
        if name in ["baseline"] + extra + on_request:
            continue
        for title, options in table[name]:
            cells, wall = run_table(args.days, options)
            results[title] = cells
            print(f"{title}: {wall:.1f} s", flush=True)
            report.append(table_md(title, cells, base, wall))
    if "perigee" in names:
        cells, wall = perigee_cells(args.days)
        results["perigee"] = cells
        print(f"perigee: {wall:.1f} s", flush=True)
        report.append(perigee_md(cells, wall))
    if "perigee_recomputed" in names:
        cell, wall = perigee_recomputed_cell(args.days)
        results["perigee recomputed 700 km 0.2"] = cell
        print(f"perigee recomputed: {wall:.1f} s", flush=True)
        report.append(perigee_recomputed_md(cell, wall))
    if "msis" in names:
        cell, wall = msis_cell(args.days)
        results["msis 700 km 0.2"] = cell
        e, m = cell["exponential"], cell["nrlmsise00"]
        report.append(f"### NRLMSISE-00 (F10.7 = 150, Ap = 15) against the exponential table, 700 km, 0.2 mm/s² ({wall:.1f} s wall)\n\n"
                      "| atmosphere | Δi deg | Δa km | final e | min perigee km | end |\n|---|---:|---:|---:|---:|---|\n"
                      f"| exponential | {e['di_deg']:.4f} | {e['da_km']:.1f} | {e['final_e']:.5f} | {e['min_perigee_km']:.1f} | {e['end']} |\n"
                      f"| nrlmsise00 | {m['di_deg']:.4f} | {m['da_km']:.1f} | {m['final_e']:.5f} | {m['min_perigee_km']:.1f} | {m['end']} |\n")
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(report))
    out.with_suffix(".json").write_text(json.dumps(results, indent=1))
    print("\n".join(report))
    print(f"written {out}")


if __name__ == "__main__":
    main()
