"""A Stokes viscometer in a particle suspension (Section 5.2.2, Table 4)."""

from figures import figure
from figures.paper_table import draw_table
from names import axis_label
from plotting import each_series, groups, paper_points, points_with


@figure("drag_in_suspension",
        caption="Table 4: boundary-corrected suspension viscosity from the dragged sphere against phi; "
                "open markers: the paper's drag (circles) and parallel-plate (squares) values (r_h = 0.5 µm, "
                "gamma_DPD = 3).")
def viscosity_vs_phi(result, refs, fig):
    f = points_with(result, "phi", "viscosity_mPas")
    ax = fig.subplots()
    for label, g in groups(f, ["r_h_um", "gamma_dpd"]):
        g = g.sort_values("phi")
        yerr = g["viscosity_mPas_stderr"] if "viscosity_mPas_stderr" in g else None
        ax.errorbar(g["phi"], g["viscosity_mPas"], yerr=yerr, fmt="o-", capsize=3, label=label or "this run")
    paper_points(ax, refs, r"table4\.drag\.phi([\d.]+)\.viscosity_mPas", "paper: drag", marker="o", ms=8)
    paper_points(ax, refs, r"table4\.plates\.phi([\d.]+)\.viscosity_mPas", "paper: parallel plates", ms=8)
    ax.set_xlabel("phi")
    ax.set_ylabel(axis_label("viscosity_mPas", units=result.units))
    ax.legend(fontsize=8)


@figure("drag_in_suspension",
        caption="Table 4 beside this run: viscosity and shear rate of the drag experiment against the paper's drag "
                "and parallel-plate columns; the shear rate at the poles (the paper's method, window in the case) "
                "and the mean gradient v / (L/2 - R) from pole to wall.")
def table4(result, refs, fig):
    f = points_with(result, "phi", "viscosity_mPas", "shear_rate_s", "box_um").sort_values("phi", ascending=False)
    rows = []
    for _, r in f.iterrows():
        p = r["phi"]
        rows.append([p, r["box_um"], r["viscosity_mPas"], refs.value(f"table4.drag.phi{p}.viscosity_mPas"),
                     refs.value(f"table4.plates.phi{p}.viscosity_mPas"), r["shear_rate_s"],
                     r.get("shear_rate_gap_s"), refs.value(f"table4.drag.phi{p}.shear_rate_s"), r.get("leaks")])
    draw_table(fig, ["phi", "L [µm]", "η [mPa s]", "paper drag", "plates", "pole [1/s]", "gap [1/s]",
                     "paper [1/s]", "leaks"], rows,
               "Table 4: drag in a suspension against the paper (η: drag, paper's drag and plate columns; "
               "shear rate: poles, pole-to-wall gap, paper)")


@figure("drag_in_suspension",
        caption="Sphere velocity in the suspension against time (not corrected for the walls); the averaging "
                "starts after warmup_steps.")
def velocity(result, refs, fig):
    ax = fig.subplots()
    series = each_series(result, "t_us", "v_mm_s")
    for label, _, t, v in series:
        ax.plot(t, v, label=label or None)
    ax.set_xlabel(axis_label("t_us", units=result.units))
    ax.set_ylabel(axis_label("v_mm_s", units=result.units))
    if any(label for label, *_ in series):
        ax.legend(fontsize=8)
