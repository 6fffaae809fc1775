"""What the report says: the blocks of each section, built from the result sets."""

import math
import re
from collections import Counter
from datetime import datetime, timezone
from pathlib import Path

import accuracy
import compare
import figures
import peer
import plotting
from blocks import Heading, Image, Link, Para, Report, Table
from names import axis_label, difference, is_number, number, seconds, settings
from results import STATUSES, checked_at

COUNT_LABELS = {"PASS": "passed", "CALIBRATED": "calibrated (a parameter was chosen from that number)",
                "FAIL": "failed", "XFAIL": "expected failures (XFAIL)",
                "XPASS": "unexpected passes (XPASS, count as failures)", "SKIP": "skipped", "ERROR": "errors"}
MAX_ROWS = 200  # longer lists of regressions are cut, with a note saying how many were left out


def anchor(result):
    return "result-" + result.name.replace(".", "-")


def summary_counts(results):
    """{label: value} of the summary table, in order."""
    statuses = Counter(c.get("status") for r in results for c in r.checks)
    counts = {"cases": len({r.case for r in results}), "result files": len(results),
              "checks": sum(statuses.values())}
    counts.update({label: statuses[s] for s, label in COUNT_LABELS.items()})
    counts["runs that errored"] = sum(r.status == "ERROR" for r in results)
    counts["total wall time"] = seconds(sum(r.cost.get("wall_s") or 0 for r in results))
    counts["total steps"] = sum(r.cost.get("steps") or 0 for r in results)
    return counts


def _statuses(checks):
    """'19 PASS, 2 SKIP' in the order of STATUSES."""
    counts = Counter(c.get("status") for c in checks)
    return ", ".join(f"{counts[s]} {s}" for s in STATUSES if counts[s]) or "none"


def summary(results):
    rows = [[k, str(v)] for k, v in summary_counts(results).items()]
    return [Heading("Summary"), Table(["", "count"], rows, id="summary")]


SCORE_COLUMNS = {"reproduced": ("PASS",), "calibrated": ("CALIBRATED",), "xfail": ("XFAIL",),
                 "failed": ("FAIL", "XPASS", "ERROR"), "not run": ("SKIP",), "proxy": ()}


def score_rows(results, refs, variant=None):
    """{paper table: Counter of SCORE_COLUMNS} over the checks against the paper's own numbers in
    the results without a label (a labelled result is a model change: its own section compares it),
    under the default model (variant None) or the named variant (a check's model setting)."""
    rows = {}
    for table, c in _paper_checks(results, refs):
        if c.get("variant") != variant:
            continue
        column = next(k for k, v in SCORE_COLUMNS.items() if c.get("status") in v)
        if c.get("proxy") and column != "not run":
            column = "proxy"
        rows.setdefault(table, Counter())[column] += 1
    return rows


def _paper_checks(results, refs):
    """(table, check) for every check against a number of the paper in the results without a label."""
    for r in results:
        if r.label:
            continue
        for c in r.checks:
            name = c.get("reference_name", "")
            if refs.table(name) and not name.startswith("espresso."):
                yield refs.table(name), c


def sign_test_p(n_high, n_low):
    """Two-sided sign test: the chance of a split at least this uneven when high and low are even odds."""
    n, k = n_high + n_low, max(n_high, n_low)
    return min(1.0, 2 * sum(math.comb(n, i) for i in range(k, n + 1)) / 2 ** n) if n else 1.0


BIAS_MIN_ROWS, BIAS_P = 5, 0.05


def biases(results, refs):
    """[(table, rows, high, low, smallest and largest deviation, p)] for every paper table whose checked
    rows deviate one way more often than chance allows (sign test, p < BIAS_P over at least BIAS_MIN_ROWS)."""
    dev = {}
    for table, c in _paper_checks(results, refs):
        m, ref = c.get("measured"), c.get("reference")
        # Only a reference the check matches (a tolerance about it), not one that is a bound ("below twice").
        matched = any(c.get(k) is not None for k in ("rel", "abs", "n_sigma"))
        if matched and is_number(m) and is_number(ref) and ref and m != ref and c.get("status") != "SKIP":
            dev.setdefault(table, []).append(m / ref - 1)
    out = []
    for table, d in sorted(dev.items()):
        high, low = sum(x > 0 for x in d), sum(x < 0 for x in d)
        p = sign_test_p(high, low)
        if len(d) >= BIAS_MIN_ROWS and p < BIAS_P:
            out.append((table, len(d), high, low, min(d), max(d), p))
    return out


