"""Scene 8, the falling-sphere viscometer in a DP suspension (Section 5.2.2, Table 4) in ESPResSo
4.2.2: a point of a cytosol drag_in_suspension result rebuilt there as cytosol runs it
(harness/protocols/drag_in_suspension.cpp): first the sphere in the same walled box without
DPs, to cytosol's steady criterion (stokes_drag.py's scene: the boundary correction at this
R / L); then a fresh fluid and sphere with the DPs of the point's seeding_file (cytosol's
relaxed seeding), Table A3's DP-DP pair (scene.set_dp_pairs), the DPs' mirror-image repulsion
from the walls and Table A4's outer F*_soft between a DP and each sphere node (a* 0.128, n*
1.5, c* = outer_c_star_r_h r_h), nodes and DPs at one friction (4.2 has one), run warmup_steps
and averaged over average_steps, the nodes' mean x-velocity sampled every sample_every steps.
Read as cytosol reads it: F / (6 pi R v_corrected), v_corrected = v v_inf / v_empty.

usage: pypresso suspension.py RESULT INDEX TAG MESH_PREFIX OUT
"""
import math

import numpy as np

import scene
import stokes_drag

NODE, DP, WALL = 0, 1, 2
A_OUTER, N_OUTER = 0.128, 1.5  # Table A4, outer


def add_suspension(system, p, walls):
    """The DPs of the point's seeding file (cytosol's frame, one cell in from each wall) with
    their pairs, walls and the outer F*_soft with the sphere's nodes; their ids."""
    if p.get("outer_gamma_dpd", 0.0) > 0:
        raise scene.PointError("outer_gamma_dpd > 0: a DP-node dissipation this script does not build")
    c_star = p["outer_c_star_r_h"] * p["r_h_um"]
    x = scene.read_seeding(p, c_star)
    first = len(system.part.all())
    system.part.add(pos=x + scene.shift(walls), type=[DP] * len(x), mass=[p["dp_mass_pg"]] * len(x))
    scene.set_dp_pairs(system, DP, p)
    scene.add_dp_walls(system, DP, WALL, [p["box_um"]] * 3, walls, p["r_h_um"])
    system.non_bonded_inter[DP, NODE].soft_sphere.set_params(a=A_OUTER, n=N_OUTER, cutoff=c_star, offset=0.0)
    return np.arange(first, first + len(x))


def main(result_path, index, tag, mesh_prefix, out_path):
    result, point = scene.load_point(result_path, int(index))
    p = point["parameters"]
    L, R, F = p["box_um"], p["sphere_radius_um"], p["force_nN"]
    walls = (True, True, True)
    gamma = scene.one_friction(point)
    system = scene.make_system([L] * 3, p["dt_us"], walls, scene.CELL_BOND_REACH_UM)
    system.cell_system.skin = 0.2 * p["r_h_um"]
    clock = scene.Clock()

    # the empty box: the boundary correction at this R / L
    ids = stokes_drag.add_sphere(system, p, gamma, mesh_prefix, walls)
    steady, empty_series = stokes_drag.terminal(system, p, ids)
    v_empty = scene.velocities(system, ids)[:, 0].mean()
    v_inf = F / (6 * math.pi * p["viscosity_mPas"] * R)

    # the suspension, from rest in a fresh fluid
    system.part.clear()
    system.actors.clear()
    system.lbboundaries.clear()
    system.thermostat.turn_off()
    system.time = 0.0
    ids = stokes_drag.add_sphere(system, p, gamma, mesh_prefix, walls)
    dps = add_suspension(system, p, walls)
    every = int(p["sample_every"])
    x0 = scene.positions(system, ids)[:, 0].mean()
    t_us, v_mm_s, v = [], [], []
    warmup, average = int(p["warmup_steps"]), int(p["average_steps"])
    for s in range(0, warmup + average, every):
        system.integrator.run(every)
        vx = scene.velocities(system, ids)[:, 0].mean()
        t_us.append(system.time)
        v_mm_s.append(vx * 1e3)
        if s + every > warmup:
            v.append(vx)
    v_mean, v_err = scene.block_mean(v, int(p["blocks"]))
    v_corr = v_mean * v_inf / v_empty
    eta = F / (6 * math.pi * R * v_corr)
    half = len(v) // 2
    x_dp = scene.positions(system, dps) - scene.shift(walls)
    centre = scene.positions(system, ids).mean(axis=0) - scene.shift(walls)
    measured = {"viscosity_mPas": eta, "viscosity_mPas_stderr": eta * v_err / v_mean,
                "relative_viscosity": eta / p["viscosity_mPas"],
                "viscosity_uncorrected_mPas": F / (6 * math.pi * R * v_mean),
                "velocity_mm_s": v_mean * 1e3, "velocity_corrected_mm_s": v_corr * 1e3,
                "velocity_drift_rel": (np.mean(v[half:]) - np.mean(v[:half])) / v_mean,
                "travel_um": scene.positions(system, ids)[:, 0].mean() - x0,
                "empty_box_velocity_mm_s": v_empty * 1e3, "empty_box_converged": 1.0 if steady["converged"] else 0.0,
                "velocity_ratio": v_empty / v_inf, "n_particles": len(dps),
                "leaks_end": int((np.linalg.norm(x_dp - centre, axis=1) < R).sum()),
                "coupling_gamma_pg_us": gamma, "dp_coupling_gamma_pg_us": gamma}
    steps = steady["steps"] + warmup + average
    scene.write_point(out_path, system, "suspension", result["case"], tag, p, measured,
                      {"t_us": t_us, "v_mm_s": v_mm_s, "empty_box_t_us": empty_series["t_us"],
                       "empty_box_v_mm_s": empty_series["v_mm_s"]}, steps, clock.wall_s(), __file__)
    print(f"suspension {tag}: viscosity {eta:.4f} +- {eta * v_err / v_mean:.4f} mPa s, v {v_mean * 1e3:.4f} "
          f"mm/s (empty {v_empty * 1e3:.4f}), {len(dps)} DPs ({steps} steps, {clock.wall_s():.0f} s)")


if __name__ == "__main__":
    scene.script(main, __doc__, 5)
