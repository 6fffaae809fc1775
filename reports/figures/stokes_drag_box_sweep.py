"""Stokes drag box sweep (Section 5.2.2): Figure 4 and the approach to the terminal velocity."""

from figures import figure
from names import axis_label
from plotting import each_series, groups, points_with


@figure("stokes_drag_box_sweep",
        caption="Figure 4: boundary effect (v_term - v_inf) / v_inf against R/L, one line per sphere radius R, "
                "with the paper's Table 2 (R = 3 µm).")
def boundary_effect(result, refs, fig):
    f = points_with(result, "sphere_radius_um", "box_um", "boundary_effect_pct")
    f["R_over_L"] = f["sphere_radius_um"] / f["box_um"]
    ax = fig.subplots()
    for label, g in groups(f, ["sphere_radius_um"]):
        g = g.sort_values("R_over_L")
        ax.plot(g["R_over_L"], g["boundary_effect_pct"], "o-", label=label)
    table2 = dict(refs.find(r"table2\.R_over_L\.L(\d+)"))
    effect = dict(refs.find(r"table2\.boundary_effect_pct\.L(\d+)"))
    xs = [table2[k] for k in effect if k in table2]
    if xs:
        ax.plot(xs, [effect[k] for k in effect if k in table2], "ks", mfc="none", ms=8, label="paper, Table 2")
    ax.axhline(0, color="black", lw=0.8)
    ax.set_xlabel(axis_label("R_over_L"))
    ax.set_ylabel(axis_label("boundary_effect_pct"))
    ax.legend()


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
