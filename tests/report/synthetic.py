"""Synthetic result sets in the shape `cytosol run` writes (harness/runner.cpp), for the report's tests.

The numbers are made up but plausible (near the paper's), so the figures look like the real thing.
`/usr/bin/python3 tests/report/synthetic.py DIR` writes one of each case into DIR, to look at a report.
"""

import json
import math
import sys
from pathlib import Path

import numpy as np

import synthetic_snapshots

REPO = Path(__file__).resolve().parents[2]
PAPER = json.loads((REPO / "reference" / "paper.json").read_text())["entries"]


def ref(name):
    return PAPER[name]["value"]


def point(parameters, measured, series=None, wall_s=1.0, steps=1000, effects=("fluid",), mlups=None):
    share = {e: wall_s / len(effects) for e in effects}
    return {"parameters": parameters, "measured": measured, "series": series or {}, "effects": list(effects),
            "cost": {"wall_s": wall_s, "steps": steps, "mlups": mlups, "by_effect_s": share}}


def check(measure, measured, reference=None, rel=None, abs_=None, bounds=None, at=None, unit="", name=None,
          reference_name=None, xfail=None, status=None):
    """A check result as checks.cpp writes it; the status follows from the tolerance unless given."""
    ok = measured is not None and math.isfinite(measured)
    if ok and reference is not None and (rel or abs_):
        ok = abs(measured - reference) <= (abs_ or 0) + (rel or 0) * abs(reference)
    if ok and bounds:
        ok = bounds[0] <= measured <= bounds[1]
    status = status or ({True: "XPASS", False: "XFAIL"} if xfail else {True: "PASS", False: "FAIL"})[ok]
    c = {"name": name or measure, "measure": measure, "unit": unit, "status": status, "pass": status == "PASS",
         "why": "synthetic", "measured": measured, "reference": reference, "rel": rel, "abs": abs_, "n_sigma": None}
    for k, v in (("bounds", bounds), ("reference_name", reference_name), ("at", at), ("xfail", xfail)):
        if v is not None:
            c[k] = v
    return c


def skipped(measure, at, reference_name=None, rel=None):
    c = check(measure, None, None, rel=rel, at=at, reference_name=reference_name, status="SKIP")
    c["detail"] = "no point of this run matches its at (not in this tier, or left out by --only)"
    return c


def result(case, tier, points, checks, label=None, title="", source="", protocol="", overrides=None):
    wall = sum(p["cost"]["wall_s"] for p in points)
    by_effect = {}
    for p in points:
        for e, s in p["cost"]["by_effect_s"].items():
            by_effect[e] = by_effect.get(e, 0) + s
    statuses = {c["status"] for c in checks}
    status = "ERROR" if "ERROR" in statuses else "FAIL" if statuses & {"FAIL", "XPASS"} else "PASS"
    r = {"case": case, "title": title or case.replace("_", " "), "source": source or "synthetic", "tier": tier,
         "protocol": protocol or case, "commit": "synthetic0000", "date": "2024-01-01T00:00:00Z",
         "assumed": [{"key": "made_up", "value": 1.0, "why": "synthetic data for the report's tests"}],
         "overrides": overrides or {}, "effects": sorted({e for p in points for e in p["effects"]}),
         "points": points, "checks": checks,
         "cost": {"wall_s": wall, "steps": sum(p["cost"]["steps"] for p in points), "mlups": None,
                  "by_effect_s": by_effect},
         "status": status}
    if label:
        r["label"] = label
    return r


# One generator per case: each returns a result dict.

# The synthetic cell's semi-axes (um) at each moment: a flat ellipsoid, stretched along x.
TWEEZERS_SHAPES = {"rest": (3.9, 3.9, 1.2), "stretched": (7.0, 2.3, 1.1), "released_1e": (4.8, 3.4, 1.2)}


