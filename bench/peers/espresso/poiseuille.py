"""Scene 2, the empty channel in ESPResSo 4.2.2: the sanity of the peer's units, walls and
forcing. The channel of a cytosol empty_channel_viscosity point (grid, time step, viscosity,
channel height between walls normal to y, periodic x and z of width_um) driven by a uniform
body force along x (ESPResSo 4.2 has no per-node force for the mirrored Couette's layer):
a Poiseuille flow. Read as cytosol reads its channels: the viscosity that the steady profile
gives with the walls where both codes put them (half-way, at 0 and H), and the walls that a
free parabola puts (their offset in um shows a wall position that depends on tau).

usage: pypresso poiseuille.py RESULT INDEX TAG OUT [center_velocity_mm_s, default 1]
"""

import numpy as np

import scene


def main(result_path, index, tag, out_path, u_max_mm_s="1"):
    result, point = scene.load_point(result_path, int(index))
    p = point["parameters"]
    H, W = p["channel_height_um"], p["width_um"]
    eta = p["viscosity_mPas"]
    # the body force density that gives u_max at the centre: g H^2 / (8 eta) = u_max
    g = 8 * eta * float(u_max_mm_s) * 1e-3 / (H * H)
    box = [W, H, W]
    walls = (False, True, False)
    system = scene.make_system(box, p["dt_us"], walls)
    lbf = scene.add_fluid(system, p, box, walls, 0.0, force_density=(g, 0.0, 0.0))
    nodes = int(round(H))
    y = np.arange(nodes) + 0.5  # cytosol's node centres; the walls at 0 and H

    def profile():
        return np.array([lbf[0, j + 1, 0].velocity[0] for j in range(nodes)])

    clock = scene.Clock()
    # about ten viscous times H^2 / nu, probed as cytosol probes its channels
    steps_per_probe = 2000
    t_us, u_centre = [], []
    steady = {"steps": 0, "converged": False, "change_rel": 1.0}
    prev = None
    while steady["steps"] < 400000:
        system.integrator.run(steps_per_probe)
        steady["steps"] += steps_per_probe
        u = profile()
        t_us.append(system.time)
        u_centre.append(u[nodes // 2] * 1e3)
        if prev is not None:
            steady["change_rel"] = float(np.max(np.abs(u - prev)) / np.max(np.abs(u)))
            if steady["change_rel"] < 1e-7:
                steady["converged"] = True
                break
        prev = u
    u = profile()
    shape = y * (H - y)  # u = g / (2 eta) y (H - y) with the walls at 0 and H
    c = float(np.dot(shape, u) / np.dot(shape, shape))
    free = np.polyfit(y, u, 2)
    roots = np.sort(np.roots(free).real)
    measured = {"viscosity_mPas": g / (2 * c), "viscosity_rel": g / (2 * c) / eta,
                "centre_velocity_mm_s": float(u[nodes // 2]) * 1e3,
                "wall_offset_um": float(0.5 * ((roots[0] - 0.0) + (H - roots[1]))),
                "body_force_density_nN_um3": g, "converged": 1.0 if steady["converged"] else 0.0}
    scene.write_point(out_path, system, "channel", result["case"], tag, p, measured,
                      {"y_um": list(y), "u_mm_s": list(u * 1e3), "t_us": t_us,
                       "u_centre_mm_s": u_centre}, steady["steps"], clock.wall_s(), __file__)
    print(f"channel {tag}: viscosity {measured['viscosity_mPas']:.5f} mPa s, walls off by "
          f"{measured['wall_offset_um']:+.4f} um ({steady['steps']} steps, {clock.wall_s():.0f} s)")


if __name__ == "__main__":
    scene.script(main, __doc__, 4, 5)
