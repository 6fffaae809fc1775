"""Stokes drag box sweep (Section 5.2.2): Table 2, Figure 4 with the fitted correction, the approach to v_term."""

import numpy as np

from figures import figure
from figures.paper_table import draw_table
from names import axis_label, number
from plotting import each_series, groups, points_with


@figure("stokes_drag_box_sweep",
        caption="Figure 4: boundary effect (v_term - v_inf) / v_inf against R/L, one marker set per sphere radius R, "
                "with the paper's Table 2 (R = 3 µm); line: the result's summary, v/v_inf = 1 - a R/L + b (R/L)^3 fitted "
                "by cytosol to every point (a alone from a single R/L); dotted, with two or more R/L: s (1 - a R/L), "
                "s = R / R_h the discrete sphere's speed-up over Stokes' sphere of radius R.")
def boundary_effect(result, refs, fig):
    f = points_with(result, "sphere_radius_um", "box_um", "boundary_effect_pct")
    f["R_over_L"] = f["sphere_radius_um"] / f["box_um"]
    ax = fig.subplots()
    for label, g in groups(f, ["sphere_radius_um"]):
        g = g.sort_values("R_over_L")
        ax.plot(g["R_over_L"], g["boundary_effect_pct"], "o", label=label)
    summary = result.data.get("summary", {})
    xs = np.linspace(0.0, 1.15 * max(f["R_over_L"].max(), 0.06), 100)
    if fit := summary.get("boundary_correction"):
        a, b = fit["a"], fit["b"]
        ax.plot(xs, 100.0 * (-a * xs + b * xs ** 3), "-", color="grey",
                label=f"fit: a = {number(a)}, b = {number(b)}")
    if fit := summary.get("first_reflection"):
        s, a = fit["s"], fit["a"]
        ax.plot(xs, 100.0 * (s * (1 - a * xs) - 1), ":", color="grey",
                label=f"fit: s (1 - a R/L), s = R/R_h = {number(s)}, a = {number(a)}")
    table2 = dict(refs.find(r"table2\.R_over_L\.L(\d+)"))
    effect = dict(refs.find(r"table2\.boundary_effect_pct\.L(\d+)"))
    xs = [table2[k] for k in effect if k in table2]
    if xs:
        ax.plot(xs, [effect[k] for k in effect if k in table2], "ks", mfc="none", ms=8, label="paper, Table 2")
    ax.axhline(0, color="black", lw=0.8)
    ax.set_xlabel(axis_label("R_over_L"))
    ax.set_ylabel(axis_label("boundary_effect_pct"))
    ax.legend(fontsize=8)


@figure("stokes_drag_box_sweep", caption="Table 2 beside this run: terminal velocity and boundary effect per box "
                                         "(R = 3 µm), with each point's wall time.")
def table2(result, refs, fig):
    f = points_with(result, "sphere_radius_um", "box_um", "terminal_velocity_mm_s", "boundary_effect_pct")
    f = f[f["sphere_radius_um"] == 3.0].sort_values("box_um")
    boxes = sorted({int(k[0]) for k, _ in refs.find(r"table2\.v_term_mm_s\.L(\d+)")} | set(f["box_um"].astype(int)))
    rows = []
    for L in boxes:
        mine = f[f["box_um"] == L]
        got = (lambda c: float(mine[c].iloc[0]) if len(mine) else None)
        rows.append([L, 3.0 / L, got("terminal_velocity_mm_s"), refs.value(f"table2.v_term_mm_s.L{L}"),
                     got("boundary_effect_pct"), refs.value(f"table2.boundary_effect_pct.L{L}"), got("wall_s")])
    draw_table(fig, ["L [µm]", "R/L", "v_term [mm/s]", "paper", "effect [%]", "paper", "wall [s]"], rows,
               "Table 2: boundary effects, this run against the paper")


@figure("stokes_drag_box_sweep",
        caption="Sphere velocity against time for each box; dashed: v_inf = F / (6 pi eta R) in an infinite domain.")
def velocity(result, refs, fig):
    ax = fig.subplots()
    for label, _, t, v in each_series(result, "t_us", "v_mm_s"):
        ax.plot(t, v, label=label or None)
    ax.axhline(refs.value("text.v_inf_mm_s"), color="black", ls="--", lw=1, label="v_inf (Section 5.2.2)")
    ax.set_xlabel(axis_label("t_us"))
    ax.set_ylabel(axis_label("v_mm_s"))
    ax.legend(fontsize=8)
