"""Scene 1, the Stokes drag (Section 5.2.2, Table 2) in ESPResSo 4.2.2: a point of a cytosol
drag_sphere result rebuilt there (the same cube with walls on every face, the same 304-node
sphere from cytosol's mesh files, Table A2's sphere moduli, node mass, IB-DC friction, force
and time step) and run to the same steady criterion; the sphere's velocity is probed as
cytosol probes it (the nodes' mean x-velocity every check_every steps).

usage: pypresso stokes_drag.py RESULT INDEX TAG MESH_PREFIX OUT
"""
import math

import numpy as np

import scene


def add_sphere(system, p, gamma, mesh_prefix, walls):
    """The fluid with its walls, the sphere at the box's centre and its load; its node ids."""
    L = p["box_um"]
    scene.add_fluid(system, p, [L] * 3, walls, gamma)
    centre = 0.5 * np.array([L] * 3) + scene.shift(walls)
    ids = scene.node_ids(scene.add_cell(system, p, mesh_prefix, centre))
    per_node = p["force_nN"] / len(ids)
    system.part.by_ids(ids).ext_force = [[per_node, 0.0, 0.0]] * len(ids)
    return ids


def terminal(system, p, ids):
    """Run to cytosol's steady criterion on the nodes' mean x-velocity, probed every
    check_every steps: the steady run's record and the probes (t_us, v_mm_s)."""
    t_us, v_mm_s = [], []

    def probe():
        v = scene.velocities(system, ids)[:, 0].mean()
        t_us.append(system.time)
        v_mm_s.append(v * 1e3)
        return v

    steady = scene.Steady(p).run(system, probe)
    return steady, {"t_us": t_us, "v_mm_s": v_mm_s}


def main(result_path, index, tag, mesh_prefix, out_path):
    result, point = scene.load_point(result_path, int(index))
    p = point["parameters"]
    m = point["measured"]
    L = p["box_um"]
    walls = (True, True, True)
    system = scene.make_system([L] * 3, p["dt_us"], walls, scene.CELL_BOND_REACH_UM)
    gamma = m["coupling_gamma_pg_us"]  # what cytosol used: the rule's value for this mesh, or fixed
    ids = add_sphere(system, p, gamma, mesh_prefix, walls)
    clock = scene.Clock()
    x0 = scene.positions(system, ids).mean(axis=0)
    steady, series = terminal(system, p, ids)
    v = scene.velocities(system, ids)[:, 0].mean()
    v_inf = p["force_nN"] / (6 * math.pi * p["viscosity_mPas"] * p["sphere_radius_um"])
    R = p["sphere_radius_um"]
    measured = {
        "terminal_velocity_mm_s": v * 1e3,
        "v_inf_mm_s": v_inf * 1e3,
        "velocity_ratio": v / v_inf,
        "boundary_effect_pct": 100 * (v / v_inf - 1),
        "R_over_L": R / L,
        "coupling_gamma_pg_us": gamma,
        "displacement_um": float(np.linalg.norm(scene.positions(system, ids).mean(axis=0) - x0)),
        "converged": 1.0 if steady["converged"] else 0.0,
        "steady_change_rel": steady["change_rel"],
        "nodes": len(ids),
    }
    scene.write_point(out_path, system, "stokes_drag", result["case"], tag, p, measured,
                      series, steady["steps"], clock.wall_s(), __file__)
    print(f"stokes_drag {tag}: v_term {v * 1e3:.4f} mm/s ({steady['steps']} steps, "
          f"{clock.wall_s():.0f} s)")


if __name__ == "__main__":
    scene.script(main, __doc__, 5)