def _bias_section(results, refs):
    found = biases(results, refs)
    if not found:
        return [Para(f"No table's rows deviate one way beyond chance (sign test, p < {BIAS_P:g}, "
                     f"at least {BIAS_MIN_ROWS} rows).", "note")]
    rows = [[t, str(n), str(h), str(lo), f"{100 * a:+.1f}% to {100 * b:+.1f}%", f"{p:.2g}"]
            for t, n, h, lo, a, b, p in found]
    return [Para("A bias is a finding: in these tables the rows deviate from the paper one way more often than "
                 "chance allows, so their passes are one systematic offset inside the tolerance, not independent "
                 "agreements.", "bad"),
            Table(["paper", "rows", "high", "low", "deviation", "p (sign test)"], rows, id="biases")]


def variants(results, refs):
    """The model variants the paper checks name, sorted."""
    return sorted({c["variant"] for _, c in _paper_checks(results, refs) if c.get("variant")})


def _score_table(results, refs, variant):
    rows = score_rows(results, refs, variant)
    body = [[table] + [str(rows[table][k]) for k in SCORE_COLUMNS] for table in sorted(rows)]
    total = sum(rows.values(), Counter())
    body.append(["all"] + [str(total[k]) for k in SCORE_COLUMNS])
    return Table(["paper"] + list(SCORE_COLUMNS), body, id=score_id(variant))


def score_id(variant):
    """The score table's HTML id: 'score', or 'score-' and the variant in letters, digits and dashes."""
    return "score" if variant is None else "score-" + re.sub(r"[^a-z0-9]+", "-", variant.lower()).strip("-")


def score(results, refs):
    per_variant = []
    for v in variants(results, refs):
        per_variant += [Para(f"Variant: {v}.", "note"), _score_table(results, refs, v)]
    return [Heading("Score against the paper"),
            Para("Each check against a number of the paper, by the table (figure or section) it comes from, in the "
                 "results without a label. Reproduced: within its tolerance. Calibrated: within tolerance, but a "
                 "parameter was chosen to land on that very number (the case's assumed calibrated_from), so it "
                 "reproduces nothing. XFAIL: a known miss, its cause in the check. Not run: no point of this tier. "
                 "Proxy: a check that ran on a point that is not the paper's experiment (the check says how), "
                 "whatever its status.",
                 "note"),
            Para("Under the default model: the paper's Table A4 and the group's friction rule.", "note"),
            _score_table(results, refs, None),
            Para("The checks whose point needs a model setting that is not the paper's default, scored apart, "
                 "one table per variant." if per_variant else "No check needs a setting beyond the default "
                 "model.", "note"),
            *per_variant, *_bias_section(results, refs)]


def cases(results):
    rows = [[Link(r.name, anchor(r)), r.data.get("title", ""), r.status, _statuses(r.checks),
             seconds(r.cost.get("wall_s"))] for r in results]
    return [Heading("Cases"), Table(["result", "reproduces", "status", "checks", "wall time"], rows, id="overview")]


def _row_of(f):
    change = difference(f.new, f.old) if is_number(f.new) and is_number(f.old) else ""
    return [f.result, f.kind, f.what, settings(f.at), number(f.old), number(f.new), change, f.limit]


def regressions(findings, baseline_dir):
    out = [Heading("Regressions")]
    if baseline_dir is None:
        return out + [Para("No baseline given, so nothing was compared (report.py ... --baseline OLD_RESULTS_DIR).",
                           "note")]
    out.append(Para(f"Against the baseline {baseline_dir}: a measured value is flagged when it moved by more than "
                    f"{compare.TOLERANCE_FRACTION:g} of its check's tolerance ({compare.UNCHECKED_REL:g} relative "
                    f"when no check covers it), a check when its status flipped, a result when its wall time grew "
                    f"by more than {compare.COST_GROWTH:.0%} (from at least {compare.COST_FLOOR_S:g} s).", "note"))
    if not findings:
        return out + [Para("None: every result agrees with the baseline.", "good")]
    out.append(Para(f"{len(findings)} regression(s).", "bad"))
    rows = [_row_of(f) for f in findings[:MAX_ROWS]]
    out.append(Table(["result", "kind", "what", "at", "old", "new", "change", "threshold"], rows, id="regressions"))
    if len(findings) > MAX_ROWS:
        out.append(Para(f"... and {len(findings) - MAX_ROWS} more.", "note"))
    return out


