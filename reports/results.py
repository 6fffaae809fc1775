"""Loading result files (results/<case>.<tier>[.<label>].json) and the paper's reference entries."""

import json
import math
import re
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

STATUSES = ("PASS", "CALIBRATED", "FAIL", "ERROR", "SKIP", "XFAIL", "XPASS")
TIER_ORDER = ("quick", "nightly", "full")
# The catalogue's order (the paper's, table by table); other cases follow alphabetically.
CASE_ORDER = ("empty_channel_viscosity", "stokes_drag_box_sweep", "phi_overlap", "conservative_only_viscosity",
              "parallel_plates", "drag_in_suspension", "rbc_stretching", "rbc_release")


@dataclass
class Result:
    """One result file as written by `cytosol run`."""

    path: Path
    data: dict

    @property
    def case(self):
        return self.data["case"]

    @property
    def tier(self):
        return self.data.get("tier", "")

    @property
    def label(self):
        return self.data.get("label") or ""

    @property
    def key(self):
        """What identifies a result across runs: (case, tier, label)."""
        return (self.case, self.tier, self.label)

    @property
    def name(self):
        """'case.tier[.label]', as in the file name; also the stem of its figure files."""
        return ".".join(x for x in self.key if x)

    @property
    def points(self):
        return self.data.get("points", [])

    @property
    def checks(self):
        return self.data.get("checks", [])

    @property
    def units(self):
        """The unit of each parameter and measure, as the protocol declares it (names.unit_of reads it)."""
        return self.data.get("units") or {}

    @property
    def cost(self):
        return self.data.get("cost") or {}

    @property
    def status(self):
        return self.data.get("status", "ERROR")

    def sort_key(self):
        case_rank = CASE_ORDER.index(self.case) if self.case in CASE_ORDER else len(CASE_ORDER)
        tier_rank = TIER_ORDER.index(self.tier) if self.tier in TIER_ORDER else len(TIER_ORDER)
        return (case_rank, self.case, tier_rank, self.tier, self.label)


def load_results(directory):
    """Every result file directly in directory, in catalogue order. Files that are not results are skipped."""
    out = []
    for path in sorted(Path(directory).glob("*.json")):
        with open(path) as f:
            data = json.load(f)
        if isinstance(data, dict) and "case" in data and "checks" in data:
            out.append(Result(path, data))
    return sorted(out, key=Result.sort_key)


def as_number(x):
    """A JSON value as a float (null -> nan), or the value itself when it is not numeric."""
    if x is None:
        return math.nan
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        return x
    return float(x)


def same_value(a, b):
    """Parameter equality as `point_matches` in harness/case_file.cpp has it (numbers to 1e-12 relative)."""
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        return abs(a - b) <= 1e-12 * max(1.0, abs(b))
    return a == b


def matches(at, parameters):
    """Whether a check's `at` (a subset of parameters) selects a point with these parameters."""
    return all(k in parameters and same_value(parameters[k], v) for k, v in (at or {}).items())


def canonical(d, without=()):
    """A dict as a hashable string, leaving out the keys in without."""
    return json.dumps({k: v for k, v in (d or {}).items() if k not in without}, sort_keys=True)


def checked_at(result):
    """[(check, the parameters of the point it judged)], in the order of result.checks.

    checks.cpp evaluates a check once per point it covers, in point order, and gives each the point's
    parameters as `at` only when the case's check has no `at`; else all carry the case's `at`. The n-th
    of those is tied here to the n-th point that `at` covers. A skipped check keeps its `at`."""
    out, seen = [], Counter()
    for c in result.checks:
        at = c.get("at") or {}
        covered = [p["parameters"] for p in result.points if matches(at, p.get("parameters", {}))]
        key = (c.get("name"), canonical(at))
        if covered and c.get("status") != "SKIP":
            at = covered[seen[key] % len(covered)]
            seen[key] += 1
        out.append((c, at))
    return out


def points_frame(result):
    """One row per point: the parameters, then the measured values, then wall_s and steps.

    A measure named like a parameter keeps the measure's name; the parameter becomes '<name>_set'."""
    rows = []
    for i, p in enumerate(result.points):
        params = p.get("parameters", {})
        measured = {k: as_number(v) for k, v in p.get("measured", {}).items()}
        row = {(f"{k}_set" if k in measured else k): v for k, v in params.items()}
        row.update(measured)
        row.update(point=i, wall_s=as_number(p.get("cost", {}).get("wall_s")),
                   steps=as_number(p.get("cost", {}).get("steps")))
        rows.append(row)
    return pd.DataFrame(rows)


def varying(result):
    """The parameter names that take more than one value across the points, in the first point's order."""
    points = [p.get("parameters", {}) for p in result.points]
    if not points:
        return []
    return [k for k in points[0] if len({json.dumps(p.get(k), sort_keys=True) for p in points}) > 1]


class References:
    """reference/**/*.json: {name: {value | bounds, unit, where: {table, row, column}, note?}}.

    path: one file, or a directory whose every .json, in it and its folders (the ESPResSo
    references in reference/espresso/), is read, as the runner reads them."""

    def __init__(self, path=None):
        self.entries = {}
        self.peer_points = []  # the ESPResSo points of reference/espresso/ (bench/peers/espresso/run)
        path = Path(path) if path else None
        files = sorted(path.rglob("*.json")) if path and path.is_dir() else [path] if path and path.exists() else []
        for file in files:
            with open(file) as f:
                doc = json.load(f)
            self.entries.update(doc.get("entries", {}))
            self.peer_points += doc.get("points", [])

    def peer_point(self, case, parameters, scene=None):
        """The stored ESPResSo point of `case` (of `scene`, where given: one cytosol point may be
        rebuilt as several scenes) whose match selects these parameters, or None."""
        return next((p for p in self.peer_points
                     if p.get("case") == case and p.get("match") and matches(p["match"], parameters)
                     and scene in (None, p.get("scene"))), None)

    def value(self, name, default=math.nan):
        return self.entries.get(name, {}).get("value", default)

    def bounds(self, name):
        return self.entries.get(name, {}).get("bounds")

    def table(self, name):
        """The paper's table (or figure, or section) an entry is read from, '' for another code's."""
        return self.entries.get(name, {}).get("where", {}).get("table", "")

    def where(self, name):
        w = self.entries.get(name, {}).get("where", {})
        return ", ".join(str(w[k]) for k in ("table", "row", "column") if k in w)

    def find(self, pattern):
        """[(match groups as floats where they parse, value)] for every entry whose name fully matches pattern."""
        out = []
        for name, entry in self.entries.items():
            m = re.fullmatch(pattern, name)
            if m and "value" in entry:
                out.append((tuple(_float_or_str(g) for g in m.groups()), entry["value"]))
        return sorted(out)


def _float_or_str(s):
    try:
        return float(s)
    except ValueError:
        return s
