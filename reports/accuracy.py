"""Accuracy against cost: a sweep of resolution, time step, precision or collision that measures an error.

For such a result: the error of every point against its wall time (log-log), the Pareto front (the
points no cheaper point beats), and the cheapest setting within the case's tolerance. A result that
measures no error of its own (no exact answer: a cell's t_c) is judged against its most expensive
setting: each point's relative deviation from the dearest point that differs from it only in the knobs.
"""

import json
import math
import re
from dataclasses import dataclass

import pandas as pd

import plotting
from names import axis_label, number, seconds, settings, stem
from results import points_frame, varying

KNOB = re.compile(r"grid|dt|precision|collision|height|resolution|nodes")  # parameters that trade accuracy for cost
FOLLOWS_KNOB = re.compile(r"steps|check_every|sample_every")  # step counts that are set with the time step
ERROR_SUFFIXES = ("_error_rel", "_error")
ERROR_FLOOR = 1e-16  # errors below this (an exact scheme) are drawn at it on the log axis
MIN_POINTS = 3
SIZE = (9, 4.6)  # inches: the legend sits to the right


@dataclass
class Study:
    result: object
    error: str  # the measure
    knobs: list  # the varying parameters that trade accuracy for cost
    frame: pd.DataFrame
    tolerance: float  # None when no check gives one
    tolerance_text: str
    derived: bool = False  # the error is against the dearest setting, not the result's own


def error_tolerance(result, error):
    """(tolerance on error, how it was found), or (None, reason), from the result's checks.

    A check on the error itself gives abs (or the upper bound); for a relative error '<m>_error_rel',
    the tightest check on a measure <m>[_unit] gives (abs + rel |reference|) / |reference|."""
    own = [c.get("abs") or (c.get("bounds") or [None, None])[1] for c in result.checks if c.get("measure") == error]
    own = [t for t in own if t is not None]
    if own:
        return min(own), f"the {error} check"
    base = error[: -len("_error_rel")] if error.endswith("_error_rel") else None
    rel = [((c.get("abs") or 0) + (c.get("rel") or 0) * abs(c["reference"])) / abs(c["reference"])
           for c in result.checks
           if base and stem(c.get("measure", "")) == base and c.get("reference") and (c.get("rel") or c.get("abs"))]
    if rel:
        return min(rel), f"the tightest {base} check"
    return None, "no check gives a tolerance"


def deviation_from_dearest(result, frame, knobs):
    """(frame with '<stem of m>_error_rel', its name) for m the first measure a check compares with a reference:
    each point's |m - m_ref| / |m_ref|, m_ref that of the point with the longest wall time among those
    that differ from it only in the knobs and the step counts that follow them; None when no such
    group has two points."""
    measure = next((c["measure"] for c in result.checks
                    if c.get("reference") is not None and c.get("measure") in frame), None)
    if measure is None:
        return None
    same = [k for k in varying(result) if k not in knobs and not FOLLOWS_KNOB.search(k) and k in frame]
    name = f"{stem(measure)}_error_rel"  # as error_tolerance reads it: the tightest check on the measure
    frame = frame.assign(**{name: math.nan})
    keys = (frame[same].apply(lambda row: json.dumps(list(row), default=str), axis=1) if same
            else pd.Series(0, index=frame.index))
    for _, g in frame.dropna(subset=[measure, "wall_s"]).groupby(keys):
        ref = g.loc[g["wall_s"].idxmax(), measure]
        if len(g) >= 2 and ref:
            frame.loc[g.index, name] = (g[measure] - ref).abs() / abs(ref)
    return (frame, name) if frame[name].notna().sum() >= 2 else None


def study(result):
    """The Study of result, or None when its points do not trade accuracy for cost."""
    frame = points_frame(result)
    knobs = [k for k in varying(result) if KNOB.search(k)]
    errors = [c for c in frame.columns if str(c).endswith(ERROR_SUFFIXES)]
    if not knobs or len(frame) < MIN_POINTS or frame["wall_s"].isna().all():
        return None
    derived = not errors and deviation_from_dearest(result, frame, knobs)
    if derived:
        frame, name = derived
        errors = [name]
    if not errors:
        return None
    tolerances = {e: error_tolerance(result, e) for e in errors}
    error = next((e for e in errors if tolerances[e][0] is not None), errors[0])
    frame = frame.dropna(subset=[error, "wall_s"])
    if derived and len(frame) < MIN_POINTS:
        return None
    return Study(result, error, knobs, frame, *tolerances[error], derived=bool(derived))


def pareto(s):
    """The points no cheaper point is at least as accurate as, cheapest first."""
    f = s.frame.sort_values(["wall_s", s.error])
    best = f[s.error].cummin().shift(fill_value=math.inf)
    return f[f[s.error] < best]


def cheapest_within(s):
    """The cheapest point within the tolerance, or None."""
    if s.tolerance is None:
        return None
    ok = s.frame[s.frame[s.error] <= s.tolerance]
    return None if ok.empty else ok.loc[ok["wall_s"].idxmin()]


def sentence(s):
    """One sentence naming the cheapest setting within the tolerance."""
    against = (" No exact answer: the error is each point's relative deviation from the dearest setting "
               "that differs from it only in these knobs." if s.derived else "")
    return _cheapest_sentence(s) + against


def _cheapest_sentence(s):
    best = cheapest_within(s)
    if best is not None:
        n_ok = int((s.frame[s.error] <= s.tolerance).sum())
        return (f"Cheapest setting within the tolerance ({number(s.tolerance)} from {s.tolerance_text}): "
                f"{settings(best, s.knobs)}, {axis_label(s.error)} {number(best[s.error], 2)} in "
                f"{seconds(best['wall_s'])} ({n_ok} of {len(s.frame)} settings are within it).")
    most = s.frame.loc[s.frame[s.error].idxmin()]
    why = "no setting is within it" if s.tolerance is not None else s.tolerance_text
    return (f"No cheapest setting within tolerance ({why}); the most accurate is {settings(most, s.knobs)}, "
            f"{axis_label(s.error)} {number(most[s.error], 2)} in {seconds(most['wall_s'])}.")


def plot(s, fig):
    ax = fig.subplots()
    groups = [k for k in s.knobs if not pd.api.types.is_numeric_dtype(s.frame[k])]
    y = s.frame[s.error].clip(lower=ERROR_FLOOR)
    for label, g in plotting.groups(s.frame, groups):
        ax.scatter(g["wall_s"], y[g.index], s=22, alpha=0.75, label=label or "all points")
    front = pareto(s)
    ax.step(front["wall_s"], front[s.error].clip(lower=ERROR_FLOOR), where="post", color="black", lw=1.2,
            label="Pareto front")
    ax.scatter(front["wall_s"], front[s.error].clip(lower=ERROR_FLOOR), s=70, facecolors="none",
               edgecolors="black")
    if s.tolerance is not None:
        ax.axhline(s.tolerance, color="tab:red", ls="--", lw=1, label=f"tolerance {number(s.tolerance)}")
    best = cheapest_within(s)
    if best is not None:
        ax.scatter([best["wall_s"]], [max(best[s.error], ERROR_FLOOR)], marker="*", s=220, color="gold",
                   edgecolors="black", zorder=5, label="cheapest within tolerance")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(axis_label("wall_s"))
    ax.set_ylabel(axis_label(s.error) + (f" (below {ERROR_FLOOR:g} drawn at it)" if (y <= ERROR_FLOOR).any() else ""))
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1))
    ax.set_title(f"{s.result.name}: accuracy against cost", fontsize=10)