def model_changes(results):
    out = [Heading("Model changes")]
    pairs = compare.variants(results)
    if not pairs:
        return out + [Para("No labelled variants among the results (cytosol run ... --label NAME).", "note")]
    out.append(Para(f"Each measure of a variant against its base, at the point where it moved most; flagged when it "
                    f"moved by more than {compare.MODEL_CHANGE_FRACTION:g} of the check tolerance "
                    f"({compare.UNCHECKED_REL:g} relative when unchecked).", "note"))
    for label, rows in compare.catalogue_rows(results).items():
        out += [Heading(f"{label} across the catalogue", 3),
                Table(["result", label, "measures moved", "checks flipped", "status"],
                      [_catalogue_row(base, variant, missing) for base, variant, missing in rows],
                      id=f"catalogue-{label}")]
    for base, variant in pairs:
        rows = [[m.measure, settings(m.at), number(m.old), number(m.new), difference(m.new, m.old),
                 f"{m.limit:.3g}", f"{n} of {total}", "moved" if n else ""]
                for m, n, total in compare.worst_by_measure(compare.variant_moves(base, variant))]
        out += [Heading(f"{variant.label}: {variant.name} against {base.name}", 3),
                Para(f"Overrides: {settings(variant.data.get('overrides', {})) or 'none'}."),
                Table(["measure", "at", "base", variant.label, "difference", "threshold", "points moved", ""], rows,
                      id=f"variant-{variant.name}")]
    return out


def _catalogue_row(base, variant, missing):
    if variant is None:
        why = f"not run: no {', '.join(missing)} in its protocol" if missing else "no variant result"
        return [base.name, why, "–", "–", base.status]
    moved = compare.variant_moves(base, variant)
    flipped = compare.variant_flips(base, variant)
    measures = {m.measure for m in moved}
    return [base.name, variant.name, f"{len({m.measure for m in moved if m.flagged})} of {len(measures)}",
            ", ".join(dict.fromkeys(flipped)) or "none",
            base.status if base.status == variant.status else f"{base.status} → {variant.status}"]


def _paper(c):
    if c.get("reference") is not None:
        return number(c["reference"])
    return f"[{number(c['bounds'][0])}, {number(c['bounds'][1])}]" if c.get("bounds") else "–"


def _difference(c):
    m, ref, bounds = c.get("measured"), c.get("reference"), c.get("bounds")
    if is_number(ref):
        return difference(m, ref)
    if bounds and is_number(m):
        return "inside" if bounds[0] <= m <= bounds[1] else difference(m, bounds[0] if m < bounds[0] else bounds[1])
    return "–"


def _tolerance(c):
    # A tolerance on the effect shows as that, with the null it is measured from.
    effect = f"{number(c['rel_effect'])} of the effect (abs {number(c.get('abs'))})" if c.get("rel_effect") else ""
    abs_part = f"abs {number(c['abs'])}" if c.get("abs") and not effect else ""
    null = f"null {number(c['null'])}" if is_number(c.get("null")) else ""
    parts = [effect, f"rel {number(c['rel'])}" if c.get("rel") else "", abs_part,
             f"{number(c['n_sigma'])} σ" if c.get("n_sigma") else "",
             f"bounds [{number(c['bounds'][0])}, {number(c['bounds'][1])}]" if c.get("bounds") else ""]
    tolerance = " + ".join(p for p in parts if p) or "–"
    return f"{tolerance}; {null}" if null else tolerance


FINDINGS = Path(__file__).resolve().parent.parent / "docs" / "findings"


def _finding(entry):
    return f"Measured: docs/findings/{entry['finding']}." if entry.get("finding") else ""


