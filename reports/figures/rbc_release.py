"""Optical tweezers, release (Section 6.2): the paper's Figure 6, relaxation with exponential fits."""

import numpy as np

from figures import figure
from names import number
from plotting import each_series, palette

BIO_KEY = "text.tc_s.bio"
PAPER_COLOURS = {0.0: "grey", 0.485: "black", 0.5: "tab:red"}  # Figure 6's; orange is the biological curve


@figure("rbc_release",
        caption="Figure 6: deformation ratio (Eq. 7) after release against time, dotted: simulation, solid: "
                "exp(-t / t_c) with the fitted t_c, dashed: the paper's fits, orange: the biological t_c = 0.1 s.")
def relaxation(result, refs, fig):
    runs = each_series(result, "t_s", "ratio")
    colours = {**palette([p["parameters"].get("phi", i) for i, (_, p, _, _) in enumerate(runs)]), **PAPER_COLOURS}
    ax = fig.subplots()
    t = np.linspace(0, max(max(ts) for _, _, ts, _ in runs), 200)
    for i, (label, point, ts, ratio) in enumerate(runs):
        phi = point["parameters"].get("phi")
        colour = colours[i if phi is None else phi]
        ax.plot(ts, ratio, ":", lw=2, color=colour, label=label or "simulation")
        t_c = point.get("measured", {}).get("t_c_s")
        if t_c:
            ax.plot(t, np.exp(-t / t_c), "-", color=colour, label=f"fit, t_c = {number(t_c, 3)} s")
        paper = None if phi is None else refs.value(f"text.tc_s.phi{number(phi)}", None)
        if paper:
            ax.plot(t, np.exp(-t / paper), "--", lw=1, color=colour, label=f"paper, t_c = {number(paper)} s")
    bio = refs.value(BIO_KEY, None)
    if bio:
        ax.plot(t, np.exp(-t / bio), "-", color="tab:orange", lw=2, label=f"biological, t_c = {number(bio)} s")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("deformation ratio (Eq. 7)")
    ax.set_ylim(-0.05, 1.05)
    ax.legend(fontsize=7)
