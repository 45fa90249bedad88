"""The ``solarsail`` command (also ``python -m solarsail``).

Subcommands (each has ``--help``)::

    solarsail tensors MESH.obj|MESH.stl [--about x,y,z] [-o sail.json] [--check]
    solarsail force sail.json [--rho ... --eb] --alpha DEG [--delta DEG] [--distance AU] [--jacobians]
    solarsail steer --altitude-km KM --a0 M_S2 --sun-alpha-deg DEG --sun-beta-deg DEG [--cos-theta C]
    solarsail mission FILE.toml [--out DIR]
    solarsail reproduce [--list] [--only NAME] [--out DIR] [--examples DIR]

A mistake of the user (a bad argument, a missing file, an input the library refuses) prints
one line ``solarsail: error: ...`` on stderr and exits with status 2; a reproduction script
that fails makes ``reproduce`` exit with status 1.
"""

from __future__ import annotations

import argparse
import ast
import datetime
import json
import os
import subprocess
import sys
import time
from pathlib import Path
from typing import Any, List, Optional, Sequence

import numpy as np

import solarsail as ss

PROG = "solarsail"
USER_ERROR = 2
DEG = np.pi / 180.0

# The paper's study film (paper 000, §V), the defaults of `force`.
STUDY_OPTICS = dict(rho=0.9, s=1.0, b_front=0.8, b_back=0.5, eps_front=0.05, eps_back=0.3)

# Where `reproduce` looks for the reproduction scripts, in order: --examples DIR, then
# $SOLARSAIL_EXAMPLES, then examples/ in the working directory and in each of its parents.
EXAMPLES_ENV = "SOLARSAIL_EXAMPLES"


