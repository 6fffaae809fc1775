"""Names and numbers as a reader sees them: units, axis labels, number formats.

A result declares the unit of each parameter and measure (its `units`, from the protocol's spec); for a
key it does not declare (a series, an older result) the unit is read from the key's suffix (viscosity_mPas,
z_um, dt_us). This is the one place that turns a key into a label with its unit.
"""

import math
import re

# Suffix -> unit, first match wins (so shear_rate_s is a rate, not a time). The second field is
# the part of the key the unit replaces.
UNIT_SUFFIXES = (
    ("shear_rate_s", "_s", "1/s"),
    ("_mm_s", "_mm_s", "mm/s"),
    ("_um_us", "_um_us", "µm/µs"),
    ("_mPas", "_mPas", "mPa s"),
    ("_nN", "_nN", "nN"),
    ("_um", "_um", "µm"),
    ("_us", "_us", "µs"),
    ("_pct", "_pct", "%"),
    ("_Pa", "_Pa", "Pa"),
    ("_s", "_s", "s"),
)
# Keys whose name or unit the suffix rule cannot give.
SPECIAL = {"gamma_dpd": ("γ_DPD", "nN s/m"), "R_over_L": ("R/L", ""), "wall_s": ("wall time", "s")}


def _split(name):
    if name in SPECIAL:
        return SPECIAL[name]
    for suffix, cut, unit in UNIT_SUFFIXES:
        if name.endswith(suffix) and len(name) > len(cut):
            return name[: -len(cut)], unit
    return name, ""


def stem(name):
    """The key without its unit suffix: 'viscosity_mPas' -> 'viscosity'."""
    return _split(name)[0]


def declared_unit(name, units):
    """The unit a result's `units` ({"parameters": {...}, "measures": {...}}) declares for a key (a measure's
    "_stderr" has the measure's), None when it does not declare the key."""
    units = units or {}
    base = name[: -len("_stderr")] if name.endswith("_stderr") else name
    for group in ("measures", "parameters"):
        if base in units.get(group, {}):
            return re.sub(r"\bu([ms])\b", r"µ\1", units[group][base])
    return None


def unit_of(name, units=None):
    """The unit of a key: as the result's `units` declare it, else as its suffix names it ('' for none)."""
    declared = declared_unit(name, units)
    return _split(name)[1] if declared is None else declared


def bare(name):
    """The key without its unit: 'boundary_effect_pct' -> 'boundary effect', 'r_h_um' -> 'r_h'.

    Symbols (a one-letter first part, as r_h, d_min, t_c) keep their underscore."""
    key = stem(name)
    if key.endswith("_error_rel"):
        return "relative " + bare(key[: -len("_error_rel")]) + " error"
    return key if len(key.split("_")[0]) == 1 else key.replace("_", " ")


def axis_label(name, unit=None, units=None):
    """'viscosity_mPas' -> 'viscosity (mPa s)'; unit overrides the result's `units` and the suffix."""
    unit = unit_of(name, units) if unit is None else unit
    return f"{bare(name)} ({unit})" if unit else bare(name)


def number(x, digits=4):
    """A number for a table: 4 significant digits, '–' for missing or non-finite; a list or an
    object (an assumed value such as the seeds [1, 2, 3]) element by element."""
    if x is None or isinstance(x, str):
        return "–" if x is None else x
    if isinstance(x, (list, tuple)):
        return "[" + ", ".join(number(v, digits) for v in x) + "]"
    if isinstance(x, dict):
        return ", ".join(f"{k} {number(v, digits)}" for k, v in x.items())
    if isinstance(x, bool):
        return str(x)
    if not math.isfinite(x):
        return "–" if math.isnan(x) else ("∞" if x > 0 else "-∞")
    if isinstance(x, int) or float(x).is_integer() and abs(x) < 1e9:
        return str(int(x))
    return f"{x:.{digits}g}"


def signed(x, digits=3):
    return "–" if x is None or not math.isfinite(x) else f"{x:+.{digits}g}"


def difference(new, old):
    """'+0.012 (+1.0%)' for new - old, relative to old; '–' when either is missing."""
    if not is_number(new) or not is_number(old):
        return "–"
    d = new - old
    pct = f" ({100 * d / abs(old):+.3g}%)" if old else ""
    return signed(d) + pct


def is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def seconds(s):
    """A wall time: '0.84 s', '12.3 s', '4 min 5 s', '2 h 3 min'."""
    if not is_number(s):
        return "–"
    if s < 60:
        return f"{s:.3g} s"
    if s < 3600:
        return f"{int(s // 60)} min {int(s % 60)} s"
    return f"{int(s // 3600)} h {int(s % 3600 // 60)} min"


def settings(parameters, keys=None, pretty=False, units=None):
    """'dt_us = 0.05, collision = trt' for the given keys (all when None); pretty: 'dt = 0.05 µs, ...', with
    the units a result's `units` declare."""
    keys = parameters.keys() if keys is None else keys
    if pretty:
        return ", ".join(f"{bare(k)} = {number(parameters[k])} {unit_of(k, units)}".strip()
                         for k in keys if k in parameters)
    return ", ".join(f"{k} = {number(parameters[k])}" for k in keys if k in parameters)