def with_snapshots(p, name, moments, shapes):
    """Marks point p as having written snapshots; synthetic_snapshots.write writes them beside the result."""
    p["snapshots"] = {"collection": f"{name}.pvd", "moments": moments}
    p["shapes"] = {m: shapes[m] for m in moments}


def empty_channel_viscosity(tier="full"):
    if tier == "quick":
        sweep = [(21.0, 0.05, "trt", "f64")]
    else:
        sweep = [(h, dt, c, p) for h in (5.0, 9.0, 17.0, 33.0) for dt in (0.0139, 0.05, 0.1, 0.25, 0.4167)
                 for c in ("bgk", "trt") for p in ("f64", "f32")]
    points, checks = [], []
    for h, dt, coll, prec in sweep:
        tau = 0.5 + 3 * 0.06 * (dt / 0.05)
        err = abs((2 * tau - 1) * (2 * tau - 3)) / h**2 if coll == "bgk" else 1e-4 * dt / h
        err += 3e-7 if prec == "f32" else 0
        eta = 1.2 * (1 + err)
        z = np.arange(int(h)) + 0.5
        u = 0.07 * np.minimum(z, h - z)
        steps = int(40 * h**2 / (dt / 0.05))
        wall = steps * h * 16 * 1e-7 * (0.6 if prec == "f32" else 1.0)
        params = {"grid_um": 1.0, "dt_us": dt, "viscosity_mPas": 1.2, "collision": coll, "precision": prec,
                  "channel_height_um": h, "width_um": 4.0, "layer_stress_Pa": 0.168}
        points.append(point(params, {"viscosity_mPas": eta, "shear_rate_s": 70.0 / (1 + err),
                                     "viscosity_error_rel": err, "profile_error_rel": err, "tau": tau},
                            {"z_um": list(z), "u_mm_s": list(u * (1 - err)), "u_analytic_mm_s": list(u)},
                            wall_s=wall, steps=steps, effects=("fluid", "layer_force"), mlups=50.0))
        if coll == "trt" and prec == "f64" and tier == "full":
            # as checks.cpp writes a check that covers several points: the case's `at`, not the point's
            checks.append(check("viscosity_mPas", eta, 1.2, rel=0.01, at={"collision": "trt", "precision": "f64"},
                                unit="mPa s",
                                name="viscosity_mPas (every point of the sweep)",
                                reference_name="text.empty_channel.viscosity_mPas"))
    paper_setting = {"grid_um": 1.0, "dt_us": 0.05, "collision": "trt", "precision": "f64", "channel_height_um": 21.0}
    if tier == "quick":
        m = points[0]["measured"]
        checks = [check("viscosity_mPas", m["viscosity_mPas"], 1.2, rel=0.01, at=paper_setting, unit="mPa s",
                        reference_name="text.empty_channel.viscosity_mPas"),
                  check("shear_rate_s", m["shear_rate_s"], bounds=[0, 200], at=paper_setting, unit="1/s")]
    else:
        checks = [skipped("viscosity_mPas", paper_setting, "text.empty_channel.viscosity_mPas", 0.01), *checks,
                  skipped("shear_rate_s", paper_setting)]
    return result("empty_channel_viscosity", tier, points, checks, source="Section 5.2.1 (text), Figure 2a, Table A1",
                  protocol="mirrored_couette")