class CliError(Exception):
    """A mistake of the user: printed as one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    """argparse with a one-line error (the usage is one ``--help`` away)."""

    def error(self, message: str) -> Any:  # type: ignore[override]
        raise CliError(f"{message} (see `{self.prog} --help`)")


def _floats3(text: str) -> np.ndarray:
    parts = text.split(",")
    try:
        v = np.array([float(p) for p in parts])
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected three numbers x,y,z, got {text!r}") from None
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise argparse.ArgumentTypeError(f"expected three finite numbers x,y,z, got {text!r}")
    return v


def _fmt(v: Any, unit: str = "") -> str:
    a = np.atleast_1d(np.asarray(v, dtype=float))
    body = "[" + ", ".join(f"{x: .9e}" for x in a) + "]"
    return f"{body} {unit}".rstrip()


def _matrix(name: str, m: Any, unit: str) -> None:
    m = np.asarray(m, dtype=float)
    print(f"{name} [{unit}]:")
    for row in m:
        print("  " + " ".join(f"{x: .9e}" for x in row))


# --------------------------------------------------------------------------------------------
# tensors
# --------------------------------------------------------------------------------------------


def validity_scan(t: Any, alpha_step_deg: float = 0.25, delta_step_deg: float = 5.0) -> Optional[float]:
    """The largest sun angle alpha (deg, on a grid) up to which every facet is lit for every
    cone angle delta of the grid (None if not even alpha = 0 is)."""
    alphas = np.arange(0.0, 90.0 + 1e-9, alpha_step_deg)
    deltas = np.arange(0.0, 360.0, delta_step_deg)
    aa, dd = np.meshgrid(alphas * DEG, deltas * DEG, indexing="ij")
    lit = np.asarray(t.is_lit(ss.sun_direction(aa.ravel(), dd.ravel()))).reshape(aa.shape).all(axis=1)
    if not lit[0]:
        return None
    bad = np.flatnonzero(~lit)
    return float(alphas[-1] if bad.size == 0 else alphas[bad[0] - 1])


def cmd_tensors(args: argparse.Namespace) -> int:
    mesh = Path(args.mesh)
    suffix = mesh.suffix.lower()
    if suffix not in (".obj", ".stl"):
        raise CliError(f"MESH must be a .obj or .stl file, got {str(mesh)!r}")
    t = ss.SailTensors.from_obj(mesh) if suffix == ".obj" else ss.SailTensors.from_stl(mesh)
    if args.about is not None:
        t = t.about(args.about)
    print(f"mesh: {mesh}")
    print(f"area: {t.area_m2:.9e} m^2")
    print(f"reference point: {_fmt(t.reference_point, 'm')}")
    print(f"J1: {_fmt(t.j1, 'm^2')}")
    c = t.centres_of_pressure()
    print(f"R_K2: {_fmt(c.r_k2, 'm')}  R_K3: {_fmt(c.r_k3, 'm')}")
    if args.check:
        edge = validity_scan(t)
        if edge is None:
            print("validity: some facet is lit from behind even at alpha = 0: use the facet sum (validity=\"facet_sum\")")
        else:
            print(f"validity: every facet lit (the tensor model exact) for sun angle alpha <= {edge:.2f} deg at every delta "
                  "(scan: 0.25 deg in alpha, 5 deg in delta)")
    if args.output is not None:
        t.save(args.output)
        print(f"saved {args.output}")
    return 0


# --------------------------------------------------------------------------------------------
# force
# --------------------------------------------------------------------------------------------


def cmd_force(args: argparse.Namespace) -> int:
    t = ss.SailTensors.load(args.sail)
    optics = ss.Optics(args.rho, args.s, args.bf, args.bb, args.ef, args.eb)
    sail = ss.Sail(t, optics)
    r_hat = ss.sun_direction(args.alpha * DEG, args.delta * DEG)
    d = args.distance * ss.AU_M
    f = sail.force(r_hat, d, validity=args.validity)
    m = sail.moment(r_hat, d, validity=args.validity)
    print(f"sun: alpha = {args.alpha:g} deg, delta = {args.delta:g} deg, distance = {args.distance:g} AU")
    print(f"r_hat: {_fmt(r_hat)}")
    print(f"force: {_fmt(f, 'N')}  |F| = {np.linalg.norm(f):.9e} N")
    print(f"moment: {_fmt(m, 'N m')}")
    if args.jacobians:
        _matrix("dF/dr_hat", sail.force_jacobian(r_hat, d, validity=args.validity), "N")
        _matrix("dM/dr_hat", sail.moment_jacobian(r_hat, d, validity=args.validity), "N m")
        print("dF/d(rho, s, b_front, b_back, eps_front, eps_back), columns in that order:")
        _matrix("dF/doptics", sail.force_optics_jacobian(r_hat, d, validity=args.validity), "N")
    return 0


# --------------------------------------------------------------------------------------------
# steer
# --------------------------------------------------------------------------------------------


def cmd_steer(args: argparse.Namespace) -> int:
    if not (np.isfinite(args.altitude_km) and args.altitude_km > 0):
        raise CliError(f"--altitude-km must be a positive altitude, got {args.altitude_km}")
    h = args.altitude_km * 1e3
    plate = ss.FlatPlate(args.a0, ss.FlatPlate.area_to_mass_from_a0(args.a0))
    r = ss.R_EARTH_PAPER_M + h
    rho = ss.ExponentialAtmosphere().density(h)
    v = float(np.sqrt(ss.MU_EARTH_PAPER / r))
    sun = ss.normal_from_angles(args.sun_alpha_deg * DEG, args.sun_beta_deg * DEG)
    res = ss.optimal_attitude(plate, sun, density=rho, speed=v, radius=r, cos_theta=args.cos_theta)
    print(f"orbit: circular, {args.altitude_km:g} km (r = {r:.1f} m, v = {v:.3f} m/s, rho = {rho:.6e} kg/m^3)")
    print(f"sun (t, n, h): {_fmt(sun)}")
    print(f"normal (t, n, h): {_fmt(res.normal_tnh)}")
    print(f"a_tnh: {_fmt(res.a_tnh, 'm/s^2')}")
    print(f"status: {res.status}  branch: {res.branch}  objective: {res.objective:.9e}")
    return 0


# --------------------------------------------------------------------------------------------
# mission
# --------------------------------------------------------------------------------------------


def plot_mission(result: Any, path: Path, title: str) -> bool:
    """a, e, i and the perigee altitude against time, as a PNG (False without matplotlib)."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    t = result.t / 86400.0
    fig, axes = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True)
    panels = [(result.a / 1e3, "a [km]"), (result.e, "e"), (np.degrees(result.i), "i [deg]"),
              (result.perigee_altitude / 1e3, "perigee altitude [km]")]
    for ax, (y, label) in zip(axes.ravel(), panels):
        ax.plot(t, y)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("t [days]")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def cmd_mission(args: argparse.Namespace) -> int:
    m = ss.load_mission(args.file)
    total = json.loads(m.__reduce__()[1][0])["data"]["days"]  # the state holds the arguments
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    stem = Path(args.file).stem
    tty = sys.stderr.isatty()
    shown = [-1]  # the last tenth of the run printed (not on a terminal: one line a tenth)

    def progress(t_days: float) -> bool:
        if args.quiet:
            return True
        if tty:
            print(f"\r{PROG} mission: day {t_days:.1f} / {total:g}", end="", file=sys.stderr, flush=True)
        elif int(10 * t_days / total) > shown[0]:
            shown[0] = int(10 * t_days / total)
            print(f"{PROG} mission: day {t_days:.1f} / {total:g}", file=sys.stderr, flush=True)
        return True

    result = m.run(progress)
    if not args.quiet and tty:
        print(file=sys.stderr)
    csv_path = out / f"{stem}.csv"
    result.to_csv(csv_path)
    written = [csv_path]
    try:
        import pyarrow  # noqa: F401
    except ImportError:
        note = "parquet: skipped (pyarrow not installed)"
    else:
        result.to_parquet(out / f"{stem}.parquet")
        written.append(out / f"{stem}.parquet")
        note = ""
    png = out / f"{stem}.png"
    if plot_mission(result, png, f"{stem}: {result.summary['law']}, {total:g} days"):
        written.append(png)
    else:
        note = (note + "; " if note else "") + "plot: skipped (matplotlib not installed)"
    print(f"mission: {args.file}")
    for k, v in result.summary.items():
        print(f"  {k} = {v}")
    print(f"  delta_i_deg = {np.degrees(result.summary['delta_i_rad']):.6f}")
    for p in written:
        print(f"wrote {p}")
    if note:
        print(note)
    return 0