def checks_table(result, refs):
    rows = []
    for c, at in checked_at(result):
        name = c.get("reference_name", "")
        source = f"{name} ({refs.where(name)})" if name and refs.where(name) else name
        why = " ".join(x for x in (c.get("why", ""), f"XFAIL: {c['xfail']}." if c.get("xfail") else "",
                                   f"({c['detail']})" if c.get("detail") else "", _finding(c)) if x)
        rows.append([c.get("name", c.get("measure", "")), settings(compare.shown_at(result, at)),
                     number(c.get("measured")), _paper(c), c.get("unit", ""), _difference(c), _tolerance(c),
                     c.get("status", ""), source, why])
    headers = ["check", "at", "measured", "paper", "unit", "difference", "tolerance", "status", "reference", "why"]
    return Table(headers, rows, id=f"checks-{result.name}")


def cost_table(result):
    cost = result.cost
    wall = cost.get("wall_s") or 0
    rows = [["wall time", seconds(cost.get("wall_s"))], ["steps", number(cost.get("steps"))],
            ["MLUPS", number(cost.get("mlups"), 3)], ["points", str(len(result.points))]]
    for effect, s in sorted((cost.get("by_effect_s") or {}).items(), key=lambda kv: -kv[1]):
        rows.append([f"time in {effect}", seconds(s) + (f" ({100 * s / wall:.0f}%)" if wall else "")])
    return Table(["", "value"], rows)


def result_section(result, refs, out_dir):
    d = result.data
    out = [Heading(f"{result.name}: {d.get('title', '')}", 2, anchor(result)),
           Para(f"Reproduces: {d.get('source', 'no source given')}. Protocol {d.get('protocol', '?')}, effects "
                f"{', '.join(d.get('effects', []))}; tier {result.tier}; commit {d.get('commit', '?')}, "
                f"{d.get('date', '?')}."),
           Para(f"Status: {result.status}.", "good" if result.status == "PASS" else "bad")]
    if (FINDINGS / f"{result.name}.md").exists():
        out.append(Para(f"What was measured to set its checks and assumptions, with the commands: "
                        f"docs/findings/{result.name}.md.", "note"))
    if d.get("overrides"):
        out.append(Para(f"Overrides: {settings(d['overrides'])}.", "note"))
    if d.get("error"):
        out.append(Para(d["error"], "bad"))
    out += [Heading("Checks against the paper", 3), checks_table(result, refs), Heading("Assumptions", 3)]
    assumed = [[a.get("key", ""), number(a.get("value")), " ".join(x for x in (a.get("why", ""), _finding(a)) if x)]
               for a in d.get("assumed", [])]
    out.append(Table(["parameter", "value", "why"], assumed) if assumed else Para("None.", "note"))
    out += [Heading("Cost", 3), cost_table(result)]
    # A case that draws its own accuracy-cost figure (the Stokes sweep's) is not drawn twice into one file.
    own = any(spec.name == "accuracy_cost" for spec in figures.REGISTRY.get(result.case, []))
    study = None if own else accuracy.study(result)
    if study:
        png = f"{result.name}.accuracy_cost.png"
        plotting.save(out_dir / png, lambda fig: accuracy.plot(study, fig), accuracy.SIZE)
        out += [Heading("Accuracy against cost", 3), Para(accuracy.sentence(study)),
                Image(png, f"{axis_label(study.error).capitalize()} against wall time for every point of the sweep "
                           f"({', '.join(study.knobs)}); black: the Pareto front, star: the cheapest within "
                           "tolerance.")]
    drawn = figures.draw_case(result, refs, out_dir)
    if drawn:
        out.append(Heading("Figures", 3))
    for f in drawn:
        out.append(Image(f.png, f.caption) if f.png else Para(f"{f.caption} Not drawn: {f.note}.", "note"))
    return out


def build(results, refs, out_dir, results_dir, findings=None, baseline_dir=None):
    """The whole report as a blocks.Report."""
    when = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    commits = sorted({r.data.get("commit", "?") for r in results})
    report = Report("cytosol: reproduction report")
    report.add(Para(f"Results from {results_dir} ({', '.join(commits) or 'no results'}), written {when}."))
    report.add(*score(results, refs), *summary(results), *peer.section(results, refs), *regressions(findings or [], baseline_dir),
               *cases(results),
               *model_changes(results))
    for r in results:
        report.add(*result_section(r, refs, out_dir))
    return report