def stokes_drag_box_sweep(tier="full"):
    points, checks = [], []
    v_inf = ref("text.v_inf_mm_s")
    # the paper's resolution, then the full tier's coarse-grid and large-step points (R = 3 um): grid 2 um makes
    # the sphere 10% slower on 1/8 of the nodes, dt 0.1 us 1% slower at half the steps
    settings = [(radius, box, 1.0, 0.05) for radius in (2.0, 3.0, 4.0) for box in (50, 100, 200, 400)]
    settings += [(3.0, 50, 2.0, 0.05), (3.0, 100, 2.0, 0.05), (3.0, 200, 2.0, 0.05), (3.0, 50, 1.0, 0.1)]
    for radius, box, grid, dt in settings:
        effect = -2.4 * radius / box * 100 * 1.2
        slower = (1 - 0.1 * (grid - 1)) * (1 - 0.25 * (dt - 0.05))
        v_term = v_inf * (1 + effect / 100) * slower
        t = np.linspace(0, 4000, 50)
        points.append(point({"box_um": box, "sphere_radius_um": radius, "force_nN": 0.4, "grid_um": grid, "dt_us": dt},
                            {"terminal_velocity_mm_s": v_term, "boundary_effect_pct": 100 * (v_term / v_inf - 1)},
                            {"t_us": list(t), "v_mm_s": list(v_term * (1 - np.exp(-t / 500)))},
                            wall_s=box**3 * 1e-5 / grid**3 * 0.05 / dt, steps=round(box**2 * 1.2 * 0.05 / dt),
                            effects=("fluid", "membrane", "coupling", "point_loads")))
        if (radius, grid, dt) == (3.0, 1.0, 0.05):
            checks.append(check("terminal_velocity_mm_s", v_term, ref(f"table2.v_term_mm_s.L{box}"), rel=0.03,
                                at={"box_um": box, "sphere_radius_um": 3.0, "grid_um": 1.0, "dt_us": 0.05},
                                unit="mm/s", reference_name=f"table2.v_term_mm_s.L{box}"))
    r = result("stokes_drag_box_sweep", tier, points, checks, source="Table 2, Figure 4, Section 5.2.2")
    # the made-up effect above is -2.88 R/L: what drag_sphere's summarize fits to the paper's resolution
    n = len([s for s in settings if s[2:] == (1.0, 0.05)])
    r["summary"] = {"boundary_correction": {"form": "v / v_inf = 1 - a R/L + b (R/L)^3", "a": 2.88, "b": 0.0,
                                            "points": n},
                    "first_reflection": {"form": "v / v_inf = s (1 - a R/L), s = R / R_h", "s": 1.0, "a": 2.88,
                                         "points": n},
                    "resolution": {"grid_um": 1.0, "dt_us": 0.05}}
    return r


CUBE_COLUMNS = (("none", (0.461, 0.503, 0.545)), ("yz", (0.503, 0.524, 0.545)))


def phi_overlap(tier="full", case="phi_overlap", columns=CUBE_COLUMNS):
    points, checks = [], []
    setups = {"none": "cube_no_boundaries", "yz": "cube_boundaries", "rbc": "rbc"}
    for boundaries, phis in columns:
        for phi in phis:
            d_min = ref(f"table3.{setups[boundaries]}.phi{phi}.d_min_um") * 0.99
            n = ref(f"table3.{setups[boundaries]}.phi{phi}.n_pairs") * 1.1
            points.append(point({"phi": phi, "boundaries": boundaries, "r_h_um": 0.2},
                                {"d_min_um": d_min, "n_pairs": round(n)}, effects=("particles",)))
            name = f"table3.{setups[boundaries]}.phi{phi}.d_min_um"
            checks.append(check("d_min_um", d_min, ref(name), rel=0.02, at={"phi": phi, "boundaries": boundaries},
                                unit="um", reference_name=name))
    return result(case, tier, points, checks, source="Table 3")


def phi_overlap_rbc(tier="full"):
    return phi_overlap(tier, "phi_overlap_rbc", (("rbc", (0.467, 0.485, 0.503)),))


