"""Optical tweezers, release (Section 6.2): the paper's Figure 6, relaxation with exponential fits."""

import matplotlib
import matplotlib.colors
import numpy as np

from figures import figure
from names import number
from plotting import each_series

BIO_KEY = "text.tc_s.bio"
PAPER_COLOURS = {0.0: "grey", 0.485: "black", 0.5: "tab:red"}  # Figure 6's; orange is the biological curve
C_STAR_KEY = "tableA4.inner.cutoff_over_r_h"
PAPER_HEX = {matplotlib.colors.to_hex(c) for c in [*PAPER_COLOURS.values(), "tab:orange"]}


def colours_of(runs, refs):
    """Figure 6's colour for each run of the paper's set-up (Table A4's c*); other runs take the cycle's."""
    paper_c_star = refs.value(C_STAR_KEY)
    free = [c for c in matplotlib.rcParams["axes.prop_cycle"].by_key()["color"]
            if matplotlib.colors.to_hex(c) not in PAPER_HEX]
    cycle = iter(free * len(runs))
    own, out = {}, []
    for _, point, _, _ in runs:
        parameters = point["parameters"]
        key = (parameters.get("phi"), parameters.get("c_star_r_h", paper_c_star))
        if key[1] == paper_c_star and key[0] in PAPER_COLOURS:
            out.append(PAPER_COLOURS[key[0]])
        else:
            out.append(own.setdefault(key, next(cycle)))
    return out


@figure("rbc_release",
        caption="Figure 6: deformation ratio (Eq. 7) after release against time, dotted: simulation, solid: "
                "exp(-t / t_c) with the fitted t_c, dashed: the paper's fits, orange: the biological t_c = 0.1 s.")
def relaxation(result, refs, fig):
    runs = each_series(result, "t_s", "ratio")
    ax = fig.subplots()
    t = np.linspace(0, max(max(ts) for _, _, ts, _ in runs), 200)
    drawn = set()
    for colour, (label, point, ts, ratio) in zip(colours_of(runs, refs), runs):
        phi = point["parameters"].get("phi")
        ax.plot(ts, ratio, ":", lw=2, color=colour, label=label or "simulation")
        t_c = point.get("measured", {}).get("t_c_s")
        if t_c:
            ax.plot(t, np.exp(-t / t_c), "-", color=colour, label=f"fit, t_c = {number(t_c, 3)} s")
        paper = None if phi is None or phi in drawn else refs.value(f"text.tc_s.phi{number(phi)}", None)
        if paper:
            drawn.add(phi)
            ax.plot(t, np.exp(-t / paper), "--", lw=1, color=PAPER_COLOURS.get(phi, colour),
                    label=f"paper, t_c = {number(paper)} s")
    bio = refs.value(BIO_KEY, None)
    if bio:
        ax.plot(t, np.exp(-t / bio), "-", color="tab:orange", lw=2, label=f"biological, t_c = {number(bio)} s")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("deformation ratio (Eq. 7)")
    ax.set_ylim(-0.05, 1.05)
    ax.legend(fontsize=7)
