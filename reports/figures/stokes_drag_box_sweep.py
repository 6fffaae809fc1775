"""Stokes drag box sweep (Section 5.2.2): Table 2, Figure 4 with the fitted correction, the approach to v_term,
and the full tier's coarse-grid and large-step points: error against wall time, and what each point cost."""

import numpy as np

from figures import figure
from figures.paper_table import draw_table
from names import axis_label, number, settings
from plotting import each_series, groups, palette, points_with
from results import varying


def with_resolution(result, f):
    """f with 'reference': the points at the resolution (grid_um, dt_us) that drag_sphere's summary fits Figure 4's
    line to, the finest grid at its smallest time step; the summary names it when the result holds several. The
    coarse-grid and large-step points of the full tier are judged against them (the paper's grid 1 µm, dt 0.05 µs)."""
    f = f.copy()
    f["reference"] = [at_resolution(result, row) for _, row in f.iterrows()]
    return f


def at_resolution(result, parameters):
    """Whether a point's parameters are at the summary's resolution; a missing key counts as 0, as the summary
    counts it."""
    for k, v in result.data.get("summary", {}).get("resolution", {}).items():
        x = parameters.get(k)
        if (0.0 if x is None or x != x else x) != v:  # x != x: a NaN from a data frame
            return False
    return True


def resolution_label(row):
    return f"grid {number(row['grid_um'])} µm, dt {number(row['dt_us'])} µs"


def against_reference(f):
    """The points off the reference resolution that have a reference point at the same R and L, with
    v_ref, the reference's wall time, and the relative error of v_term against it."""
    ref = f[f["reference"]].set_index(["sphere_radius_um", "box_um"])
    rows = f[~f["reference"]].copy()
    key = list(zip(rows["sphere_radius_um"], rows["box_um"]))
    has = [k in ref.index for k in key]
    rows = rows[has]
    key = [k for k, h in zip(key, has) if h]
    rows["v_ref"] = [ref.loc[k, "terminal_velocity_mm_s"] for k in key]
    rows["wall_ref"] = [ref.loc[k, "wall_s"] for k in key]
    rows["error_pct"] = 100 * (rows["terminal_velocity_mm_s"] / rows["v_ref"] - 1)
    return rows


@figure("stokes_drag_box_sweep", size=(9, 4.6),
        caption="Figure 4: boundary effect (v_term - v_inf) / v_inf against R/L, one marker set per sphere radius R, "
                "with the paper's Table 2 (R = 3 µm); line: the result's summary, v/v_inf = 1 - a R/L + b (R/L)^3 fitted "
                "by cytosol to every point of the paper's resolution (grid 1 µm, dt 0.05 µs; a alone from a single "
                "R/L); dotted, with two or more R/L: s (1 - a R/L), s = R / R_h the discrete sphere's speed-up over "
                "Stokes' sphere of radius R. Open markers: the full tier's coarser grids and larger time steps "
                "(R = 3 µm), not fitted.")
def boundary_effect(result, refs, fig):
    f = with_resolution(result, points_with(result, "sphere_radius_um", "box_um", "boundary_effect_pct"))
    f["R_over_L"] = f["sphere_radius_um"] / f["box_um"]
    ax = fig.subplots()
    for label, g in groups(f[f["reference"]], ["sphere_radius_um"]):
        g = g.sort_values("R_over_L")
        ax.plot(g["R_over_L"], g["boundary_effect_pct"], "o", label=label)
    for (grid, dt), g in f[~f["reference"]].groupby(["grid_um", "dt_us"]):
        ax.plot(g["R_over_L"], g["boundary_effect_pct"], "D", mfc="none", ms=5,
                label=resolution_label({"grid_um": grid, "dt_us": dt}))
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
    ax.set_xlabel(axis_label("R_over_L", units=result.units))
    ax.set_ylabel(axis_label("boundary_effect_pct", units=result.units))
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1))


@figure("stokes_drag_box_sweep", caption="Table 2 beside this run: terminal velocity and boundary effect per box "
                                         "(R = 3 µm, grid 1 µm, dt 0.05 µs), with each point's wall time.")
def table2(result, refs, fig):
    f = with_resolution(result, points_with(result, "sphere_radius_um", "box_um", "terminal_velocity_mm_s",
                                    "boundary_effect_pct"))
    f = f[(f["sphere_radius_um"] == 3.0) & f["reference"]].sort_values("box_um")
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
        caption="Sphere velocity against time for each box at the finest grid and its smallest time step (the paper's "
                "1 µm and 0.05 µs); "
                "dashed: v_inf = F / (6 pi eta R) in an infinite domain.")