def parallel_plates(tier="full", case="parallel_plates", gammas=(0.0, 1.5, 3.0)):
    points, checks = [], []
    for phi in (0.5, 0.485):
        for gamma in gammas:
            for r_h in (0.2, 0.3, 0.5):
                name = f"tableA5.phi{phi}.r{r_h}.g{gamma}.viscosity_mPas"
                eta = ref(name) * 1.05
                points.append(point({"phi": phi, "r_h_um": r_h, "gamma_dpd": gamma, "viscosity_mPas": 1.2,
                                     "shear_rate_s": 70.0}, {"viscosity_mPas": eta, "shear_rate_s": 68.0},
                                    effects=("fluid", "particles", "coupling"), wall_s=30.0))
                checks.append(check("viscosity_mPas", eta, ref(name), rel=0.1, unit="mPa s", reference_name=name,
                                    at={"phi": phi, "r_h_um": r_h, "gamma_dpd": gamma}))
    return result(case, tier, points, checks, source="Table A5, Figure 5")


def conservative_only_viscosity(tier="full"):
    return parallel_plates(tier, "conservative_only_viscosity", gammas=(0.0,))


def drag_in_suspension(tier="full"):
    points, checks = [], []
    for phi in (0.45, 0.485, 0.5):
        name = f"table4.drag.phi{phi}.viscosity_mPas"
        eta = ref(name) * 0.97
        points.append(point({"phi": phi, "r_h_um": 0.5, "gamma_dpd": 3.0},
                            {"viscosity_mPas": eta, "shear_rate_s": 40.0},
                            effects=("fluid", "membrane", "particles", "coupling", "point_loads"), wall_s=100.0))
        checks.append(check("viscosity_mPas", eta, ref(name), rel=0.1, at={"phi": phi}, unit="mPa s",
                            reference_name=name))
    with_snapshots(points[-1], f"drag_in_suspension.{tier}.p2", {"seeded": 0.0, "end": 250.0},
                   {"seeded": (3, 3, 3), "end": (3, 3, 3)})
    points[-1]["parameters"]["box_um"] = 20
    return result("drag_in_suspension", tier, points, checks, source="Table 4")


def rbc_stretching(tier="full"):
    forces = (0.0, 0.016, 0.031, 0.047, 0.068, 0.088, 0.109, 0.13, 0.15, 0.172, 0.192)
    points, checks = [], []
    for f in forces:
        key = f"tableA6.F{f:g}"
        d_a, d_t = ref(f"{key}.d_a_um") * 1.01, ref(f"{key}.d_t_um") * 0.99
        converged = 1.0 if f < 0.15 else 0.0  # the largest forces stopped at max_steps, still moving
        points.append(point({"force_nN": f, "phi": 0.5}, {"d_a_um": d_a, "d_t_um": d_t, "stretch_converged": converged},
                            effects=("fluid", "membrane", "particles", "coupling", "point_loads"), wall_s=20.0))
    points[-1]["parameters"]["r_h_um"] = 0.2
    with_snapshots(points[-1], f"rbc_stretching.{tier}.p10", {"rest": 0.0, "stretched": 4000.0}, TWEEZERS_SHAPES)
    checks.append(check("d_a_um", points[-1]["measured"]["d_a_um"], bounds=[14.2, 14.25], at={"force_nN": 0.192},
                        unit="um", reference_name="text.stretch.F0.192.d_a_um",
                        xfail="the synthetic cell is a little soft"))
    return result("rbc_stretching", tier, points, checks, source="Table A6, Section 6.1")


def rbc_release(tier="full"):
    points, checks = [], []
    for phi, t_c in ((0.0, 0.0031), (0.485, 0.016), (0.5, 0.048)):
        t = np.linspace(0, 0.2, 80)
        ratio = np.exp(-t / t_c) + 0.01 * np.sin(40 * t)
        points.append(point({"phi": phi, "force_nN": 0.192}, {"t_c_s": t_c}, {"t_s": list(t), "ratio": list(ratio)},
                            effects=("fluid", "membrane", "particles", "coupling"), wall_s=200.0))
        name = f"text.tc_s.phi{phi:g}"
        checks.append(check("t_c_s", t_c, ref(name), rel=0.2, at={"phi": phi}, unit="s", reference_name=name))
    with_snapshots(points[0], f"rbc_release.{tier}.p0", {"rest": 0.0, "stretched": 4000.0, "released_1e": 6000.0},
                   TWEEZERS_SHAPES)
    return result("rbc_release", tier, points, checks, source="Section 6.2, Figure 6")


