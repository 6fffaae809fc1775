"""A model change: the release time of the cell against the IB-DC friction per node, without DPs and with them."""

from figures import figure
from names import number
from plotting import points_with, release_times, rule_friction


@figure("rbc_release_friction",
        caption="t_c of the release (Eq. 7 fitted by exp(-t / t_c); open: free-amplitude fit) against the IB-DC "
                "friction per node: black without DPs, squares with Table 7's suspension "
                "(c* = 1.7 r_h); dashed: the paper's t_c at the same phi (Figure 6); dotted: the friction the group's rule "
                "gives this cell. stokes_drag_friction finds the friction that gives Table 2's velocities.")
def tc_against_friction(result, refs, fig):
    frame = points_with(result, "coupling_pg_us", "t_c_s")
    phi = frame["phi"].fillna(0.0) if "phi" in frame.columns else 0.0 * frame["t_c_s"]
    ax = fig.subplots()
    release_times(ax, frame[phi == 0], "coupling_pg_us", scale=1e3)

    def paper(label, colour):
        t_c = refs.value(f"text.tc_s.phi{label}", None)
        if t_c:
            ax.axhline(1e3 * t_c, ls="--", lw=1, color=colour, label=f"paper, phi = {label}")

    paper("0", "grey")
    # The filled cells by phi, as the result has them.
    for value, filled in frame[phi > 0].groupby(phi):
        marker, = ax.plot(filled["coupling_pg_us"], 1e3 * filled["t_c_s"], "s", label=f"t_c, phi = {number(value)}")
        paper(number(value), marker.get_color())
    rule_friction(ax, frame)
    ax.set_xlabel("IB-DC friction per node (nN s/m)")
    ax.set_ylabel("t_c (ms)")
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=7)
