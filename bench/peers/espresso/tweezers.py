"""Scenes 3, 4 and 7, the optical tweezers on the RBC (Section 6, Table A6, Figure 6) in ESPResSo
4.2.2: a point of a cytosol optical_tweezers result rebuilt there (the same periodic box, the
same 1002-node cell from cytosol's mesh files at its centre, Table A2's RBC moduli, node mass,
IB-DC friction, the force shared by the same share of nodes nearest each end of x, time step),
stretched to the same steady criterion on d_a, then, where the point has a release, freed and
followed as cytosol follows it: Eq. (7) every release_sample_every steps, fitted as
harness/measure/relaxation_fit.cpp fits it.

A DP-filled cell (phi > 0, scene 7) takes its DPs from the point's seeding_file, the relaxed
seeding cytosol ran, placed as place_in_cell places it; Table A3's DP-DP pair
(scene.set_dp_pairs) and Table A4's F*_soft between a DP and each membrane node (ESPResSo's
soft sphere a*, n*, cutoff c*); one friction for nodes and DPs (4.2 has one), so the point
must couple both alike.

usage: pypresso tweezers.py RESULT INDEX TAG MESH_PREFIX OUT
"""
import math

import numpy as np

import cell_contents
import scene
from cell_contents import NODE


def diameters(x):
    """Extent along x (d_a) and y (d_t), as cytosol measures them."""
    return float(x[:, 0].max() - x[:, 0].min()), float(x[:, 1].max() - x[:, 1].min())


def area_volume(x, triangles):
    """The closed mesh's area and enclosed volume (divergence theorem, whatever the winding)."""
    a, b, c = (x[triangles[:, k]] for k in range(3))
    cross = np.cross(b - a, c - a)
    return 0.5 * np.linalg.norm(cross, axis=1).sum(), abs(np.einsum("ij,ij->i", a, cross).sum()) / 6.0


def end_nodes(x, fraction, sign):
    """The share `fraction` of nodes with the largest (sign +1) or smallest (-1) x."""
    n = max(1, int(math.floor(fraction * len(x) + 0.5)))
    return list(np.argsort(-sign * x[:, 0], kind="stable")[:n])


def release_ratio(lam, lam_max):
    """Eq. (7)."""
    return (lam * lam - 1) * (lam_max * lam_max + 1) / ((lam * lam + 1) * (lam_max * lam_max - 1))


def fit_relaxation(t, r, window):
    """t_c of exp(-t / t_c) by least squares, t_c_free and A of ln r = ln A - t / t_c, and the
    first 1/e crossing: the three readings of harness/measure/relaxation_fit.hpp."""
    t, r = np.asarray(t), np.asarray(r)
    keep = (t <= window) & (r > 0)
    tw, rw = t[keep], r[keep]
    slope, intercept = np.polyfit(tw, np.log(rw), 1)
    k = max(-slope, 1e-30)
    for _ in range(50):  # Newton on sum (r - exp(-k t))^2, from the log-slope guess
        e = np.exp(-k * tw)
        g = np.sum((e - rw) * (-tw * e))
        h = np.sum(tw * tw * e * (2 * e - rw))
        if h <= 0:
            break
        step = g / h
        k = max(0.5 * k, k - step)
        if abs(step) < 1e-12 * k:
            break
    t_1e = 0.0
    for i in range(1, len(r)):
        if r[i] < math.exp(-1) <= r[i - 1]:
            t_1e = t[i - 1] + (t[i] - t[i - 1]) * (r[i - 1] - math.exp(-1)) / (r[i - 1] - r[i])
            break
    return {"t_c_s": 1 / k, "t_c_free_s": -1 / slope, "t_c_amplitude": math.exp(intercept),
            "t_1e_s": t_1e}


