"""Empty channel (Section 5.2.1): the mirrored-Couette profile and the error of the viscosity per setting."""

from accuracy import ERROR_FLOOR
from figures import figure
from names import axis_label, settings
from plotting import Skip, groups, main_point, palette, points_with
from results import varying


@figure("empty_channel_viscosity",
        caption="Velocity across the channel at the paper's setting against the analytic mirrored-Couette profile "
                "(walls at z = 0 and z = H, the forced layer on the mid-plane).")
def profile(result, refs, fig):
    point = main_point(result)
    s = point.get("series", {})
    if not {"z_um", "u_mm_s"} <= s.keys():
        raise Skip("the point has no z_um, u_mm_s series")
    ax = fig.subplots()
    if "u_analytic_mm_s" in s:
        ax.plot(s["z_um"], s["u_analytic_mm_s"], "-", color="black", lw=1, label="analytic")
    ax.plot(s["z_um"], s["u_mm_s"], "o", ms=4, color="tab:blue", label="simulated (node values)")
    ax.set_xlabel(axis_label("z_um", units=result.units))
    ax.set_ylabel(axis_label("u_mm_s", units=result.units))
    ax.set_title(settings(point["parameters"], varying(result)) or result.name, fontsize=9)
    ax.legend()


@figure("empty_channel_viscosity",
        caption="Relative viscosity error against the time step, one line per collision operator and channel "
                "height, double precision: BGK's wall position moves with tau, TRT's does not.")
def error_vs_dt(result, refs, fig):
    f = points_with(result, "dt_us", "viscosity_error_rel")
    if f["dt_us"].nunique() < 2:
        return False
    if "precision" in f:
        f = f[f["precision"] == "f64"]
    heights = palette(f.get("channel_height_um", []))
    ax = fig.subplots()
    for label, g in groups(f, ["collision", "channel_height_um"]):
        g = g.sort_values("dt_us")
        colour = heights.get(g["channel_height_um"].iloc[0]) if "channel_height_um" in g else None
        style = ":" if "collision" in g and g["collision"].iloc[0] == "bgk" else "-"
        ax.plot(g["dt_us"], g["viscosity_error_rel"].clip(lower=ERROR_FLOOR), style, marker="o", ms=3,
                color=colour, label=label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(axis_label("dt_us", units=result.units))
    ax.set_ylabel(axis_label("viscosity_error_rel", units=result.units))
    ax.legend(fontsize=7, ncol=2)
