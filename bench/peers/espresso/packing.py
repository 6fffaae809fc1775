"""Scene 6, the DPs packed inside the RBC (Section 4, Table 3's RBC column) in ESPResSo 4.2.2:
the relaxed seeding of a cytosol optical_tweezers point (its seeding_file) in its cell, the
membrane's nodes fixed where cytosol placed them, relaxed again by ESPResSo's own steepest
descent under the forces cytosol relaxed it with (Table A3's DP-DP soft sphere, Table A4's
F*_soft between a DP and each node, c* = c_star_r_h r_h); then d_min and the pairs closer than
2 r_h. A packing that cytosol's relaxation left jammed and ESPResSo's minimiser opens says the
relaxation is short; one that stays jammed says the room is (the cell and c*), not the code.

usage: pypresso packing.py RESULT INDEX TAG MESH_PREFIX OUT
"""
import numpy as np

import cell_contents
import scene
from cell_contents import NODE

MAX_STEPS = 200000


def d_min(x):
    d2 = ((x[:, None, :] - x[None, :, :]) ** 2).sum(axis=2)
    return float(np.sqrt(d2[np.triu_indices(len(x), 1)].min()))


def main(result_path, index, tag, mesh_prefix, out_path):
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
    # gamma_dpd 0: the DP-DP pair is the relaxation's, Table A3's soft sphere
    dps = cell_contents.add_cytosol(system, {**p, "gamma_dpd": 0.0}, mesh_prefix, centre)
    triangles = np.loadtxt(mesh_prefix + "triangles.dat", dtype=int)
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
    measured = {"n_dps": len(dps),
                "seed_pairs_cytosol": cell_contents.dp_pairs(x0, r_h), "seed_d_min_um_cytosol": d_min(x0),
                "n_pairs": cell_contents.dp_pairs(x, r_h), "d_min_um": d_min(x),
                "leaks": cell_contents.outside(x, nodes, triangles),
                "relax_steps": steps, "max_force_over_contact": float(f.max() / contact),
                "moved_mean_um": float(moved.mean()), "moved_max_um": float(moved.max())}
    scene.write_point(out_path, system, "packing", result["case"], tag, p, measured,
                      {"moved_um": sorted(moved.tolist())}, steps, clock.wall_s(), __file__)
    print(f"packing {tag}: {measured['seed_pairs_cytosol']} pairs as cytosol relaxed them, "
          f"{measured['n_pairs']} after ESPResSo's minimiser ({steps} steps, d_min "
          f"{measured['seed_d_min_um_cytosol']:.4f} -> {measured['d_min_um']:.4f} um, "
          f"{measured['leaks']} leaks, {clock.wall_s():.0f} s)")


if __name__ == "__main__":
    scene.script(main, __doc__, 5)