def velocity(result, refs, fig):
    ax = fig.subplots()
    for _, p, t, v in each_series(result, "t_us", "v_mm_s"):
        a = p.get("parameters", {})
        if not at_resolution(result, a):
            continue
        ax.plot(t, v, label=settings(a, [k for k in ("box_um", "sphere_radius_um") if k in varying(result)],
                                     pretty=True) or None)
    ax.axhline(refs.value("text.v_inf_mm_s"), color="black", ls="--", lw=1, label="v_inf (Section 5.2.2)")
    ax.set_xlabel(axis_label("t_us", units=result.units))
    ax.set_ylabel(axis_label("v_mm_s", units=result.units))
    ax.legend(fontsize=7)


@figure("stokes_drag_box_sweep", size=(9, 4.6),
        caption="Accuracy against cost: the error of v_term at a coarser grid or a larger time step against the same "
                "sphere and box at grid 1 µm, dt 0.05 µs (its wall time: the dotted line of the box's colour), "
                "against wall time, one colour per box L; one core each where the case's notes say so.")
def accuracy_cost(result, refs, fig):
    f = with_resolution(result, points_with(result, "sphere_radius_um", "box_um", "terminal_velocity_mm_s"))
    rows = against_reference(f)
    if rows.empty:
        return False
    ax = fig.subplots()
    colours = palette(rows["box_um"])
    for L, g in rows.groupby("box_um"):
        colour = colours[L]
        for (R, _), gr in g.groupby(["sphere_radius_um", "box_um"]):
            label = f"L = {number(L)} µm" + ("" if R == 3.0 else f", R = {number(R)} µm")
            ax.scatter(gr["wall_s"], gr["error_pct"].abs(), color=colour, s=26, label=label)
            ax.axvline(gr["wall_ref"].iloc[0], color=colour, ls=":", lw=1)
            for _, r in gr.iterrows():
                ax.annotate(resolution_label(r), (r["wall_s"], abs(r["error_pct"])),
                            fontsize=6, xytext=(3, 3), textcoords="offset points")
    ax.plot([], [], ":", color="grey", lw=1, label="grid 1 µm, dt 0.05 µs")
    tolerances = [c["rel"] for c in result.checks if c.get("rel") and str(c.get("detail", "")).startswith(
        ("constant along grid_um", "constant along dt_us"))]
    if tolerances:
        ax.axhline(100 * min(tolerances), color="tab:red", ls="--", lw=1,
                   label=f"tolerance {number(100 * min(tolerances))}% (the grid and step checks)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(axis_label("wall_s", units=result.units))
    ax.set_ylabel("|v_term / v_term(grid 1 µm, dt 0.05 µs) - 1| (%)")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1))


@figure("stokes_drag_box_sweep", size=(8.5, 7.5),
        caption="What each point cost: fluid nodes (L / grid)^3, steps to the terminal velocity, wall time, whole-step "
                "MLUPS (node updates over the whole step's wall time) and v_term, with its error against grid 1 µm, "
                "dt 0.05 µs at the same R and L where the result has that point.")
def cost_table(result, refs, fig):
    f = with_resolution(result, points_with(result, "sphere_radius_um", "box_um", "terminal_velocity_mm_s"))
    if f["reference"].all():
        return False
    err = against_reference(f)["error_pct"]
    f = f.sort_values(["box_um", "sphere_radius_um", "grid_um", "dt_us"])
    rows = []
    for i, r in f.iterrows():
        nodes = (r["box_um"] / r["grid_um"]) ** 3
        mlups = nodes * r["steps"] / r["wall_s"] / 1e6 if r["wall_s"] > 0 else None
        rows.append([r["box_um"], r["sphere_radius_um"], r["grid_um"], r["dt_us"], f"{nodes:.3g}", r["steps"],
                     r["wall_s"], mlups, r["terminal_velocity_mm_s"],
                     f"{err[i]:+.2f}" if i in err.index else ("ref" if r["reference"] else "–")])
    draw_table(fig, ["L [µm]", "R [µm]", "grid [µm]", "dt [µs]", "nodes", "steps", "wall [s]", "MLUPS",
                     "v_term [mm/s]", "error [%]"], rows, "Cost and accuracy of every point")