def main(result_path, index, tag, mesh_prefix, out_path):
    result, point = scene.load_point(result_path, int(index))
    p = point["parameters"]
    box = [p["box_x_um"], p["box_y_um"], p["box_z_um"]]
    walls = (False, False, False)
    system = scene.make_system(box, p["dt_us"], walls, scene.CELL_BOND_REACH_UM)
    gamma = scene.one_friction(point)
    scene.add_fluid(system, p, box, walls, gamma)
    cell = scene.add_cell(system, p, mesh_prefix, 0.5 * np.array(box), NODE)
    ids = np.array(scene.node_ids(cell))
    dps = cell_contents.add_cytosol(system, p, mesh_prefix, 0.5 * np.array(box)) if p.get("phi", 0.0) > 0 else None
    triangles = np.loadtxt(mesh_prefix + "triangles.dat", dtype=int)
    rest = area_volume(scene.positions(system, ids), triangles)
    if dps is not None:
        seed_pairs = cell_contents.dp_pairs(scene.positions(system, dps), p["r_h_um"])
    x = scene.positions(system, ids)
    F = p["force_nN"]
    loaded = []
    for sign in (+1, -1):
        end = ids[end_nodes(x, p["end_fraction"], sign)]
        system.part.by_ids(list(end)).ext_force = [[sign * F / len(end), 0.0, 0.0]] * len(end)
        loaded.append(len(end))
    clock = scene.Clock()
    t_us, d_a, d_t = [], [], []

    def probe():
        a, t = diameters(scene.positions(system, ids))
        t_us.append(system.time)
        d_a.append(a)
        d_t.append(t)
        return a

    steady = scene.Steady(p, halfway_key="steady_halfway_tol").run(system, probe)
    a, t = diameters(scene.positions(system, ids))
    measured = {"d_a_um": a, "d_t_um": t, "stretch_converged": 1.0 if steady["converged"] else 0.0,
                "stretch_change_rel": steady["change_rel"],
                "stretch_halfway_rel": steady["halfway_rel"],
                "stretch_ms": 1e-3 * p["dt_us"] * steady["steps"],
                "coupling_gamma_pg_us": gamma, "loaded_nodes_per_end": loaded[0]}
    stretched = area_volume(scene.positions(system, ids), triangles)
    measured.update({"area_rel": stretched[0] / rest[0], "volume_rel": stretched[1] / rest[1]})
    if dps is not None:
        x_dp = scene.positions(system, dps)
        measured.update({"n_dps": len(dps), "seed_pairs": seed_pairs,
                         "pairs_stretched": cell_contents.dp_pairs(x_dp, p["r_h_um"]),
                         "leaks_stretched": cell_contents.outside(x_dp, scene.positions(system, ids), triangles)})
    series = {"t_us": t_us, "d_a_um": d_a, "d_t_um": d_t}
    steps = steady["steps"]
    if p["release_us"] > 0:
        system.part.by_ids(list(ids)).ext_force = [[0.0, 0.0, 0.0]] * len(ids)
        every = int(p["release_sample_every"])
        n = int(math.ceil(p["release_us"] / p["dt_us"] / every))
        lam_max = a / t
        t0 = system.time
        t_s, ratio = [0.0], [1.0]
        for _ in range(n):
            system.integrator.run(every)
            ra, rt = diameters(scene.positions(system, ids))
            t_s.append((system.time - t0) * 1e-6)
            ratio.append(release_ratio(ra / rt, lam_max))
        steps += n * every
        measured.update(fit_relaxation(t_s, ratio, p["fit_window_us"] * 1e-6))
        measured["lambda_max"] = lam_max
        measured["ratio_end"] = ratio[-1]
        series.update({"t_s": t_s, "ratio": ratio})
    scene.write_point(out_path, system, "tweezers", result["case"], tag, p, measured, series, steps,
                      clock.wall_s(), __file__)
    print(f"tweezers {tag}: d_a {a:.3f} d_t {t:.3f} um"
          + (f", t_c {measured['t_c_s'] * 1e3:.3f} ms" if "t_c_s" in measured else "")
          + f" ({steps} steps, {clock.wall_s():.0f} s)")


if __name__ == "__main__":
    scene.script(main, __doc__, 5)
