"""A model change (issue 9): membrane viscosity k_visc against the release time, with the biological band."""

from figures import figure
from names import number
from plotting import points_with, release_times

BAND_KEY = "hochmuth1979.tc_s"
PAPER_KEYS = {"phi = 0": "text.tc_s.phi0", "phi = 0.5": "text.tc_s.phi0.5"}


@figure("rbc_release_membrane_viscosity",
        caption="t_c of the release (Eq. 7 fitted by exp(-t / t_c); open: free-amplitude fit) against the "
                "membrane viscosity k_visc; shaded: Hochmuth, Worthy and Evans 1979 (0.10-0.13 s); dashed: "
                "the paper's t_c without DPs and at phi = 0.5.")
def tc_against_k_visc(result, refs, fig):
    ax = fig.subplots()
    frame = release_times(ax, points_with(result, "k_visc", "t_c_s"), "k_visc")
    band = refs.bounds(BAND_KEY)
    if band:
        ax.axhspan(band[0], band[1], color="tab:orange", alpha=0.3, label=f"biological, {number(band[0])}-{number(band[1])} s")
    for label, key in PAPER_KEYS.items():
        t_c = refs.value(key, None)
        if t_c:
            ax.axhline(t_c, ls="--", lw=1, color="grey")
            ax.annotate(f"paper, {label}", (frame["k_visc"].min(), t_c), fontsize=7, va="bottom")
    ax.set_xlabel("k_visc (nN us/um)")
    ax.set_ylabel("t_c (s)")
    ax.set_yscale("log")
    ax.legend(fontsize=7)
