#!/usr/bin/env python3
"""Writes docs/validation.md: the paper's Tables 2, 4, 5 and 6 beside this project's flights.

Usage: tests/validation/make_validation_md.py BUILD_DIR [OUT]  (runs BUILD_DIR/client/titan-top)
       tests/validation/make_validation_md.py --top TITAN_TOP [--quick] [--max-iterations N] OUT

The single source of the validation tables: `titan-top dossier` runs this script with --top
(itself) and adds the figures. --quick: Table 6 with short optimisations (--max-iterations,
default 2), for tests; its figures are then not converged.
"""
import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

parser = argparse.ArgumentParser(description="Writes the validation report (Markdown).")
parser.add_argument("paths", nargs="+", help="BUILD_DIR [OUT], or OUT with --top")
parser.add_argument("--top", help="the titan-top program (default: BUILD_DIR/client/titan-top)")
parser.add_argument("--quick", action="store_true", help="short Table 6 optimisations")
parser.add_argument("--bench", help="titan-bench: run the flight, Jacobian and optimisation "
                    "benchmarks and add their figures with the machine named")
parser.add_argument("--max-iterations", type=int, default=None,
                    help="Table 6 iteration limit (default: 200, 2 with --quick)")
args = parser.parse_args()
if args.top:
    if len(args.paths) != 1:
        sys.exit("make_validation_md.py: with --top give only OUT")
    top, out_path = args.top, args.paths[0]
else:
    if len(args.paths) > 2:
        sys.exit("make_validation_md.py: BUILD_DIR [OUT]")
    top = args.paths[0] + "/client/titan-top"
    out_path = args.paths[1] if len(args.paths) > 1 else "docs/validation.md"
max_iterations = args.max_iterations if args.max_iterations is not None else (2 if args.quick else 200)
if max_iterations < 0:
    sys.exit("make_validation_md.py: --max-iterations must be >= 0")
top = os.path.abspath(top)
out_path = os.path.abspath(out_path)
if not os.access(top, os.X_OK):
    sys.exit("make_validation_md.py: %s is not an executable titan-top" % top)
root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
os.chdir(root)  # the bundled data (data/winds/...) are named from the source tree


def simulate(*args, model="3dof"):
    run = subprocess.run([top, "simulate", "--json", "--model", model, *args],
                         capture_output=True, text=True)
    if not run.stdout:
        sys.exit("titan-top simulate %s failed: %s" % (" ".join(args), run.stderr))
    return json.loads(run.stdout)


c = simulate()
f = simulate("--step", "0.04")
one = simulate("--step", "1.0")
quarter = simulate("--step", "0.25")
eighth = simulate("--step", "0.125")
w_half = simulate("--wind", "data/winds/severe.csv")
w_quarter = simulate("--wind", "data/winds/severe.csv", "--step", "0.25")
w_eighth = simulate("--wind", "data/winds/severe.csv", "--step", "0.125")
cv = simulate("--integrator", "cvodes")
w = simulate("--wind", "data/winds/severe.csv")
ev = {e["name"]: e["time_s"] for e in c["events"]}

# The 6-DOF flights, with time histories for the alpha and pitch-rate comparison.
tmp = tempfile.mkdtemp(prefix="titan-validation-")
c6 = simulate("--history", os.path.join(tmp, "h05.csv"), model="6dof")
f6 = simulate("--step", "0.04", "--history", os.path.join(tmp, "h004.csv"), model="6dof")
cv6 = simulate("--integrator", "cvodes", model="6dof")
w6 = simulate("--wind", "data/winds/severe.csv", model="6dof")
ev6 = {e["name"]: e["time_s"] for e in c6["events"]}
ef6 = {e["name"]: e["time_s"] for e in f6["events"]}
ecv6 = {e["name"]: e["time_s"] for e in cv6["events"]}


def history(name):
    return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(open(os.path.join(tmp, name)))]


h05, h004 = history("h05.csv"), history("h004.csv")


def interpolate(rows, t, key):
    lo, hi = 0, len(rows) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if rows[mid]["time_s"] < t:
            lo = mid
        else:
            hi = mid
    a, b = rows[lo], rows[hi]
    if b["time_s"] == a["time_s"]:
        return b[key]
    u = (t - a["time_s"]) / (b["time_s"] - a["time_s"])
    return a[key] + u * (b[key] - a[key])


def history_difference(key, t0, t1):
    rows = [r for r in h05 if t0 <= r["time_s"] <= t1]
    peak = max(abs(r[key]) for r in rows)
    worst = max(abs(r[key] - interpolate(h004, r["time_s"], key)) for r in rows)
    return 100.0 * worst / peak, peak


alpha_pct, alpha_peak = history_difference("alpha_deg", 1.0, 131.0)
rate_pct, rate_peak = history_difference("q_dps", 1.0, 131.0)
alpha_pct_all, _ = history_difference("alpha_deg", 1.0, c6["poi"]["time_s"])
rate_pct_all, rate_peak_all = history_difference("q_dps", 1.0, c6["poi"]["time_s"])
shutil.rmtree(tmp)


def optimize(*args):
    run = subprocess.run([top, "optimize", "--json", "--threads", "2", *args],
                         capture_output=True, text=True)
    if not run.stdout:
        sys.exit("titan-top optimize %s failed: %s" % (" ".join(args), run.stderr))
    return json.loads(run.stdout), run.stderr.count("iteration ")


run6 = subprocess.run([top, "table6", "--json", "--threads", "2", "--max-iterations", str(max_iterations)],
                      capture_output=True, text=True)
if not run6.stdout:
    sys.exit("titan-top table6 failed: %s" % run6.stderr)
table6 = json.loads(run6.stdout)

# Stage 0 pitch-program scan (see "Not calibrated"): edited copies of the bundled mission.
# Kick over 10-25 s, then per segment (25-55, 55-85, 85-131 s) rate [deg/s] and angular
# acceleration [deg/s^2], fitted by coordinate descent to minimise the sum of alpha^2 over
# 25-131 s in the calm 3-DOF flight.
SCAN = [(-0.35, [-0.1688, -0.25, -0.2069], [-0.00354, -0.00031, 0.00083]),
        (-0.7, [-0.2625, -0.4594, -0.3037], [-0.01135, -0.00125, -0.00042]),
        (-1.0, [-0.35, -0.6031, -0.3788], [-0.01646, 0.0, 0.00063]),
        (-1.3, [-0.025, -0.6438, -0.3787], [-0.02625, 0.0, 0.00083])]


