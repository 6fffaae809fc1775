"""cytosol's series beside ESPResSo 4.2.2's on the same scene (reference/espresso/): the whole
approach and decay, not only the numbers read from them."""

from figures import figure
from names import axis_label

# each protocol's ESPResSo scene and the series both codes record there: (x, y, x scale, x label)
SCENE = {"drag_sphere": "stokes_drag", "optical_tweezers": "tweezers", "drag_in_suspension": "suspension"}
SERIES = {"drag_sphere": [("t_us", "v_mm_s", 1e-3, "t (ms)")],
          "optical_tweezers": [("t_us", "d_a_um", 1e-3, "t (ms), stretch"), ("t_s", "ratio", 1e3, "t (ms), release")],
          "drag_in_suspension": [("t_us", "v_mm_s", 1e-3, "t (ms), in the suspension")]}


def pairs(result, refs):
    """[(cytosol point, ESPResSo point)] for the points that ran in both codes, in the scene that
    records the protocol's series."""
    scene = SCENE.get(result.data.get("protocol"))
    out = [(p, refs.peer_point(result.case, p.get("parameters", {}), scene)) for p in result.points]
    return [(c, e) for c, e in out if e is not None]


@figure("stokes_drag_box_sweep", "stokes_drag_friction", "rbc_release", "rbc_release_friction", "rbc_stretching",
        "drag_in_suspension",
        caption="The same scene in both codes, whole series: cytosol (solid) and ESPResSo 4.2.2, the paper's "
                "software (dashed), one colour per point; what the checks against ESPResSo read at the end.")
def against_espresso(result, refs, fig):
    both = pairs(result, refs)
    if not both:
        return False  # no point of this result ran in ESPResSo (bench/peers/espresso/run)
    kinds = [k for k in SERIES.get(result.data.get("protocol"), [])
             if any(k[1] in c.get("series", {}) for c, _ in both)]
    if not kinds:
        return False
    axes = fig.subplots(1, len(kinds), squeeze=False)[0]
    for ax, (x, y, scale, xlabel) in zip(axes, kinds):
        for i, (c, e) in enumerate(both):
            colour = f"C{i % 10}"
            for point, style, code in ((c, "-", "cytosol"), (e, "--", "ESPResSo")):
                s = point.get("series", {})
                if x in s and y in s:
                    ax.plot([t * scale for t in s[x]], s[y], style, color=colour, label=f"{code}, {e['tag']}")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(axis_label(y, units=result.units))
        ax.legend(fontsize=6)
