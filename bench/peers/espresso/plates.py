"""Scene 5, the parallel plates with DPs (Section 5.2.1, Figure 2b, Table A5) in ESPResSo 4.2.2: a
point of a cytosol parallel_plates result rebuilt there: the mirrored Couette channel (walls
normal to z at 0 and H, periodic x and y of width_um), the DPs of the point's seeding_file
(cytosol's relaxed seeding) or, without one, the same count seeded uniformly and relaxed by
ESPResSo's own steepest descent under Table A3's soft sphere and the DP-wall repulsion cytosol
uses (the soft sphere of the DP's mirror image: a / 2^(n+1), n, cutoff r_h),
then Table A3's hat (gamma_dpd > 0; else the soft sphere) with DPD of constant weight and
cutoff 2 r_h, kT = 0; the DPs within wall_layer_rh r_h of a wall fixed, those within half of
forced_layer_rh r_h of the middle carrying the layer stress along x, every DP coupled to the
fluid with cytosol's DP friction. Read as cytosol reads it (harness/protocols/parallel_plates.cpp):
sigma / (2 slope) from the bulk slope of the mirrored halves' layer-mean velocity, sampled every
sample_every steps after warmup_steps; and the paper's u_mid / h beside it.

usage: pypresso plates.py RESULT INDEX TAG OUT
"""
import math

import numpy as np

import scene

DP, WALL = 0, 1
KPA_PER_SIM_STRESS = 1e3  # 1 nN/um^2 = 1000 Pa


def main(result_path, index, tag, out_path):
    result, point = scene.load_point(result_path, int(index))
    p = point["parameters"]
    if p["dp_coupling_rule"] != "fixed":
        raise scene.PointError("this script takes the fixed DP-fluid friction")
    H, W = p["channel_height_um"], p["width_um"]
    r_h, phi = p["r_h_um"], p["phi"]
    sigma = p["layer_stress_Pa"] / KPA_PER_SIM_STRESS
    walls = (False, False, True)
    box = [W, W, H]
    system = scene.make_system(box, p["dt_us"], walls)
    system.cell_system.skin = 0.2 * r_h
    lo = 1.0  # the lower wall in ESPResSo's frame

    # the seeding: cytosol's (the point's seeding_file), else cytosol's count, uniform, relaxed
    # by ESPResSo's minimiser
    scene.add_dp_walls(system, DP, WALL, box, walls, r_h)
    relax_steps = 0
    if p.get("seeding_file"):
        x = scene.read_seeding(p, 0.0)
        n = len(x)
        system.part.add(pos=x + scene.shift(walls), type=[DP] * n, mass=[p["dp_mass_pg"]] * n)
    else:
        n = int(round(phi * W * W * H / (4.0 / 3.0 * math.pi * r_h ** 3)))
        rng = np.random.default_rng(int(p["seed"]))
        x = rng.random((n, 3)) * np.array(box) + scene.shift(walls)
        system.part.add(pos=x, type=[DP] * n, mass=[p["dp_mass_pg"]] * n)
        a, n_ss = scene.SOFT_SPHERE_A, scene.SOFT_SPHERE_N
        system.non_bonded_inter[DP, DP].soft_sphere.set_params(a=a, n=n_ss, cutoff=2 * r_h, offset=0.0)
        contact = a * n_ss * (2 * r_h) ** -(n_ss + 1)
        system.integrator.set_steepest_descent(f_max=1e-3 * contact, gamma=0.1 * r_h / contact,
                                               max_displacement=0.1 * r_h)
        relax_steps = system.integrator.run(200000)
        system.integrator.set_vv()
    scene.set_dp_pairs(system, DP, p)

    # the layers: fixed at the walls, forced in the middle
    z = system.part.all().pos[:, 2] - lo
    wall_layer, half_forced = p["wall_layer_rh"] * r_h, 0.5 * p["forced_layer_rh"] * r_h
    fixed = np.flatnonzero((z < wall_layer) | (z > H - wall_layer))
    forced = np.flatnonzero((np.abs(z - 0.5 * H) < half_forced) & ~((z < wall_layer) | (z > H - wall_layer)))
    system.part.all().v = np.zeros((n, 3))
    system.part.by_ids(list(map(int, fixed))).fix = [[True] * 3] * len(fixed)
    f = sigma * W * W / len(forced)
    system.part.by_ids(list(map(int, forced))).ext_force = [[f, 0.0, 0.0]] * len(forced)
    lbf = scene.add_fluid(system, p, box, walls, p["dp_coupling_pg_us"])

    nz = int(round(H))
    every = int(p["sample_every"])

    def layers():
        u = np.array(lbf[:, :, :].velocity)  # (nx, ny, nz + 2, 3) with the boundary layers
        return u[:, :, 1:nz + 1, 0].mean(axis=(0, 1))

    k_fit = [k for k in range(nz // 2) if wall_layer + r_h < k + 0.5 < 0.5 * H - half_forced - r_h]
    z_fit = np.array([k + 0.5 for k in k_fit])
    clock = scene.Clock()
    for _ in range(int(p["warmup_steps"]) // every):
        system.integrator.run(every)
    slopes, u_mid, profile = [], [], np.zeros(nz)
    samples = int(p["average_steps"]) // every
    for _ in range(samples):
        system.integrator.run(every)
        u = layers()
        mirrored = 0.5 * np.array([u[k] + u[nz - 1 - k] for k in k_fit])
        slopes.append(np.polyfit(z_fit, mirrored, 1)[0])
        u_mid.append(u[nz // 2])
        profile += u / samples
    sl, sl_err = scene.block_mean(slopes)
    um, um_err = scene.block_mean(u_mid)
    h = 0.5 * H
    eta = sigma / (2 * sl)
    half = len(slopes) // 2
    eta_uh = sigma * (h - 2 * half_forced / 4) / (2 * um)
    measured = {"viscosity_mPas": eta, "viscosity_mPas_stderr": eta * sl_err / sl,
                "shear_rate_s": sl * 1e6,
                "viscosity_drift_rel": (sigma / (2 * np.mean(slopes[half:])) - sigma / (2 * np.mean(slopes[:half])))
                / eta,
                "relative_viscosity": eta / p["viscosity_mPas"], "viscosity_uh_mPas": eta_uh,
                "viscosity_uh_mPas_stderr": eta_uh * um_err / um, "shear_rate_uh_s": um / h * 1e6,
                "n_particles": n, "n_fixed": len(fixed), "n_forced": len(forced),
                "relax_steps": relax_steps, "coupling_gamma_pg_us": p["dp_coupling_pg_us"]}
    steps = int(p["warmup_steps"]) + samples * every
    scene.write_point(out_path, system, "plates", result["case"], tag, p, measured,
                      {"z_um": [k + 0.5 for k in range(nz)], "u_mm_s": list(profile * 1e3),
                       "u_mid_mm_s": [u * 1e3 for u in u_mid]}, steps, clock.wall_s(), __file__)
    print(f"plates {tag}: viscosity {eta:.4f} +- {eta * sl_err / sl:.4f} mPa s (u/h {eta_uh:.4f}), "
          f"{n} DPs, {len(fixed)} fixed, {len(forced)} forced ({steps} steps, {clock.wall_s():.0f} s)")


if __name__ == "__main__":
    scene.script(main, __doc__, 4)
