"""Suspension viscosity between parallel plates (Section 5.4, Table A5): the paper's Figure 5."""

from figures import figure
from names import axis_label, number
from plotting import palette, points_with

PHI_STYLE = {0.5: "-", 0.485: ":"}  # Figure 5: phi 0.5 solid, 0.485 dotted; others dashed
FLUID_MPAS = 1.2  # Table A1


@figure("parallel_plates", "conservative_only_viscosity",
        caption="Figure 5: suspension viscosity against particle radius r_h, colour: gamma_DPD (grey: 0, "
                "conservative forces only), phi 0.5 solid, 0.485 dotted; crosses: Table A5, circles: the drag "
                "experiment of Table 4 (filled phi 0.5, open 0.485).")
def viscosity_vs_radius(result, refs, fig):
    f = points_with(result, "r_h_um", "viscosity_mPas")
    f["gamma_dpd"] = f.get("gamma_dpd", 0.0)
    f["phi"] = f.get("phi", 0.5)
    paper = refs.find(r"tableA5\.phi([\d.]+)\.r([\d.]+)\.g([\d.]+)\.viscosity_mPas")
    colours = palette([*f["gamma_dpd"], *(g for (_, _, g), _ in paper)], grey=0.0)
    ax = fig.subplots()
    for (gamma, phi), g in f.groupby(["gamma_dpd", "phi"]):
        g = g.sort_values("r_h_um")
        ax.plot(g["r_h_um"], g["viscosity_mPas"], PHI_STYLE.get(phi, "--"), marker="o", ms=4,
                color=colours[gamma], label=f"γ_DPD = {number(gamma)}, φ = {number(phi)}")
        mine = [(r, v) for (p, r, gg), v in paper if (p, gg) == (phi, gamma)]
        if mine:
            ax.plot(*zip(*mine), "x", ms=8, color=colours[gamma])
    for phi, fill in ((0.5, None), (0.485, "none")):
        v = refs.value(f"table4.drag.phi{phi}.viscosity_mPas")
        if 3.0 in colours and 3.0 in set(f["gamma_dpd"]):
            ax.plot([0.5], [v], "o", ms=9, color=colours[3.0], mfc=fill)
    if (f["gamma_dpd"] == 0).all():
        ratio = refs.value("text.conservative_only.max_viscosity_ratio")
        ax.axhline(ratio * FLUID_MPAS, color="grey", ls="--", lw=1, label=f"{number(ratio)} × fluid viscosity")
    ax.set_xlabel(axis_label("r_h_um", units=result.units))
    ax.set_ylabel(axis_label("viscosity_mPas", units=result.units))
    ax.legend(fontsize=7)
