"""A model change: the sphere's terminal velocity against the IB-DC friction per node, with Table 2's."""

from figures import figure
from names import number
from plotting import points_with, rule_friction


@figure("stokes_drag_friction",
        caption="Terminal velocity of the dragged sphere against the IB-DC friction per node, one line per box L; "
                "dashed: the paper's Table 2 at the same box; dotted: the friction the group's rule gives this sphere.")
def v_term_against_friction(result, refs, fig):
    frame = points_with(result, "coupling_pg_us", "box_um", "terminal_velocity_mm_s")
    ax = fig.subplots()
    for L, g in frame.groupby("box_um"):
        g = g.sort_values("coupling_pg_us")
        line, = ax.plot(g["coupling_pg_us"], g["terminal_velocity_mm_s"], "o-", label=f"L = {number(L)} µm")
        v = refs.value(f"table2.v_term_mm_s.L{int(L)}", None)
        if v:
            ax.axhline(v, ls="--", lw=1, color=line.get_color(), label=f"Table 2, L = {number(L)} µm")
    rule_friction(ax, frame)
    ax.set_xlabel("IB-DC friction per node (nN s/m)")
    ax.set_ylabel("v_term (mm/s)")
    ax.legend(fontsize=7)
