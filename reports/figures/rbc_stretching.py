"""Optical tweezers, stretching (Section 6.1, Table A6): the cell's diameters against the force."""

from figures import figure
from names import axis_label
from plotting import groups, paper_points, points_with

F_TEXT = 0.192  # nN: the force at which Section 6.1 gives diameter ranges


@figure("rbc_stretching",
        caption="Axial d_a and transversal d_t diameters against the stretching force; open squares: Table A6 "
                "(phi = 0.5), bars: the ranges Section 6.1 gives at 0.192 nN. Open circles and triangles: points "
                "whose stretch was still moving when max_steps stopped it (stretch_converged 0; a jammed cytosol "
                "creeps for tens of ms), measured there.")
def diameters(result, refs, fig):
    f = points_with(result, "force_nN", "d_a_um", "d_t_um")
    ax = fig.subplots()
    for label, g in groups(f, ["phi"]):
        g = g.sort_values("force_nN")
        moving = g[g["stretch_converged"] == 0] if "stretch_converged" in g else g.iloc[:0]  # older results: no column
        for measure, marker in (("d_a_um", "o"), ("d_t_um", "v")):
            (line,) = ax.plot(g["force_nN"], g[measure], "-", marker=marker, label=f"{measure[:3]} {label}".strip())
            ax.plot(moving["force_nN"], moving[measure], marker, color=line.get_color(), mfc="white")
    for measure in ("d_a_um", "d_t_um"):
        paper_points(ax, refs, rf"tableA6\.F([\d.]+)\.{measure}", f"paper: {measure[:3]} (Table A6)",
                     marker="s" if measure == "d_a_um" else "v")
        lo_hi = refs.bounds(f"text.stretch.F{F_TEXT}.{measure}")
        if lo_hi:
            ax.errorbar([F_TEXT], [sum(lo_hi) / 2], yerr=[[(lo_hi[1] - lo_hi[0]) / 2]], color="tab:red",
                        capsize=5, lw=2)
    ax.set_xlabel(axis_label("force_nN", units=result.units))
    ax.set_ylabel("diameter (µm)")
    ax.legend(fontsize=8)