# --------------------------------------------------------------------------------------------
# reproduce
# --------------------------------------------------------------------------------------------


def examples_candidates(explicit: Optional[str]) -> List[Path]:
    """The folders `reproduce` looks in, in order."""
    if explicit is not None:
        return [Path(explicit)]
    out = []
    env = os.environ.get(EXAMPLES_ENV)
    if env:
        out.append(Path(env))
    here = Path.cwd().resolve()
    out += [p / "examples" for p in (here, *here.parents)]
    return out


def find_examples(explicit: Optional[str]) -> Path:
    tried = examples_candidates(explicit)
    for p in tried:
        if p.is_dir() and any(p.glob("*.py")):
            return p
    where = (f"--examples {explicit}" if explicit is not None else
             f"${EXAMPLES_ENV}, then examples/ in {Path.cwd()} and its parents")
    raise CliError(f"no reproduction scripts found (looked in {where}); the examples are not in the wheel: run from a "
                   "solarsail checkout or pass --examples DIR")


# Simulated days of each mission script under `reproduce --quick`.
QUICK_DAYS = 10.0


def registry(folder: Path) -> List[dict]:
    """The reproduction scripts of ``folder``: every ``<name>.py`` that takes ``--out`` (the
    PNG it writes), with the first line of its docstring."""
    out = []
    for path in sorted(folder.glob("*.py")):
        if path.name.startswith("_"):
            continue
        text = path.read_text(encoding="utf-8", errors="replace")
        if "--out" not in text:
            continue
        try:
            doc = ast.get_docstring(ast.parse(text)) or ""
        except SyntaxError:
            doc = ""
        out.append({"name": path.stem, "path": path, "about": doc.strip().splitlines()[0] if doc.strip() else "",
                    "quick": '"--quick"' in text, "days": '"--days"' in text})
    return out


