"""Particle-volume fraction (Section 5.3, Table 3): overlaps left after relaxing random seedings."""

from figures import figure
from names import axis_label
from plotting import groups, paper_points, points_with

# The `boundaries` parameter -> Table 3's column (its entries' prefix), legend name and marker.
SETUPS = {"none": ("cube_no_boundaries", "cube, no boundaries", "s"),
          "yz": ("cube_boundaries", "cube, boundaries", "^"),
          "rbc": ("rbc", "RBC", "D")}


@figure("phi_overlap", "phi_overlap_rbc", size=(10, 4.2),
        caption="Table 3: minimal particle distance d_min (left; 2 r_h dotted) and the number of overlapping "
                "pairs n_pairs (right) after relaxation against phi, per boundary set-up; open markers: the paper.")
def overlap(result, refs, fig):
    f = points_with(result, "phi", "d_min_um", "n_pairs")
    left, right = fig.subplots(1, 2)
    for label, g in groups(f, ["boundaries", "r_h_um", "c_star_r_h"]):
        g = g.sort_values("phi")
        left.plot(g["phi"], g["d_min_um"], "o-", label=label or "this run")
        right.plot(g["phi"], g["n_pairs"], "o-", label=label or "this run")
    present = set(f["boundaries"]) & SETUPS.keys() if "boundaries" in f else SETUPS.keys()
    for setup, name, marker in (SETUPS[b] for b in sorted(present or SETUPS.keys())):
        for ax, measure in ((left, "d_min_um"), (right, "n_pairs")):
            paper_points(ax, refs, rf"table3\.{setup}\.phi([\d.]+)\.{measure}", f"paper: {name}", marker=marker,
                         ms=9, zorder=3)
    if "r_h_um" in f:
        left.axhline(2 * f["r_h_um"].iloc[0], color="black", ls=":", lw=1)
    for ax, measure in ((left, "d_min_um"), (right, "n_pairs")):
        ax.set_xlabel("phi")
        ax.set_ylabel(axis_label(measure, units=result.units))
        ax.legend(fontsize=7)


@figure("phi_overlap_rbc", size=(10, 4.2),
        caption="The DPs' room in the RBC: the fraction of the cell's volume a DP centre reaches farther than c* "
                "from every node, against c* (left), and the overlapping pairs against the DPs' volume over "
                "that room (right), per c*: where the seedings jam depends on the room, whatever c*.")
def room(result, refs, fig):
    f = points_with(result, "c_star_r_h", "accessible_volume_rel", "phi_accessible", "n_pairs")
    left, right = fig.subplots(1, 2)
    rooms = f.drop_duplicates("c_star_r_h").sort_values("c_star_r_h")
    left.plot(rooms["c_star_r_h"], rooms["accessible_volume_rel"], "o-")
    for label, g in groups(f, ["c_star_r_h"]):
        g = g.sort_values("phi_accessible")
        right.plot(g["phi_accessible"], g["n_pairs"], "o-", label=label)
    left.set_xlabel(axis_label("c_star_r_h", units=result.units))
    left.set_ylabel(axis_label("accessible_volume_rel", units=result.units))
    right.set_xlabel(axis_label("phi_accessible", units=result.units))
    right.set_ylabel(axis_label("n_pairs", units=result.units))
    right.legend(fontsize=7)
