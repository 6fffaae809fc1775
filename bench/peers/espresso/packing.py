"""Scene 6, the DPs packed inside the RBC (Section 4, Table 3's RBC column) in ESPResSo 4.2.2:
the relaxed seeding of a cytosol optical_tweezers point (its seeding_file) in its cell, the
membrane's nodes fixed where cytosol placed them, relaxed again by ESPResSo's own steepest
descent under the forces cytosol relaxed it with (Table A3's DP-DP soft sphere, Table A4's
F*_soft between a DP and each node, c* = c_star_r_h r_h); then d_min and the pairs closer than
2 r_h. A packing that cytosol's relaxation left jammed and ESPResSo's minimiser opens says the
relaxation is short; one that stays jammed says the room is (the cell and c*), not the code.

With SEEDING "own", ESPResSo seeds the same count itself (uniform in the cell beyond c* of
every node, drawn with the point's seed) and relaxes from there: a packing independent of
cytosol's seeding and relaxation.

usage: pypresso packing.py RESULT INDEX TAG MESH_PREFIX OUT [SEEDING: cytosol (default) | own]
"""
import numpy as np

import cell_contents
import scene
from cell_contents import NODE

MAX_STEPS = 200000


def d_min(x):
    d2 = ((x[:, None, :] - x[None, :, :]) ** 2).sum(axis=2)
    return float(np.sqrt(d2[np.triu_indices(len(x), 1)].min()))


def own_seeds(n, nodes, triangles, c_star, seed):
    """n points uniform in the mesh's bounding box, kept where inside the mesh and beyond c* of
    every node (cytosol's rule for a seed), drawn in batches."""
    rng = np.random.default_rng(seed)
    lo, hi = nodes.min(axis=0), nodes.max(axis=0)
    kept = []
    while sum(len(k) for k in kept) < n:
        x = lo + rng.random((1000, 3)) * (hi - lo)
        near = ((x[:, None, :] - nodes[None, :, :]) ** 2).sum(axis=2).min(axis=1) < c_star ** 2
        x = x[~near]
        inside = np.ones(len(x), bool)
        inside[cell_contents.outside_mask(x, nodes, triangles)] = False
        kept.append(x[inside])
    return np.concatenate(kept)[:n]


def main(result_path, index, tag, mesh_prefix, out_path, seeding="cytosol"):
    result, point = scene.load_point(result_path, int(index))
    p = point["parameters"]
    box = [p["box_x_um"], p["box_y_um"], p["box_z_um"]]
    system = scene.make_system(box, p["dt_us"], (False, False, False))
    r_h = p["r_h_um"]
    system.cell_system.skin = 0.2 * r_h
    centre = 0.5 * np.array(box)
    nodes = np.loadtxt(mesh_prefix + "nodes.dat")
    nodes = nodes - nodes.mean(axis=0) + centre
    system.part.add(pos=nodes, type=[NODE] * len(nodes), fix=[[True] * 3] * len(nodes))
    triangles = np.loadtxt(mesh_prefix + "triangles.dat", dtype=int)
    x = cell_contents.seeded_in_cell(p, mesh_prefix, centre)
    if seeding == "own":
        x = own_seeds(len(x), nodes, triangles, p["c_star_r_h"] * r_h, int(p["seed"]))
    elif seeding != "cytosol":
        raise scene.PointError(f"SEEDING {seeding!r}: expected cytosol or own")
    # gamma_dpd 0: the DP-DP pair is the relaxation's, Table A3's soft sphere
    dps = cell_contents.add_dps(system, {**p, "gamma_dpd": 0.0}, x)
    x0 = scene.positions(system, dps)
    clock = scene.Clock()
    a, n = scene.SOFT_SPHERE_A, scene.SOFT_SPHERE_N
    # cytosol's relaxation (particles::relax): its force at "contact" 0.9 x 2 r_h, its step
    # 0.02 r_h at that force and 0.1 r_h at most, its tolerance 1e-3 of it; its 200,000 at most
    contact = a * n * (0.9 * 2 * r_h) ** -(n + 1)
    system.integrator.set_steepest_descent(f_max=1e-3 * contact, gamma=0.02 * r_h / contact,
                                           max_displacement=0.1 * r_h)
    steps = system.integrator.run(MAX_STEPS)
    x = scene.positions(system, dps)
    f = np.linalg.norm(np.array(system.part.by_ids(list(dps)).f), axis=1)
    moved = np.linalg.norm(x - x0, axis=1)
    measured = {"n_dps": len(dps), "seeding": seeding,
                "seed_pairs_before": cell_contents.dp_pairs(x0, r_h), "seed_d_min_um_before": d_min(x0),
                "n_pairs": cell_contents.dp_pairs(x, r_h), "d_min_um": d_min(x),
                "leaks": cell_contents.outside(x, nodes, triangles),
                "relax_steps": steps, "max_force_over_contact": float(f.max() / contact),
                "moved_mean_um": float(moved.mean()), "moved_max_um": float(moved.max())}
    scene.write_point(out_path, system, "packing", result["case"], tag, p, measured,
                      {"moved_um": sorted(moved.tolist())}, steps, clock.wall_s(), __file__)
    print(f"packing {tag}: {measured['seed_pairs_before']} pairs in the {seeding} seeding, "
          f"{measured['n_pairs']} after ESPResSo's minimiser ({steps} steps, d_min "
          f"{measured['seed_d_min_um_before']:.4f} -> {measured['d_min_um']:.4f} um, "
          f"{measured['leaks']} leaks, {clock.wall_s():.0f} s)")


if __name__ == "__main__":
    scene.script(main, __doc__, 5, 6)