def edited_mission(kick, rates, accels, aim=None):
    d = tempfile.mkdtemp(prefix="titan-scan-")
    src = os.path.join(root, "data", "missions", "titan4")
    for name in os.listdir(src):
        if os.path.isfile(os.path.join(src, name)):
            shutil.copy(os.path.join(src, name), d)
    m = json.load(open(os.path.join(d, "mission.json")))
    segs = m["stage0_steering"]["pitch_yaw_segments"]
    segs[0]["pitch_rate"]["value"] = kick
    for seg, rate, acc in zip(segs[1:], rates, accels):
        seg["pitch_rate"]["value"] = rate
        seg["pitch_acceleration_deg_s2"] = acc
    if aim:
        m["targets"]["stage1_burnout_aim"]["radius"]["value"] = aim[0]
        m["targets"]["stage1_burnout_aim"]["radius_rate"]["value"] = aim[1]
    json.dump(m, open(os.path.join(d, "mission.json"), "w"))
    return d


scan_rows = []
for kick, rates, accels in SCAN:
    d = edited_mission(kick, rates, accels)
    hist = os.path.join(d, "history.csv")
    r = simulate("--mission", d, "--history", hist, model="6dof")
    e = {x["name"]: x["time_s"] for x in r["events"]}
    rows = list(csv.DictReader(open(hist)))
    at131 = next(x for x in rows if float(x["time_s"]) >= 131.4)
    reached = r["status"] == "SIMULATED"
    scan_rows.append((-kick, e["max_q"], r["max_q_psf"], r["max_qalpha_psf_deg"],
                      e.get("fairing_separation", float("nan")),
                      float(at131["altitude_m"]) / 1000.0, float(at131["pitch_error_deg"]),
                      "%.0f lb" % r["margin_lb"] if reached else "does not reach orbit"))
    shutil.rmtree(d)
ef = {e["name"]: e["time_s"] for e in f["events"]}