def write_report(out: Path, runs: List[dict]) -> Path:
    lines = [
        "# solarsail reproductions",
        "",
        f"solarsail {ss.__version__}, {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M UTC}, "
        f"Python {sys.version.split()[0]}.",
        "",
        "| script | status | seconds | figure |",
        "|---|---|---|---|",
    ]
    for r in runs:
        fig = f"[{r['png'].name}]({r['png'].name})" if r["png"] is not None else "none"
        lines.append(f"| `{r['name']}` | {r['status']} | {r['seconds']:.1f} | {fig} |")
    for r in runs:
        lines += ["", f"## {r['name']}", ""]
        if r["about"]:
            lines += [r["about"], ""]
        lines += [f"`python {r['command']}`: {r['status']}.", ""]
        if r.get("quick_args"):
            lines += [f"Quick run (`{' '.join(r['quick_args'])}`): not the paper's setting.", ""]
        if r["png"] is not None:
            lines += [f"![{r['name']}]({r['png'].name})", ""]
        log = r["stdout"].strip().splitlines()
        if log:
            lines += ["```", *log[-40:], "```"]
        if r["status"] != "ok" and r["stderr"].strip():
            lines += ["", "stderr (last lines):", "", "```", *r["stderr"].strip().splitlines()[-15:], "```"]
    path = out / "REPORT.md"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def cmd_reproduce(args: argparse.Namespace) -> int:
    folder = find_examples(args.examples)
    scripts = registry(folder)
    if args.list:
        print(f"reproduction scripts in {folder}:")
        for s in scripts:
            print(f"  {s['name']:<24} {s['about']}")
        return 0
    if args.only:
        wanted = [n.strip() for item in args.only for n in item.split(",") if n.strip()]
        known = {s["name"]: s for s in scripts}
        unknown = [n for n in wanted if n not in known]
        if unknown:
            raise CliError(f"unknown reproduction {', '.join(map(repr, unknown))}; known: {', '.join(known) or 'none'} "
                           f"(in {folder})")
        scripts = [known[n] for n in dict.fromkeys(wanted)]
    if not scripts:
        raise CliError(f"no reproduction scripts (a <name>.py taking --out) in {folder}")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, MPLBACKEND="Agg")
    runs = []
    for k, s in enumerate(scripts, start=1):
        png = (out / f"{s['name']}.png").resolve()
        if png.exists():
            png.unlink()
        cmd = [sys.executable, str(s["path"]), "--out", str(png)]
        if args.quick:  # coarse grids, and missions of QUICK_DAYS
            cmd += ["--quick"] if s["quick"] else ["--days", f"{QUICK_DAYS:g}"] if s["days"] else []
        print(f"[{k}/{len(scripts)}] {s['name']} ...", end=" ", flush=True)
        t0 = time.monotonic()
        proc = subprocess.run(cmd, cwd=folder.parent, env=env, capture_output=True, text=True)
        seconds = time.monotonic() - t0
        status = "ok" if proc.returncode == 0 else f"failed (exit status {proc.returncode})"
        (out / f"{s['name']}.log").write_text(proc.stdout + proc.stderr, encoding="utf-8")
        print(f"{status} ({seconds:.1f} s)")
        extra = cmd[4:]
        runs.append(dict(s, status=status, seconds=seconds, png=png if png.exists() else None, stdout=proc.stdout,
                         stderr=proc.stderr, quick_args=extra,
                         command=" ".join([f"{Path(s['path']).relative_to(folder.parent)} --out {png.name}", *extra])))
    report = write_report(out, runs)
    print(f"wrote {report}")
    failed = [r["name"] for r in runs if r["status"] != "ok"]
    if failed:
        print(f"{PROG}: {len(failed)} of {len(runs)} reproductions failed: {', '.join(failed)} (logs in {out})",
              file=sys.stderr)
        return 1
    return 0


# --------------------------------------------------------------------------------------------
# the parser
# --------------------------------------------------------------------------------------------


