"""What the figures share: a Figure written to a PNG (Agg, no pyplot), and small helpers for the case modules."""

import math

import matplotlib

matplotlib.use("Agg")
from matplotlib.figure import Figure  # noqa: E402

from names import settings  # noqa: E402
from results import matches, points_frame, varying  # noqa: E402

DPI = 110
SIZE = (6.4, 4.2)  # inches


class Skip(Exception):
    """A figure cannot be drawn from this result; the message says why."""


def save(path, draw, size=SIZE):
    """Draws into a new Figure and writes it to path; False when draw returned False."""
    fig = Figure(figsize=size, dpi=DPI)
    if draw(fig) is False:
        return False
    for ax in fig.axes:
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path)
    return True


def points_with(result, *columns):
    """The result's points_frame; raises Skip unless it has every column."""
    frame = points_frame(result)
    missing = [c for c in columns if c not in frame.columns]
    if missing or frame.empty:
        raise Skip(f"the result has no {', '.join(missing) or 'points'}")
    return frame


def groups(frame, by):
    """[(label, rows)] per value of the columns of by that frame has (one unlabelled group when it has none)."""
    by = [b for b in by if b in frame.columns]
    if not by:
        return [("", frame)]
    return [(settings(dict(zip(by, key if isinstance(key, tuple) else (key,))), pretty=True), g)
            for key, g in frame.groupby(by if len(by) > 1 else by[0])]


def palette(values, grey=None):
    """{value: colour} over the sorted distinct values; the value grey (e.g. gamma 0) is grey."""
    cycle = matplotlib.rcParams["axes.prop_cycle"].by_key()["color"]
    distinct = sorted({v for v in values if v != grey})
    colours = {v: cycle[i % len(cycle)] for i, v in enumerate(distinct)}
    if grey is not None:
        colours[grey] = "grey"
    return colours


def main_point(result):
    """The point the first point-specific check names (the paper's setting), else the first point."""
    for c in result.checks:
        for p in result.points:
            if c.get("at") and matches(c["at"], p.get("parameters", {})):
                return p
    if not result.points:
        raise Skip("the result has no points")
    return result.points[0]


def each_series(result, x, y):
    """[(label, point, xs, ys)] for every point with series x and y; the label names the varying parameters."""
    shown = varying(result)
    out = []
    for p in result.points:
        s = p.get("series", {})
        if x in s and y in s:
            out.append((settings(p.get("parameters", {}), shown, pretty=True, units=result.units), p, s[x], s[y]))
    if not out:
        raise Skip(f"no point has the series {x} and {y}")
    return out


def paper_points(ax, refs, pattern, label, **style):
    """Plots the reference entries matching pattern (one group: x) against their values; returns how many."""
    found = [(g[0], v) for g, v in refs.find(pattern) if isinstance(g[0], float) and math.isfinite(v)]
    if found:
        xs, ys = zip(*found)
        ax.plot(xs, ys, ls="none", label=label, **{"marker": "s", "mfc": "none", "color": "black", **style})
    return len(found)


def release_times(ax, frame, knob, scale=1.0):
    """Plots the points' t_c of a release (fixed amplitude, line) and its free-amplitude fit (open) against knob,
    times scale; returns the frame sorted by knob."""
    frame = frame.sort_values(knob)
    ax.plot(frame[knob], scale * frame["t_c_s"], "o-", color="black", label="t_c, fixed amplitude")
    if "t_c_free_s" in frame.columns:
        ax.plot(frame[knob], scale * frame["t_c_free_s"], "o", mfc="none", color="black", label="t_c, free amplitude")
    return frame


def rule_friction(ax, frame):
    """A dotted vertical line at the IB-DC friction per node the group's rule gives the result's mesh, as the solver
    computed it (coupling_gamma_rule_pg_us); nothing when the result predates that measure."""
    if "coupling_gamma_rule_pg_us" not in frame.columns:
        return
    for gamma in sorted({round(g, 3) for g in frame["coupling_gamma_rule_pg_us"].dropna()}):
        ax.axvline(gamma, ls=":", lw=1, color="grey", label=f"the group's rule, {gamma:g} nN s/m")
