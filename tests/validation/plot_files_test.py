#!/usr/bin/env python3
"""ctest plot_from_files: the plot commands draw figures from files that titan-top simulate
and titan-client write (no server), as valid PNG and SVG: alpha and pitch-rate from two
`titan-top simulate --history` CSVs, loads with given limits, convergence from titan-client's
progress lines and an iteration CSV, alpha from a titan-client history CSV.

Usage: plot_files_test.py TITAN_TOP PLOTTER  (PLOTTER: titan-client, or titan-top without the
service)
"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from figure_check import check_figure  # noqa: E402

top, plotter = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
data = os.path.join(here, "data")
tmp = tempfile.mkdtemp(prefix="titan-plot-test-")
problems = []


def run(*argv):
    r = subprocess.run(list(argv), capture_output=True, text=True)
    if r.returncode != 0:
        problems.append("%s exited with %d: %s" % (" ".join(argv), r.returncode, r.stderr.strip()))
    return r


try:
    h05, h1 = os.path.join(tmp, "h05.csv"), os.path.join(tmp, "h1.csv")
    run(top, "simulate", "--history", h05)
    run(top, "simulate", "--step", "1.0", "--history", h1)
    iterations = os.path.join(tmp, "iterations.csv")
    with open(iterations, "w") as f:
        f.write("# an iteration history in the dossier's format\n"
                "iteration,margin_lb,max_violation,evaluations,elapsed_s\n"
                "0,2155.8,0.5,29,0.8\n1,3100.2,0.02,58,1.6\n2,3500.0,0,87,2.4\n")
    # A result JSON in the form of `titan-client --out` (client/result_report.cc ResultJson)
    # with its history rows, made from the 0.5 s flight's CSV.
    result_json = os.path.join(tmp, "result.json")
    with open(h05) as f:
        rows = list(csv.DictReader(f))
    history = [{"t_s": float(r["time_s"]), "altitude_m": float(r["altitude_m"]),
                "mach": float(r["mach"]), "q_pa": float(r["q_Pa"]),
                "alpha_deg": float(r["alpha_deg"]), "beta_deg": float(r["beta_deg"]),
                "thrust_n": float(r["thrust_N"]), "mass_kg": float(r["mass_kg"])}
               for r in rows[::4]] if rows else []
    with open(result_json, "w") as f:
        json.dump({"status": "SIMULATED", "model": "6dof", "history": history}, f)
    cases = [
        ("alpha", ["RKL3 0.5 s=" + h05, "RKL3 1 s=" + h1]),
        ("pitch-rate", ["RKL3 0.5 s=" + h05, "RKL3 1 s=" + h1, "--t-end", "200"]),
        ("loads", [h05, "--qalpha-limit", "3300", "--qbeta-limit", "1450", "--load-relief", "25,85"]),
        ("convergence", ["finite differences=" + os.path.join(data, "client_progress.jsonl"),
                         "dossier CSV=" + iterations]),
        ("alpha", [os.path.join(data, "client_history.csv"), "--t-end", "20"]),
        ("loads", ["result JSON=" + result_json, "--qalpha-limit", "3300"]),
    ]
    for n, (kind, args) in enumerate(cases):
        stem = os.path.join(tmp, "%d-%s" % (n, kind))
        r = run(plotter, "plot", kind, "--out", stem, *args)
        if r.returncode == 0:
            problems.extend(check_figure(stem))
            if r.stdout.split() != [stem + ".png", stem + ".svg"]:
                problems.append("plot %s printed %r, not the two files" % (kind, r.stdout))
    # --format svg writes the SVG only.
    stem = os.path.join(tmp, "svg-only")
    if run(plotter, "plot", "alpha", h05, "--format", "svg", "--out", stem).returncode == 0:
        if os.path.exists(stem + ".png") or not os.path.exists(stem + ".svg"):
            problems.append("--format svg: wrote %s" % sorted(os.listdir(tmp)))
    for p in problems:
        print("FAIL: " + p)
    sys.exit(1 if problems else 0)
finally:
    shutil.rmtree(tmp, ignore_errors=True)
