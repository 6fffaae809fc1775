#!/usr/bin/python3
"""The report: diff tables, assumptions, cost and figures of every result, and regressions against a baseline.

    /usr/bin/python3 reports/report.py RESULTS_DIR --out REPORT_DIR [--baseline OLD_RESULTS_DIR]

writes REPORT_DIR/index.html and REPORT_DIR/report.md, with the figures as PNG files beside them.
Exit status: 0, or 1 when --baseline was given and regressions were found, or 2 for bad arguments.
"""

import argparse
import sys
from pathlib import Path

import compare
import content
import render_html
import render_md
from results import References, load_results

DEFAULT_REFERENCE = Path(__file__).resolve().parent.parent / "reference"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results", type=Path, help="folder of result files (<case>.<tier>[.<label>].json)")
    ap.add_argument("--out", type=Path, required=True, help="folder for index.html, report.md and the figures")
    ap.add_argument("--baseline", type=Path, help="an older folder of result files to look for regressions against")
    ap.add_argument("--reference", type=Path, default=DEFAULT_REFERENCE, help="the reference directory (or one file): the paper's numbers and the literature's")
    args = ap.parse_args(argv)
    for d in (args.results, args.baseline):
        if d is not None and not d.is_dir():
            ap.error(f"{d} is not a folder")
    results = load_results(args.results)
    findings = compare.regressions(load_results(args.baseline), results) if args.baseline else []
    args.out.mkdir(parents=True, exist_ok=True)
    report = content.build(results, References(args.reference), args.out, args.results, findings, args.baseline)
    (args.out / "index.html").write_text(render_html.render(report), encoding="utf-8")
    (args.out / "report.md").write_text(render_md.render(report), encoding="utf-8")
    print(f"report: {args.out / 'index.html'}, {args.out / 'report.md'}: {len(results)} results"
          + (f", {len(findings)} regression(s) against {args.baseline}" if args.baseline else ""))
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
