#!/usr/bin/env python3
"""ctest dossier_quick: `titan-top dossier --quick --out TMP` writes the validation report
with every table (2, 4, 5, 6) present and filled, and every figure as a valid PNG and SVG.

Usage: dossier_test.py TITAN_TOP
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figure_check import check_figure  # noqa: E402

FIGURES = ["fig2-srm-thrust-fit", "fig4-wind-profile", "fig5-angle-of-attack",
           "fig6-body-pitch-rate", "loads-qalpha-qbeta", "convergence-history"]
TABLES = ["## Table 2: curve-fit accuracy", "## Table 4: events", "## Table 5: conditions at POI",
          "## NAVE partials against central differences",
          "## Table 6: optimisation performance"]

top = os.path.abspath(sys.argv[1])
out = tempfile.mkdtemp(prefix="titan-dossier-test-")
try:
    start = time.monotonic()
    run = subprocess.run([top, "dossier", "--quick", "--out", out], capture_output=True, text=True)
    elapsed = time.monotonic() - start
    sys.stdout.write(run.stdout)
    sys.stderr.write(run.stderr[-4000:])
    print("dossier --quick: exit %d after %.1f s" % (run.returncode, elapsed))
    problems = []
    if run.returncode != 0:
        problems.append("titan-top dossier --quick exited with %d" % run.returncode)
    report = os.path.join(out, "validation.md")
    text = open(report).read() if os.path.isfile(report) else ""
    if not text:
        problems.append("%s: missing or empty" % report)
    for heading in TABLES:
        at = text.find(heading)
        if at < 0:
            problems.append("report: no section '%s'" % heading)
            continue
        # The section's first table: a header, a rule and at least one row of figures.
        section = text[at:text.find("\n## ", at + 1) if text.find("\n## ", at + 1) > 0 else len(text)]
        rows = [l for l in section.splitlines() if l.startswith("|") and not l.startswith("|---")]
        numbers = [l for l in rows[1:] if re.search(r"\| -?[0-9]+(\.[0-9]+)?(E[-+][0-9]+)? ", l)]
        if len(rows) < 2 or not numbers:
            problems.append("report: section '%s' has no table rows with figures" % heading)
    nave = re.findall(r"^\| (6-DOF|3-DOF) \| (calm|severe) \| ([0-9]+) \| ([0-9]+) \| [^|]+ \| ([0-9]+) \| ([0-9]+) \|",
                      text, re.M)
    if len(nave) != 3:
        problems.append("report: the NAVE section does not have its three rows")
    for row in nave:
        if int(row[2]) == 0 or row[5] != "0":
            problems.append("report: NAVE partials, %s %s: %s entries, %s disagree" % (row[0], row[1], row[2], row[5]))
    if not re.search(r"^\| Six-DOF TOP, NAVE partials \| -?[0-9]+\.[0-9] \| 2145\.2 \| -?[0-9]+\.[0-9] \|", text, re.M):
        problems.append("report: Table 6 has no NAVE row with margins")
    if not re.search(r"^\| Stage 0, I_yz \(polynomial, degree [0-9]+\) \| [0-9]+ \| [0-9]+ \| [0-9.E+-]+ \|", text, re.M):
        problems.append("report: Table 2 has no polynomial row with figures")
    if "## Figures" not in text:
        problems.append("report: no Figures section")
    for stem in FIGURES:
        if "figures/%s.svg" % stem not in text:
            problems.append("report: does not show %s" % stem)
        problems += check_figure(os.path.join(out, "figures", stem))
    for name in ("convergence-finite-differences.csv", "convergence-nave.csv"):
        csv_path = os.path.join(out, "figures", name)
        if not os.path.isfile(csv_path) or "iteration,margin_lb,max_violation" not in open(csv_path).read():
            problems.append("%s: missing or without its header" % csv_path)
        elif len(open(csv_path).read().splitlines()) < 3:
            problems.append("%s: fewer than two iterations" % csv_path)
    for p in problems:
        print("FAIL: " + p)
    sys.exit(1 if problems else 0)
finally:
    shutil.rmtree(out, ignore_errors=True)
