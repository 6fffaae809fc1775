"""Comparing two results of one case: regressions against a baseline, and a model variant against its base.

Both ask the same question of each measured value at each point: did it move by more than a fraction
of the tolerance the case allows it? The thresholds are the named constants below.
"""

import math
from dataclasses import dataclass, field

from results import canonical, checked_at, matches, varying

TOLERANCE_FRACTION = 0.25  # a checked measure regressed when it moved by more than this much of its check's tolerance
UNCHECKED_REL = 1e-6  # an unchecked measure regressed when it moved by more than this, relative to its old value...
UNCHECKED_ABS = 1e-12  # ...plus this, so that a value that was 0 does not flag round-off
COST_GROWTH = 0.25  # a result's wall time regressed when it grew by more than this fraction...
COST_FLOOR_S = 0.5  # ...and the old wall time was at least this long (shorter ones are timer noise)
MODEL_CHANGE_FRACTION = 0.25  # a variant's measure is flagged when it moved by more than this much of the tolerance


def tolerance(result, measure, parameters):
    """The smallest tolerance any check of result allows measure at this point, or None when unchecked.

    rel/abs checks allow abs + rel |reference|, bounds checks the width of the bounds, n_sigma checks
    n_sigma standard errors (from the point's '<measure>_stderr')."""
    point = next((p for p in result.points if p.get("parameters") == parameters), {})
    allowed = []
    for c in result.checks:
        if c.get("measure") != measure or c.get("status") == "SKIP" or not matches(c.get("at"), parameters):
            continue
        if (c.get("rel") or c.get("abs")) and c.get("reference") is not None:
            allowed.append((c.get("abs") or 0) + (c.get("rel") or 0) * abs(c["reference"]))
        if c.get("bounds"):
            allowed.append(c["bounds"][1] - c["bounds"][0])
        stderr = point.get("measured", {}).get(measure + "_stderr")
        if c.get("n_sigma") and stderr is not None:
            allowed.append(c["n_sigma"] * stderr)
    allowed = [a for a in allowed if math.isfinite(a) and a > 0]
    return min(allowed) if allowed else None


@dataclass
class Move:
    """One measure at one point, before and after."""

    result: str
    at: dict  # the point's varying parameters ({} for a single-point result)
    measure: str
    old: float
    new: float
    limit: float  # the largest change that is not flagged
    basis: str  # how limit was chosen, for the reader

    @property
    def change(self):
        return self.new - self.old

    @property
    def flagged(self):
        if math.isnan(self.old) or math.isnan(self.new):
            return math.isnan(self.old) != math.isnan(self.new)
        return abs(self.change) > self.limit

    @property
    def share(self):
        """The change as a fraction of the limit (what 'worst' means)."""
        if math.isnan(self.old) or math.isnan(self.new):
            return math.inf if self.flagged else 0.0
        return abs(self.change) / self.limit if self.limit > 0 else 0.0


def _number(x):
    return float(x) if isinstance(x, (int, float)) and not isinstance(x, bool) else math.nan


def shown_at(result, parameters, ignore=()):
    """The parameters that tell this point from the result's others ({} for a single point)."""
    return {k: parameters[k] for k in varying(result) if k in parameters and k not in ignore}


def pair_points(old, new, ignore=()):
    """[(old point, new point or None)], pairing points whose parameters agree apart from the keys in ignore."""
    by_params = {canonical(p.get("parameters"), ignore): p for p in new.points}
    return [(p, by_params.get(canonical(p.get("parameters"), ignore))) for p in old.points]


def moves(old, new, fraction, ignore=()):
    """A Move for every measure of every point the two results share.

    The tolerance is new's checks' at the point, else old's (a variant's checks may all be skipped)."""
    out = []
    for p_old, p_new in pair_points(old, new, ignore):
        if p_new is None:
            continue
        params = p_new.get("parameters", {})
        at = shown_at(new, params, ignore)
        m_old, m_new = p_old.get("measured", {}), p_new.get("measured", {})
        for measure in dict.fromkeys([*m_old, *m_new]):
            a, b = _number(m_old.get(measure)), _number(m_new.get(measure))
            tol = tolerance(new, measure, params) or tolerance(old, measure, p_old.get("parameters", {}))
            if tol is not None:
                limit, basis = fraction * tol, f"{fraction:g} × check tolerance"
            else:
                limit = UNCHECKED_REL * (abs(a) if math.isfinite(a) else 0) + UNCHECKED_ABS
                basis = f"{UNCHECKED_REL:g} × |old|, unchecked"
            out.append(Move(new.name, at, measure, a, b, limit, basis))
    return out