def parser() -> argparse.ArgumentParser:
    p = _Parser(prog=PROG, description="Solar-sail tensors, forces, LEO steering and missions (solarsail "
                                       f"{ss.__version__}).")
    p.add_argument("--version", action="version", version=f"{PROG} {ss.__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    t = sub.add_parser("tensors", help="tensors of a mesh file, saved as JSON",
                       description="The force and moment tensors of a triangle mesh (.obj or .stl; counter-clockwise "
                                   "winding seen from the Sun), optionally about another point, saved as JSON "
                                   "(SailTensors.save; read by `solarsail force` and SailTensors.load).")
    t.add_argument("mesh", metavar="MESH", help="a .obj or .stl file")
    t.add_argument("--about", type=_floats3, metavar="x,y,z", help="reference point of the moments, m (body frame)")
    t.add_argument("-o", "--output", metavar="SAIL.json", help="where to save the tensors")
    t.add_argument("--check", action="store_true",
                   help="print the validity domain: the sun angles for which every facet is lit (a scan)")
    t.set_defaults(run=cmd_tensors)

    f = sub.add_parser("force", help="force and moment of a saved sail for one Sun direction",
                       description="Force and moment (body frame, point-source pressure) of the tensors in SAIL.json "
                                   "with the given optics, for the Sun at sun angle alpha and cone angle delta "
                                   "(eq 73) at a distance in AU. The optics default to the paper's study film.")
    f.add_argument("sail", metavar="SAIL.json", help="tensors saved by `solarsail tensors -o`")
    for flag, key, text in [("--rho", "rho", "reflectivity"), ("--s", "s", "specular fraction"),
                            ("--bf", "b_front", "front non-Lambertian coefficient"),
                            ("--bb", "b_back", "back non-Lambertian coefficient"),
                            ("--ef", "eps_front", "front emissivity"), ("--eb", "eps_back", "back emissivity")]:
        f.add_argument(flag, type=float, default=STUDY_OPTICS[key], help=f"{text} (default {STUDY_OPTICS[key]})")
    f.add_argument("--alpha", type=float, required=True, metavar="DEG", help="sun angle, deg")
    f.add_argument("--delta", type=float, default=0.0, metavar="DEG", help="cone angle, deg (default 0)")
    f.add_argument("--distance", type=float, default=1.0, metavar="AU", help="Sun distance, AU (default 1)")
    f.add_argument("--jacobians", action="store_true", help="also dF/dr_hat, dM/dr_hat and dF/d(optics)")
    f.add_argument("--validity", choices=["error", "facet_sum", "unchecked"], default="error",
                   help="where a facet is lit from behind: refuse (default), sum the facets, or ignore")
    f.set_defaults(run=cmd_force)

    s = sub.add_parser("steer", help="the locally optimal LEO plate attitude (paper 001 §III-C)",
                       description="The paper's law on a circular orbit: maximum di/dt with da/dt >= 0 and a "
                                   "sun-facing plate (ss.optimal_attitude), the exponential atmosphere, the plate of "
                                   "characteristic acceleration a0.")
    s.add_argument("--altitude-km", type=float, required=True, help="circular orbit altitude, km")
    s.add_argument("--a0", type=float, required=True, help="characteristic acceleration, m/s^2")
    s.add_argument("--sun-alpha-deg", type=float, required=True, help="right ascension of the Sun in t, n, h, deg")
    s.add_argument("--sun-beta-deg", type=float, required=True, help="declination of the Sun in t, n, h, deg")
    s.add_argument("--cos-theta", type=float, default=1.0, help="cos of the argument of latitude (default 1)")
    s.set_defaults(run=cmd_steer)

    m = sub.add_parser("mission", help="run a TOML mission file; CSV, Parquet and a plot",
                       description="Runs the LEO mission of a TOML file (ss.Mission.from_toml; sections [orbit], "
                                   "[sail], [law], [environment], [run]) and writes DIR/<name>.csv, <name>.parquet "
                                   "(with pyarrow) and <name>.png (with matplotlib), then prints the summary.")
    m.add_argument("file", metavar="FILE.toml")
    m.add_argument("--out", default="out", metavar="DIR", help="output folder (default out)")
    m.add_argument("--quiet", action="store_true", help="no progress line")
    m.set_defaults(run=cmd_mission)

    r = sub.add_parser("reproduce", help="run the reproduction scripts of examples/ and write a report",
                       description="Runs each reproduction script (examples/<name>.py taking --out PNG) and writes "
                                   "DIR/<name>.png, DIR/<name>.log and DIR/REPORT.md linking the figures. The examples "
                                   "are not in the wheel: they are looked for in --examples DIR, else "
                                   f"${EXAMPLES_ENV}, else examples/ in the working directory or a parent.")
    r.add_argument("--list", action="store_true", help="list the scripts and exit")
    r.add_argument("--quick", action="store_true",
                   help=f"a smoke run: each script's --quick (coarse grids) or --days {QUICK_DAYS:g} (not the papers' year)")
    r.add_argument("--only", action="append", metavar="NAME", help="run only these (repeat or comma-separate)")
    r.add_argument("--out", default="out", metavar="DIR", help="output folder (default out)")
    r.add_argument("--examples", metavar="DIR", help="the folder of the scripts")
    r.set_defaults(run=cmd_reproduce)
    return p


def _one_line(e: BaseException) -> str:
    text = " ".join(str(e).split())
    return text or type(e).__name__


def main(argv: Optional[Sequence[str]] = None) -> int:
    """The ``solarsail`` command; returns the exit status."""
    p = parser()
    try:
        args = p.parse_args(argv)
        if getattr(args, "run", None) is None:
            raise CliError(f"a command is needed: tensors, force, steer, mission or reproduce (see `{PROG} --help`)")
        return int(args.run(args))
    except CliError as e:
        print(f"{PROG}: error: {_one_line(e)}", file=sys.stderr)
    except (ss.SolarsailError, OSError, ImportError, ValueError) as e:
        print(f"{PROG}: error: {type(e).__name__}: {_one_line(e)}", file=sys.stderr)
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted", file=sys.stderr)
        return 130
    return USER_ERROR


if __name__ == "__main__":
    sys.exit(main())