def rbc_release_membrane_viscosity(tier="full"):
    points = [point({"k_visc": k, "force_nN": 0.192}, {"t_c_s": 0.0019 + 1.1e-4 * k, "t_c_free_s": 0.0015 + 1e-4 * k},
                    effects=("fluid", "membrane", "coupling"), wall_s=100.0)
              for k in (0.0, 8.0, 100.0, 1000.0)]
    checks = [check("t_c_s", 0.112, bounds=[0.1, 0.13], at={"k_visc": 1000.0}, unit="s")]
    return result("rbc_release_membrane_viscosity", tier, points, checks, source="Section 7.1")


def stokes_drag_friction(tier="full"):
    points = [point({"box_um": L, "coupling_pg_us": g, "coupling_rule": "fixed"},
                    {"terminal_velocity_mm_s": ref(f"table2.v_term_mm_s.L{L}") * (2.0 / g) ** 0.15,
                     "coupling_gamma_rule_pg_us": 1.46},
                    effects=("fluid", "membrane", "coupling"), wall_s=20.0 * L / 50)
              for L, g in ((50, 0.7), (50, 1.46), (50, 2.0), (50, 3.0), (100, 2.0))]
    checks = [check("terminal_velocity_mm_s", points[2]["measured"]["terminal_velocity_mm_s"],
                    ref("table2.v_term_mm_s.L50"), rel=0.05, at={"box_um": 50, "coupling_pg_us": 2.0}, unit="mm/s")]
    return result("stokes_drag_friction", tier, points, checks, source="Section 5.2.2, Table 2")


def rbc_release_friction(tier="full"):
    points = [point({"coupling_pg_us": g, "coupling_rule": "fixed", "force_nN": 0.192, "phi": 0.0},
                    {"t_c_s": 3.5e-3 * g / (g + 0.5), "t_c_free_s": 2.7e-3 * g / (g + 0.5),
                     "coupling_gamma_rule_pg_us": 0.485},
                    effects=("fluid", "membrane", "coupling"), wall_s=150.0)
              for g in (0.485, 1.0, 1.5, 2.0)]
    points.append(point({"coupling_pg_us": 2.0, "coupling_rule": "fixed", "force_nN": 0.192, "phi": 0.485},
                        {"t_c_s": 7.5e-3, "t_c_free_s": 7.8e-3},
                        effects=("fluid", "membrane", "particles", "coupling"), wall_s=1300.0))
    checks = [check("t_c_s", points[3]["measured"]["t_c_s"], ref("text.tc_s.phi0"), rel=0.35,
                    at={"coupling_pg_us": 2.0, "phi": 0.0}, unit="s")]
    return result("rbc_release_friction", tier, points, checks, source="Section 6.2, Figure 6")


CASES = {f.__name__: f for f in (empty_channel_viscosity, stokes_drag_box_sweep, phi_overlap, phi_overlap_rbc,
                                 parallel_plates, conservative_only_viscosity, drag_in_suspension, rbc_stretching,
                                 rbc_release, rbc_release_membrane_viscosity, stokes_drag_friction,
                                 rbc_release_friction)}


def file_name(r):
    return ".".join(x for x in (r["case"], r["tier"], r.get("label")) if x) + ".json"


def write(directory, results):
    """Writes each result dict as runner.cpp names it; returns the folder."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    for r in results:
        (directory / file_name(r)).write_text(json.dumps(r, indent=1))
        synthetic_snapshots.write(directory, r)
    return directory


def everything():
    """Every case's full tier, and the empty channel's quick tier."""
    return [make() for make in CASES.values()] + [empty_channel_viscosity("quick")]


if __name__ == "__main__":
    write(sys.argv[1], everything())