@dataclass
class Finding:
    """One line under 'Regressions'."""

    result: str
    kind: str  # measured | check | cost | missing
    what: str
    at: dict = field(default_factory=dict)
    old: object = None
    new: object = None
    limit: str = ""


def _check_statuses(result):
    """{(name, point): (check, point)}."""
    return {(c.get("name"), canonical(at)): (c, at) for c, at in checked_at(result)}


def status_flips(old, new):
    before = _check_statuses(old)
    out = []
    for key, (c, at) in _check_statuses(new).items():
        was = before.get(key, ({}, {}))[0].get("status")
        if was is not None and was != c.get("status"):
            out.append(Finding(new.name, "check", c.get("name", ""), shown_at(new, at), was, c.get("status"),
                               "status flipped"))
    return out


def cost_growth(old, new):
    a, b = _number(old.cost.get("wall_s")), _number(new.cost.get("wall_s"))
    if a >= COST_FLOOR_S and b > (1 + COST_GROWTH) * a:
        return [Finding(new.name, "cost", "wall_s", {}, a, b, f"grew more than {COST_GROWTH:.0%}")]
    return []


def regressions(baseline, current):
    """Every Finding of current against baseline (lists of Result); results new in current are not findings."""
    now = {r.key: r for r in current}
    out = []
    for old in baseline:
        new = now.get(old.key)
        if new is None:
            out.append(Finding(old.name, "missing", "result file", limit="not in the new results"))
            continue
        for p_old, p_new in pair_points(old, new):
            if p_new is None:
                out.append(Finding(old.name, "missing", "point", shown_at(old, p_old.get("parameters", {})),
                                   limit="not in the new results"))
        out += [Finding(m.result, "measured", m.measure, m.at, m.old, m.new, f"{m.limit:.3g} ({m.basis})")
                for m in moves(old, new, TOLERANCE_FRACTION) if m.flagged]
        out += status_flips(old, new) + cost_growth(old, new)
    return out


def variants(results):
    """[(base, variant)]: results of one case and tier, without a label and with one."""
    bases = {(r.case, r.tier): r for r in results if not r.label}
    return [(bases[(r.case, r.tier)], r) for r in results if r.label and (r.case, r.tier) in bases]


def catalogue_rows(results):
    """{label: [(base, variant or None, keys the base's points lack)]} over every unlabelled result.

    A model change run over the whole catalogue (ci/model-change) leaves no variant where the case's
    protocol has none of the changed keys; those bases come back with the missing keys named."""
    keys = {}
    for r in results:
        if r.label:
            keys.setdefault(r.label, set()).update(r.data.get("overrides", {}))
    by_key = {r.key: r for r in results}
    out = {}
    for label, changed in keys.items():
        rows = []
        for base in (r for r in results if not r.label):
            known = set().union(*(p.get("parameters", {}) for p in base.points)) if base.points else set()
            rows.append((base, by_key.get((base.case, base.tier, label)), sorted(changed - known)))
        out[label] = rows
    return out


def _overridden(base, variant):
    return {*base.data.get("overrides", {}), *variant.data.get("overrides", {})}


def variant_moves(base, variant):
    """The Moves from base to variant, pairing points whose parameters differ only in the overrides."""
    return moves(base, variant, MODEL_CHANGE_FRACTION, _overridden(base, variant))


def variant_flips(base, variant):
    """The names of the checks whose status the variant changed.

    An override changes no point count, so checks.cpp writes the variant's checks in the base's order;
    they are paired by position (an override may move a check's point out of its `at`)."""
    return [b.get("name", "") for b, v in zip(base.checks, variant.checks)
            if b.get("name") == v.get("name") and b.get("status") != v.get("status")]


def worst_by_measure(all_moves):
    """[(worst Move, n flagged, n compared)] per measure, in first-seen order."""
    groups = {}
    for m in all_moves:
        groups.setdefault(m.measure, []).append(m)
    return [(max(ms, key=lambda m: m.share), sum(m.flagged for m in ms), len(ms)) for ms in groups.values()]
