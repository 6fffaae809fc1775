"""A Stokes viscometer in a particle suspension (Section 5.2.2, Table 4)."""

from figures import figure
from names import axis_label
from plotting import groups, paper_points, points_with


@figure("drag_in_suspension",
        caption="Table 4: boundary-corrected suspension viscosity from the dragged sphere against phi; "
                "open markers: the paper's drag (circles) and parallel-plate (squares) values (r_h = 0.5 µm, "
                "gamma_DPD = 3).")
def viscosity_vs_phi(result, refs, fig):
    f = points_with(result, "phi", "viscosity_mPas")
    ax = fig.subplots()
    for label, g in groups(f, ["r_h_um", "gamma_dpd"]):
        g = g.sort_values("phi")
        ax.plot(g["phi"], g["viscosity_mPas"], "o-", label=label or "this run")
    paper_points(ax, refs, r"table4\.drag\.phi([\d.]+)\.viscosity_mPas", "paper: drag", marker="o", ms=8)
    paper_points(ax, refs, r"table4\.plates\.phi([\d.]+)\.viscosity_mPas", "paper: parallel plates", ms=8)
    ax.set_xlabel("phi")
    ax.set_ylabel(axis_label("viscosity_mPas"))
    ax.legend(fontsize=8)