def fit_rows():
    """(column, [points, knots, sse, max dev %, area %]) of `titan-top fit-report`."""
    run = subprocess.run([top, "fit-report"], capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit("titan-top fit-report failed: %s" % run.stderr)
    lines = run.stdout.splitlines()
    rows = []
    mission_rows = {}
    for i, line in enumerate(lines):
        if line.startswith("Cubic spline fit: ") and i + 3 < len(lines):
            column = line[len("Cubic spline fit: "):].split(" against ")[0]
            cells = [c.strip() for c in lines[i + 3].strip().strip("|").split("|")]
            rows.append((column, cells))
        if line.startswith("Mission fit: ") and i + 3 < len(lines):
            mission_rows[line[len("Mission fit: "):]] = [
                c.strip() for c in lines[i + 3].strip().strip("|").split("|")]
    if not rows or not mission_rows:
        sys.exit("titan-top fit-report printed no fit: %s" % run.stdout)
    return rows, mission_rows


table2, mission_fits = fit_rows()
paper = [
    ("go_inertial", "Go-inertial", -4.0), ("srm_ignition", "SRM ignition", 0.0),
    ("roll_start", "Roll maneuver to flight azimuth", 6.0), ("roll_end", "End roll maneuver", 9.0),
    ("pitch_yaw_start", "Pitch-yaw open-loop steering", 10.0),
    ("load_relief_start", "Start load relief", 25.0),
    ("max_q", "Time at max dynamic pressure", 57.50), ("load_relief_end", "End load relief", 85.0),
    ("stage0_staging", "Stage 0-I staging (1.3 g sense)", 116.895),
    ("stage1_ignition", "Start stage I main engine", 116.975),
    ("srm_separation", "Stage 0-I separation", 125.081),
    ("stage1_guidance_start", "Stage I closed-loop steering", 131.0),
    ("fairing_separation", "Payload fairing separation", 243.365),
    ("stage1_shutdown", "Stage I shutdown, stage II ignition", 310.046),
    ("stage12_separation", "Stage I-II separation", 310.735),
    ("stage2_guidance_start", "Stage II closed-loop steering", 315.0),
    ("stage2_shutdown", "Stage II shutdown", 531.005),
    ("upper_stage_separation", "Stage II-upper-stage separation", 540.095),
]

def nave_sentence(rows):
    """The NAVE row against the finite-difference row of Table 6."""
    n, c = rows["six_dof_nave"], rows["six_dof_central"]
    speed = ["%.1f" % (c[k]["wall_s"] / n[k]["wall_s"]) if n[k]["wall_s"] > 0 else "-"
             for k in ("calm", "wind")]
    return ("- NAVE partials (the paper's last row): %.1f / %.1f lb against %.1f / %.1f lb with central\n"
            "  differences (the paper: 2145.2 against 2138.5 lb with no wind), in %d / %d iterations against\n"
            "  %d / %d and %.1f / %.1f s against %.1f / %.1f s of wall time: %s / %s times faster (the paper:\n"
            "  over four times). Every NAVE Jacobian came from the variational pass (%d / %d points by\n"
            "  differences)."
            % (n["calm"]["margin_lb"], n["wind"]["margin_lb"], c["calm"]["margin_lb"], c["wind"]["margin_lb"],
               n["calm"]["iterations"], n["wind"]["iterations"], c["calm"]["iterations"], c["wind"]["iterations"],
               n["calm"]["wall_s"], n["wind"]["wall_s"], c["calm"]["wall_s"], c["wind"]["wall_s"],
               speed[0], speed[1], n["calm"].get("nave_fallbacks", -1), n["wind"].get("nave_fallbacks", -1)))

def table6_section(t, same_controls_gap):
    """The Table 6 section from `titan-top table6 --json`."""
    rows = {r["key"]: r for r in t["rows"]}

    def fig(v):
        return "-" if v is None else "%.1f" % v

    out = ["", "## Table 6: optimisation performance", "",
           "`titan-top table6` (severe wind for the windy column; SQP with central differences of",
           "steps of 1e-6 of each control's scale, or with the NAVE partials; 2 threads; %.0f s in all" % t["wall_s"],
           "on this machine).",
           "Stage II propellant margin, lb; every figure is a **check** (nothing was tuned to it):", "",
           "| method | no winds | paper | with winds | paper |", "|---|---|---|---|---|"]
    for r in t["rows"]:
        out.append("| %s | %.1f | %s | %.1f | %s |" % (r["name"], r["calm"]["margin_lb"], fig(r["paper_calm_lb"]),
                                                       r["wind"]["margin_lb"], fig(r["paper_wind_lb"])))
    out += ["", "How each ran, and every method's controls flown in 6-DOF against the mission's",
            "constraints (the q-alpha and q-beta limits included; the classical rows are optimised",
            "without them). \"95 %\" is the first iteration whose margin is within 5 % of the gain",
            "from the seed to the result:", "",
            "| method | wind | termination | iterations | trajectories | wall, s | 95 % of the gain at | 6-DOF margin, lb | constraints in 6-DOF |",
            "|---|---|---|---|---|---|---|---|---|"]
    for r in t["rows"]:
        for col, label in (("calm", "none"), ("wind", "severe")):
            c = r[col]
            unmet = ", ".join("%s %.4g (limit %.4g %s)" % (k["name"], k["value"], k.get("upper", k.get("lower", 0.0)), k["unit"])
                              for k in c["constraints_6dof"] if not k["satisfied"]) or "all met"
            if not c["judged_in_6dof"]:
                unmet = "(flown in 6-DOF as the next row)"
            at95 = "-" if c["iteration_95_margin"] < 0 or c["iterations"] == 0 else "%d (%.0f %%)" % (
                c["iteration_95_margin"], 100.0 * c["iteration_95_margin"] / c["iterations"])
            out.append("| %s | %s | %s | %d | %d | %.1f | %s | %s | %s |" % (
                r["name"], label, c["termination"], c["iterations"], c["evaluations"], c["wall_s"], at95,
                "%.1f" % c["margin_6dof_lb"] if c["judged_in_6dof"] else "-", unmet))
    fits = t["classical_fit"]
    out += ["", "The classical flow's transformation (3-DOF attitude into open-loop rates, fitted by",
            "least squares over segments 2-4): largest residual %.2f deg in pitch and %.2f deg in yaw"
            % (fits[0]["max_pitch_error_deg"], fits[0]["max_yaw_error_deg"]),
            "with no wind, %.2f deg and %.2f deg in the severe wind (%d and %d values clamped to their bounds)."
            % (fits[1]["max_pitch_error_deg"], fits[1]["max_yaw_error_deg"], fits[0]["clamped"], fits[1]["clamped"])]
    m = {k: (r["calm"]["margin_lb"], r["wind"]["margin_lb"]) for k, r in rows.items()}
    cl, sim, top6, loads3 = (m["three_dof_classical"], m["six_dof_of_three_dof"], m["six_dof_central"],
                             m["three_dof_loads"])
    out += ["", "What the table shows, and the causes of each gap (no wind / severe wind):", "",
            "- The paper's order at the top holds: the 6-DOF optimisation beats the classical 3-DOF one,",
            "  by %.1f / %.1f lb (paper 19.5 / 60.8 lb), and meets every constraint, the q-alpha, q-beta"
            % (top6[0] - cl[0], top6[1] - cl[1]),
            "  and POI conditions in the severe wind included. It is seeded from the classical",
            "  controls; from the mission's own controls it converges to the same calm optimum",
            "  (TrajectoryOptimisation test: 5,677 lb).",
            "- The 3-DOF optimisation with the q-alpha limits separates the two causes: the constraint",
            "  form accounts for %.1f / %.1f lb (3-DOF with q-alpha limits minus classical 3-DOF), the"
            % (loads3[0] - cl[0], loads3[1] - cl[1]),
            "  model for %.1f / %.1f lb (6-DOF minus 3-DOF, both with the q-alpha limits). The form"
            % (top6[0] - loads3[0], top6[1] - loads3[1]),
            "  dominates because the bundled q-alpha limit (3,300 psf deg, set so that it binds in the",
            "  severe wind with the mission's controls) leaves the calm flight room for about 4.5 deg of",
            "  alpha at max q, and the optimum uses it (q-alpha sits on its limit at both optima): lift in",
            "  stage 0 turns the flight path at less gravity loss. Alpha = beta = 0 forbids that",
            "  outright. The paper's small gains suggest limits that left its calm optimum little alpha.",
            "- The 6-DOF simulation of the classical controls comes out %.1f / %.1f lb *above* the"
            % (sim[0] - cl[0], sim[1] - cl[1]),
            "  classical 3-DOF optimum (the paper: 28.8 / 35.7 lb below), and breaks constraints the",
            "  3-DOF optimisation never saw (the table above). The autopilot's load relief is not ideal:",
            "  the 6-DOF vehicle flies some alpha, which the margin likes for the reason above, and which",
            "  is what breaks max q (and in the wind q-beta and alpha at separation). The 6-DOF effects",
            "  the paper's bias stands for (inertias, cg offsets, the control response) are small here:",
            "  the same controls flown in 3-DOF and 6-DOF differ by %.1f lb (below). The transformation"
            % same_controls_gap,
            "  of the relieved attitude into rates also leaves a residual (the figures above).",
            "- The absolute margins are far above the paper's for every method: the mission's stage I",
            "  burnout aim is a sizing estimate, and every optimum lowers it (the calm 6-DOF optimum: from",
            "  6,559 km to %.1f km, with a radius rate of %.0f m/s against 167 m/s); the payload (15,700 kg) was"
            % (rows["six_dof_central"]["calm"]["x_si"][12] / 1000.0, rows["six_dof_central"]["calm"]["x_si"][13]),
            "  calibrated for the mission's controls to give the paper's 2,100 lb, not for the optimum.",
            "  Calibrating the payload at the optimum (about 1,600 kg more) would put the table on the",
            "  paper's scale; it would move the calibration of Tables 4 and 5, so it is not done yet.",
            "- Convergence: the paper reports about 95 % of the margin within the first 15 % of the",
            "  iterations. Here the 3-DOF optimisations with the q-alpha limits reach 95 % of their gain",
            "  at %d and %d of %d and %d iterations, the 6-DOF ones at %d of %d and %d of %d."
            % (rows["three_dof_loads"]["calm"]["iteration_95_margin"], rows["three_dof_loads"]["wind"]["iteration_95_margin"],
               rows["three_dof_loads"]["calm"]["iterations"], rows["three_dof_loads"]["wind"]["iterations"],
               rows["six_dof_central"]["calm"]["iteration_95_margin"], rows["six_dof_central"]["calm"]["iterations"],
               rows["six_dof_central"]["wind"]["iteration_95_margin"], rows["six_dof_central"]["wind"]["iterations"]),
            nave_sentence(rows)]
    return out, rows

kinds = {
    "stage0_staging": "calibration (SRM tail-off, masses)",
    "stage1_shutdown": "calibration (stage I load and flow)",
    "stage2_shutdown": "calibration (payload)",
    "upper_stage_separation": "follows from stage II shutdown + 9.09 s",
    "stage1_ignition": "input delay after staging", "srm_separation": "input delay after staging",
    "stage12_separation": "input delay after shutdown",
    "max_q": "check (not yet calibrated)", "fairing_separation": "check (not yet calibrated)",
}
L = ["# Validation and calibration against the paper", "",
     "What this project reproduces of the paper's tables, each figure labelled as **calibration** (a",
     "number the bundled data were tuned to reproduce) or a **check** (a result nobody tuned for).",
     "Written by `titan-top dossier` (through `tests/validation/make_validation_md.py`) from `titan-top simulate --json`",
     "(calm wind at 0.5 s and 0.04 s, and the bundled severe wind). The calibration is made on the",
     "3-DOF flight (issue of the mission data); the 6-DOF flight (the default) flies the same",
     "controls. Table 6 below runs the optimiser with finite differences and with the NAVE partials",
     "(their section below).", ""]
if args.quick:
    L += ["**Quick run** (`--quick`): Table 6 with at most %d iterations per optimisation, so its"
          % max_iterations,
          "margins and the statements about them are not those of converged optimisations.", ""]
L += ["## Table 2: curve-fit accuracy", "",
      "`titan-top fit-report`: the bundled SRM table (one motor) replaced by a least-squares cubic",
      "spline with the paper's 44 knots, and the mass properties of every configuration replaced",
      "at load time by polynomials in the gross weight (the mission's own fits, each against its",
      "own table); errors normalised by the table's largest value. The paper's stage I and stage",
      "II thrust rows have no counterpart: the bundled LR87 and LR91 are modelled with constant",
      "vacuum thrust and specific impulse (titan4-public-data.md gives no thrust history for",
      "them), so there is no table to fit. The paper's polynomial sums of squared errors are",
      "negative, so its column is a signed sum there; ours is the sum of squares.", "",
      "| sample data | points | knots | sum of squared errors | % of max. deviation | difference in area under curve, % | kind |",
      "|---|---|---|---|---|---|---|",
      "| paper: Stage 0, SRM thrust | 200+ | 44 | 2.861E-4 | 2.860E-1 | -2.274E-2 | paper |"]
names = {"thrust_vac_N": "Stage 0, SRM vacuum thrust", "flow_kg_s": "Stage 0, SRM propellant flow"}
for column, cells in table2:
    L.append("| %s | %s | %s | %s | %s | %s | check |" % ((names.get(column, column),) + tuple(cells[:5])))
for label, name, paper_cells in (("stage0 x_cg", "Stage 0, x c.g.", ("-2.00E-3", "1.041E-2", "-7.346E-3")),
                                 ("stage0 ixx", "Stage 0, I_xx", ("-7.80E-5", "2.370E+0", "9.489E-2")),
                                 ("stage0 iyz", "Stage 0, I_yz", ("-9.31E-3", "8.391E-1", "3.217E-1"))):
    L.append("| paper: %s (polynomial) | | | %s | %s | %s | paper |" % ((name,) + paper_cells))
    cells = mission_fits[label]
    L.append("| %s (polynomial, degree %d) | %s | %s | %s | %s | %s | check |" % (
        (name, int(cells[1]) - 1) + tuple(cells[:5])))
others = [k for k in mission_fits if "srm" not in k and k not in ("stage0 x_cg", "stage0 ixx", "stage0 iyz")]
worst = max(others, key=lambda k: float(mission_fits[k][3]))
L += ["", "The other %d mass-property polynomials of the four configurations (cg, inertias and"
      % len(others),
      "products of inertia): the largest %% of max. deviation is %s (%s)." % (mission_fits[worst][3], worst)]
L += ["",
     "## Table 4: events (calm wind)", "",
     "| event | paper, 6-DOF TOP (0.5 s) | 6-DOF, RKL3 0.5 s | 6-DOF, RKL3 0.04 s | 3-DOF, RKL3 0.5 s | 3-DOF, RKL3 0.04 s | kind |",
     "|---|---|---|---|---|---|---|"]
for key, label, p in paper:
    L.append("| %s | %.3f | %.3f | %.3f | %.3f | %.3f | %s |" % (label, p, ev6[key], ef6[key], ev[key], ef[key], kinds.get(key, "input time")))
L.append("| (liftoff: thrust exceeds weight) | - | %.3f | %.3f | %.3f | %.3f | check |" % (ev6["liftoff"], ef6["liftoff"], ev["liftoff"], ef["liftoff"]))
pc, pf, p6, pf6 = c["poi"], f["poi"], c6["poi"], f6["poi"]


def poi_row(label, post, top, key, fmt, kind):
    return ("| %s | %s | %s | " + fmt + " | " + fmt + " | " + fmt + " | " + fmt + " | %s |") % (
        label, post, top, p6[key], pf6[key], pc[key], pf[key], kind)


L += ["", "## Table 5: conditions at POI (upper-stage separation)", "",
      "| variable | paper, 6-DOF POST | paper, 6-DOF TOP | 6-DOF, 0.5 s | 6-DOF, 0.04 s | 3-DOF, 0.5 s | 3-DOF, 0.04 s | kind |",
      "|---|---|---|---|---|---|---|---|",
      poi_row("time, s", "540.095", "540.095", "time_s", "%.3f", "follows from stage II shutdown"),
      poi_row("perigee altitude, nmi", "84.550", "84.540", "perigee_alt_nmi", "%.3f", "guidance aim (mission target)"),
      poi_row("apogee altitude, nmi", "118.328", "117.873", "apogee_alt_nmi", "%.3f", "guidance aim (mission target)"),
      poi_row("inclination, deg", "28.62", "28.62", "inclination_deg", "%.3f", "guidance aim"),
      poi_row("argument of perigee, deg", "84.20", "83.98", "arg_perigee_deg", "%.3f", "calibration on 3-DOF (cutoff true anomaly 16.2 deg); 6-DOF a check"),
      poi_row("longitude of ascending node, deg", "30.29", "30.50", "raan_deg", "%.3f", "guidance aim"),
      "", "## The bundled controls: margin and loads", "",
      "| case | paper | 6-DOF | 3-DOF | kind |", "|---|---|---|---|---|",
      "| no winds | about 2,100 lb | %.1f lb | %.1f lb | calibration on 3-DOF (payload 15,700 kg); 6-DOF a check |" % (c6["margin_lb"], c["margin_lb"]),
      "| severe wind, same controls | - | %.1f lb | %.1f lb | check |" % (w6["margin_lb"], w["margin_lb"]),
      "", "Loads of the same flights. In 3-DOF the attitude is the command, so the wind shows in alpha",
      "and beta in full; in 6-DOF the autopilot's load relief turns the vehicle into the wind:", "",
      "| case | max q, psf | max q-alpha, psf deg | max q-beta, psf deg | max alpha, deg | max TVC deflection, deg |", "|---|---|---|---|---|---|",
      "| calm, 6-DOF | %.1f | %.0f | %.0f | %.2f | %.2f |" % (c6["max_q_psf"], c6["max_qalpha_psf_deg"], c6["max_qbeta_psf_deg"], c6["max_alpha_deg"], c6["max_deflection_deg"]),
      "| severe, 6-DOF | %.1f | %.0f | %.0f | %.2f | %.2f |" % (w6["max_q_psf"], w6["max_qalpha_psf_deg"], w6["max_qbeta_psf_deg"], w6["max_alpha_deg"], w6["max_deflection_deg"]),
      "| calm, 3-DOF | %.1f | %.0f | %.0f | - | - |" % (c["max_q_psf"], c["max_qalpha_psf_deg"], c["max_qbeta_psf_deg"]),
      "| severe, 3-DOF | %.1f | %.0f | %.0f | - | - |" % (w["max_q_psf"], w["max_qalpha_psf_deg"], w["max_qbeta_psf_deg"]),
      "", "max alpha is over the flight after 10 s where q is above zero, that is below the",
      "atmosphere's top at 140 km (docs/models.md); above it the angle means nothing for loads.",
      "(Before the top, when q fell off with the 1976 density to 1000 km, the largest values came",
      "in stages I and II at q below 0.01 Pa: 16.4 and 16.5 deg in 6-DOF.)",
      ]
table6_lines, table6_rows = table6_section(table6, c6["margin_lb"] - c["margin_lb"])
L += table6_lines


def partials(model, wind, controls=None, steps=None):
    cmd = [top, "partials", "--json", "--model", model, "--wind", wind]
    if controls:
        cmd += ["--controls", controls]
    if steps:
        cmd += ["--steps", steps]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode not in (0, 1):
        sys.exit("titan-top partials failed: " + run.stderr)
    return json.loads(run.stdout)


# The points of the check (6-DOF): the nominal (the mission's controls, calm), the same controls
# in the severe wind, and the 6-DOF optima in calm and severe wind (data/controls/README.md says
# how those were made). --quick: the two points at the mission's controls and the 3-DOF nominal
# (the three rows tests/validation/dossier_test.py reads), not the optima.
nave_points = [("nominal", "mission's", "calm", "data/winds/calm.csv", None),
               ("severe wind", "mission's", "severe", "data/winds/severe.csv", None),
               ("calm optimum", "6-DOF calm optimum", "calm", "data/winds/calm.csv",
                "data/controls/optimum_6dof_calm.json"),
               ("severe optimum", "6-DOF severe optimum", "severe", "data/winds/severe.csv",
                "data/controls/optimum_6dof_severe.json")]
if args.quick:
    nave_points = nave_points[:2]
# The sweep of the unit test (tests/unit/targeting/nave_partials_test.cc): four steps, since the
# park-orbit semi-major-axis rows scatter by 1e-5 from step to step.
SWEEP = "0.1,0.03,0.01,0.001"
nave_runs = [(name, "6-DOF", controls, wind, partials("6dof", wind_file, file, SWEEP))
             for name, controls, wind, wind_file, file in nave_points]
if args.quick:
    nave_runs.append(("3-DOF nominal", "3-DOF", "mission's", "calm",
                      partials("3dof", "data/winds/calm.csv", None, SWEEP)))
else:
    # The severe optimum lies next to a jump of the flight (see below): the same point with
    # steps below it.
    nave_runs.append(("severe optimum, small steps", "6-DOF", "6-DOF severe optimum", "severe",
                      partials("6dof", "data/winds/severe.csv",
                               "data/controls/optimum_6dof_severe.json", "1e-4,1e-5,1e-6,1e-7")))
    nave_runs.append(("3-DOF nominal", "3-DOF", "mission's", "calm",
                      partials("3dof", "data/winds/calm.csv", None, SWEEP)))
L += ["", "## NAVE partials against central differences (check)", "",
      "`titan-top partials`: the variational pass (forward-mode jets through the same RKL3 stages,",
      "the exact derivative of the discrete map; located event times as the locator found them;",
      "each guidance cycle's solve through the implicit derivative of its fixed point) follows the",
      "whole flight. At a point (its controls, `--controls FILE`) it gives the partials of every",
      "constraint and of the margin with respect to every control: the 12 stage 0 rate controls,",
      "the stage I aim (radius, radius rate) and the stage II cutoff's true anomaly (rows NAVE does",
      "not cover, those of a flight that missed its cutoff, `titan-top jacobian --method nave`",
      "leaves null and lists). Each entry is compared",
      "with central differences of the same problem at relative steps 0.1, 0.03, 0.01 and 0.001 of",
      "the control's scale: it agrees when its best relative difference is below 1e-5, or, where the",
      "differences are noise-limited (tiny cross partials, the guidance's own convergence",
      "tolerance), when it lies within their spread over the steps. The park-orbit rows are",
      "near-cancellations (the guidance steers the orbit onto its target, so the semi-major axis's",
      "partials are about 1e-5 of the position and velocity terms they are made of); the entries",
      "of those rows that meet neither test but agree to 5e-3 are counted apart,",
      "never in the headline figures.", "",
      "Four 6-DOF points: the nominal (the mission's controls, calm), the same controls in the",
      "severe wind, and the 6-DOF optima in calm and in severe wind (`data/controls/`, made by",
      "`titan-top optimize --json`, see its README), all at the steps 0.1, 0.03, 0.01 and 0.001; the",
      "severe optimum once more at the steps 1e-4 to 1e-7, and the 3-DOF nominal.%s" % (
          " **Quick run**: the points at the mission's controls only." if args.quick else ""), "",
      "An entry whose central differences grow tenfold with every tenfold smaller step (as 1/h)",
      "is a difference across a jump of the flight within the step of the point, not a slope:",
      "the guidance's discrete cycles and cutoff step move the margin and the orbit in small",
      "jumps (the comment of `common/targeting/targeting_spec.h`), and an optimum may lie next to",
      "one. At the severe optimum the park-orbit rows and the margin do: at the steps 0.1 to",
      "0.001 their central differences grow as 1/h, and at 1e-4 to 1e-7 they still cross jumps",
      "at the larger steps and are noise-limited at the smaller (the park-orbit partials there",
      "are tiny). Their spread over the steps is then that of the jumps, so \"within the spread\"",
      "says nothing for them, and central differences neither confirm nor refute NAVE on those",
      "rows at that point; the margin agrees to 5e-3 at the small steps. The stage 0 rows, flown",
      "before the guidance starts, agree there as at the other points (all 56 within 1e-5 at the",
      "steps 0.1 to 0.001): the counts by row under each point.", "",
      "| flight | wind | entries | within 1e-5 relative | worst relative | within the spread | disagree | within 5e-3 only (worst) | controls | steps | NAVE (passes x width), s | central differences (trajectories), s |",
      "|---|---|---|---|---|---|---|---|---|---|---|---|"]
for name, label, controls, wind, p in nave_runs:
    L.append("| %s | %s | %d | %d | %.1e | %d | %d | %d (%.1e) | %s | %s | %.3f (%d x %d) | %.3f (%d) |" % (
        label, wind, p["entries"], p["within_relative"], p["worst_relative"], p["within_spread"],
        p["disagree"], p["within_loose"], p["worst_loose"], controls,
        ", ".join("%g" % v for v in p["relative_steps"]), p["nave_s"], p["nave_passes"],
        p["nave_width"], p["central_s"], p["central_trajectories"]))


def agreement(r):
    if r["best_relative"] is not None and r["best_relative"] < 1e-5:
        return "within 1e-5"
    if r["agrees"]:
        return "within the spread"
    return "to 5e-3 only" if r["agrees_loosely"] else "**no**"


def relative(r):
    return math.inf if r["best_relative"] is None else r["best_relative"]


def group_counts(rows):
    groups = [("stage 0 rows", lambda r: not r["constraint"].startswith("poi_") and r["constraint"] != "margin"),
              ("park-orbit rows", lambda r: r["constraint"].startswith("poi_")),
              ("margin", lambda r: r["constraint"] == "margin")]
    out = []
    for label, member in groups:
        g = [r for r in rows if member(r)]
        if not g:
            continue
        out.append("%s %d of %d within 1e-5, %d within 5e-3 (worst %.1e)" % (
            label, sum(relative(r) < 1e-5 for r in g), len(g), sum(relative(r) < 5e-3 for r in g),
            max(relative(r) for r in g)))
    return out


for name, label, controls, wind, p in nave_runs:
    rows = p["rows"]
    apart = [r for r in rows if agreement(r) != "within 1e-5"]
    close = sorted((r for r in rows if agreement(r) == "within 1e-5"), key=relative,
                   reverse=True)[:3]
    L += ["", "### %s: %s, %s controls, %s wind" % (name.capitalize(), label, controls, wind), "",
          "%d of %d entries within 1e-5 relative (worst %.1e), %d within the spread of the central"
          % (p["within_relative"], p["entries"], p["worst_relative"], p["within_spread"]),
          "differences, %d within 5e-3 only (reported apart, worst %.1e), %d disagree. The entries"
          % (p["within_loose"], p["worst_loose"], p["disagree"]),
          "not within 1e-5, then the three worst of those within 1e-5.", "",
          "By row: " + "; ".join(group_counts(rows)) + ".", "",
          "| row | control | NAVE | central (%s) | best relative | spread | agreement |"
          % ", ".join("%g" % v for v in p["relative_steps"]),
          "|---|---|---|---|---|---|---|"]
    for r in sorted(apart, key=relative, reverse=True) + close:
        L.append("| %s | %s | %.6g | %s | %s | %.2g | %s |" % (
            r["constraint"], r["control"], r["nave"], ", ".join("%.6g" % v for v in r["central"]),
            "-" if r["best_relative"] is None else "%.1e" % r["best_relative"], r["spread"],
            agreement(r)))
L += ["", "Timings are wall-clock on the machine that wrote this file (2 threads); the benchmark",
      "figures are in the Benchmarks section below (a full run) and docs/benchmarks.md."]
L += [
      "", "## 6-DOF minus 3-DOF (same controls, calm)", "",
      "| quantity | 6-DOF | 3-DOF | difference |", "|---|---|---|---|",
      "| margin, lb | %.2f | %.2f | %.2f |" % (c6["margin_lb"], c["margin_lb"], c6["margin_lb"] - c["margin_lb"]),
      "| max q, psf | %.2f | %.2f | %.2f |" % (c6["max_q_psf"], c["max_q_psf"], c6["max_q_psf"] - c["max_q_psf"]),
      "| max q-alpha, psf deg | %.1f | %.1f | %.1f |" % (c6["max_qalpha_psf_deg"], c["max_qalpha_psf_deg"], c6["max_qalpha_psf_deg"] - c["max_qalpha_psf_deg"]),
      "| perigee, nmi | %.3f | %.3f | %.3f |" % (p6["perigee_alt_nmi"], pc["perigee_alt_nmi"], p6["perigee_alt_nmi"] - pc["perigee_alt_nmi"]),
      "| apogee, nmi | %.3f | %.3f | %.3f |" % (p6["apogee_alt_nmi"], pc["apogee_alt_nmi"], p6["apogee_alt_nmi"] - pc["apogee_alt_nmi"]),
      "| argument of perigee, deg | %.3f | %.3f | %.3f |" % (p6["arg_perigee_deg"], pc["arg_perigee_deg"], p6["arg_perigee_deg"] - pc["arg_perigee_deg"]),
      "| stage II shutdown, s | %.3f | %.3f | %.3f |" % (ev6["stage2_shutdown"], ev["stage2_shutdown"], ev6["stage2_shutdown"] - ev["stage2_shutdown"]),
      "",
      "Causes: in 6-DOF the attitude lags its command (the autopilot's poles at 1-2 rad/s), the",
      "engines deflect to trim the lateral cg offsets and the SRM tail-off mismatch, and the",
      "vehicle must rotate at the guidance hand-overs (at 131 s by about 2 deg, at 315 s by about",
      "15 deg, flown at a few deg/s) where the 3-DOF attitude jumps. The guidance re-solves from the",
      "flown state every second and absorbs most of it before the freeze 8 s before cutoff; what",
      "is left shows in the argument of perigee (the orbit is nearly circular, so it is sensitive",
      "to the flight-path angle at cutoff: 1 m/s of radial velocity moves it by about 1.6 deg).",
      "", "## 6-DOF integration accuracy (check)", "",
      "The paper's claim for its 6-DOF TOP: a 0.5 s step as accurate as POST at 0.04 s.", "",
      "| quantity | RKL3 0.5 s | RKL3 0.04 s | CVODES | goal |", "|---|---|---|---|---|",
      "| margin, lb | %.3f | %.3f | %.3f | 0.5 s within 1 lb |" % (c6["margin_lb"], f6["margin_lb"], cv6["margin_lb"]),
      "| largest event-time difference from CVODES, s | %.4f | %.4f | 0 | 0.01 s |" % (max(abs(ev6[k] - ecv6[k]) for k in ecv6), max(abs(ef6[k] - ecv6[k]) for k in ecv6)),
      "| max q-alpha, psf deg | %.2f | %.2f | %.2f | within 0.5 %% |" % (c6["max_qalpha_psf_deg"], f6["max_qalpha_psf_deg"], cv6["max_qalpha_psf_deg"]),
      "| steps | %d | %d | %d | |" % (c6["steps"], f6["steps"], cv6["steps"]),
      "",
      "Time histories, 0.5 s against 0.04 s (the 0.04 s history interpolated linearly at the",
      "0.5 s step ends), largest difference as a percentage of the 0.5 s flight's peak:", "",
      "| quantity | stage 0 (1-131 s) | whole flight | peak over stage 0 | goal |", "|---|---|---|---|---|",
      "| angle of attack | %.3f %% | %.3f %% | %.3f deg | 1 %% (the paper: under 0.1 %%) |" % (alpha_pct, alpha_pct_all, alpha_peak),
      "| body pitch rate | %.3f %% | %.3f %% | %.3f deg/s | 1 %% (the paper: under 0.1 %%) |" % (rate_pct, rate_pct_all, rate_peak),
      "",
      "Over the whole flight the pitch-rate peak (%.2f deg/s) is the rotation at the stage II" % rate_peak_all,
      "hand-over, a transient on the attitude-error limit whose exact course depends on the step;",
      "stage 0, where the loads are, is the paper's comparison (its Figs. 5 and 6).",
      "Third-order convergence at 1, 0.5 and 0.25 s shows on the open-loop part of the flight (the",
      "guidance nulls the integration error in the margin, see the 3-DOF section): the unit test",
      "Flight6Dof.Rkl3ConvergesAtThirdOrder measures the 6-DOF position at 131 s converging with",
      "observed order 3.20 (differences 0.59 m, then 0.064 m) and the attitude quaternion with 3.14.",
      "", "## 3-DOF integration step (check)", "",
      "Same controls, steps landing on every event, guidance cycle and SRM spline break point;",
      "the reference is CVODES (Adams, rtol 1e-10, atol 1e-8, internal step at most 0.25 s):",
      "", "| integrator | margin, lb | stage II shutdown, s | largest event-time difference from CVODES, s | steps |",
      "|---|---|---|---|---|"]
ecv = {x["name"]: x["time_s"] for x in cv["events"]}
for name, r in (("RKL3 1.0 s", one), ("RKL3 0.5 s", c), ("RKL3 0.25 s", quarter), ("RKL3 0.04 s", f), ("CVODES", cv)):
    e = {x["name"]: x["time_s"] for x in r["events"]}
    worst = max(abs(e[k] - ecv[k]) for k in ecv)
    L.append("| %s | %.3f | %.4f | %.4f | %d |" % (name, r["margin_lb"], e["stage2_shutdown"], worst, r["steps"]))
L += ["", "RKL3 at 0.5 s against CVODES: %.3f lb of margin and %.4f s of cutoff time apart (goal: 1 lb"
      % (c["margin_lb"] - cv["margin_lb"], ev["stage2_shutdown"] - ecv["stage2_shutdown"]),
      "and 0.01 s; guarded by the unit test Flight3Dof.HalfSecondRkl3AgreesWithTheCvodesReference).",
      "", "## Convergence with the step (check)", "",
      "The closed-loop guidance steers every flight to the same orbit, so the integration error",
      "hardly reaches the margin:", "",
      "| wind | m(1 s), lb | m(0.5 s), lb | m(0.25 s), lb | m(0.125 s), lb |", "|---|---|---|---|---|",
      "| calm | %.4f | %.4f | %.4f | %.4f |" % (one["margin_lb"], c["margin_lb"], quarter["margin_lb"], eighth["margin_lb"]),
      "| severe | - | %.4f | %.4f | %.4f |" % (w_half["margin_lb"], w_quarter["margin_lb"], w_eighth["margin_lb"]),
      "",
      "At this level (thousandths of a pound) the effects of second order in the step (the",
      "guidance's re-solves, the kinks of the C1 interpolants) are as large as the method's own",
      "error, and no order can be read from the margin. The order shows on the open-loop stage 0",
      "flight: the unit test Flight3Dof.Rkl3ConvergesAtThirdOrder halves the step from 1 s and",
      "measures the position at 131 s (the hand-over to guidance) converging with observed order",
      "3.16 (calm) and 2.99 (severe), differences 0.72 m then 0.081 m (calm); it checks 3 +- 0.4.",
      "The margins' limit lies %.3f lb from CVODES: where the SRM knots lie closer than the step"
      % (eighth["margin_lb"] - cv["margin_lb"]),
      "(build-up and tail-off) RKL3 integrates the knot intervals at every nominal step, and only",
      "steps below about 0.1 s subdivide those.",
      "",
      "The norm stabilisation of the commanded quaternion has the pole -2k. Its gain defaults to",
      "k = min(1 /s, 0.5 / h) (|lambda| h <= 1), 1 /s with CVODES; with k = 1 /s fixed, a 1.5 s step",
      "lay outside the RKL3 stability region and the flight diverged (test",
      "Flight3Dof.LongStepsStayStable).",
      "", "## Not calibrated: max q time and fairing separation", "",
      "max q comes at %.1f s (paper 57.5 s) and the fairing separates at %.1f s (paper 243.4 s)."
      % (ev["max_q"], ev["fairing_separation"]),
      "The calibration targets (staging, stage I and II shutdown, POI) are met; these two are not,",
      "and the 6-DOF flights below show what the stage 0 pitch program does to them. Each row flies",
      "the bundled mission (payload, stage I aim) with another pitch-over kick over 10-25 s,",
      "followed by rates and angular accelerations fitted (least squares) to keep the angle of",
      "attack near zero over 25-131 s; the hand-over error is the 6-DOF pitch attitude error just",
      "after stage I guidance starts at 131 s (the jump from the open-loop attitude to the",
      "guidance's first command):", "",
      "| kick, deg/s | max q time, s | max q, psf | max q-alpha, psf deg | fairing separation, s | altitude at 131 s, km | hand-over pitch error, deg | margin |",
      "|---|---|---|---|---|---|---|---|"]
for row in scan_rows:
    L.append("| %.2f | %.2f | %.0f | %.0f | %.1f | %.1f | %.1f | %s |" % row)
L += ["", "The bundled program (kick 0.686 deg/s, the 0.70 row scaled by 0.98) is the one whose",
      "hand-over is continuous: the stage I guidance then continues the stage 0 attitude, and the",
      "margin is near its best for this payload. Stronger kicks fly lower, so max q comes later",
      "and the fairing (1135 W/m^2 free-molecular criterion) separates later, but the guidance",
      "must then pitch the vehicle up by tens of degrees at 131 s and the flight loses the orbit",
      "or most of its margin; max q also depends on the SRM thrust against the vehicle mass, and",
      "the UA1207 thrust trace is not public. The criterion is kept (it is physical) and the",
      "differences are stated; the optimiser (Table 1 controls) reshapes stage 0 later."]


def machine():
    """The processor, its cores, the kernel and the load average of the machine."""
    model = "unknown processor"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    u = os.uname()
    return "%s, %d cores, %s %s (%s)" % (model, os.cpu_count() or 0, u.sysname, u.release, u.machine)


if args.bench and not args.quick:
    # One run each of the flight, Jacobian and optimisation benchmarks (docs/benchmarks.md says
    # what each measures); the load average before and after says how busy the machine was.
    load_before = os.getloadavg()
    run = subprocess.run([os.path.abspath(args.bench), "--benchmark_format=json",
                          "--benchmark_filter=BM_Trajectory(3|6)Dof$|"
                          "BM_JacobianCentral/1|BM_JacobianNave/1|BM_JacobianNaveStage0/1|"
                          "BM_JacobianCentralStage0/1|BM_Optimize6DofSevere(Central|Nave)/1"],
                         capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit("titan-bench failed: %s" % run.stderr)
    load_after = os.getloadavg()
    bench = json.loads(run.stdout)
    L += ["", "## Benchmarks", "",
          "`titan-bench` (Google Benchmark; what each measures: docs/benchmarks.md), one thread, one",
          "run each, on %s; load average %.2f before and %.2f after." % (machine(), load_before[0], load_after[0]), "",
          "| benchmark | wall | CPU | counters |", "|---|---|---|---|"]
    for b in bench["benchmarks"]:
        unit = b.get("time_unit", "ns")
        counters = ", ".join("%s %s" % (k, ("%.6g" % v) if isinstance(v, float) else v)
                             for k, v in sorted(b.items())
                             if k in ("trajectories", "passes", "evaluations", "jacobians",
                                      "fallbacks", "margin_lb", "steps"))
        if "per_step_ns" in b:  # a rate counter, inverted: seconds per step in the JSON
            counters += ", %.3g us per step" % (b["per_step_ns"] * 1e6)
        name = b["name"].replace("/iterations:1", "").replace("/real_time", "")
        L.append("| `%s` | %.4g %s | %.4g %s | %s |" % (name, b["real_time"], unit, b["cpu_time"], unit,
                                                      counters))
open(out_path, "w").write("\n".join(L) + "\n")
