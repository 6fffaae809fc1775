"""ESPResSo 4.2.2's step rates for bench/peers/run, on the scenes cytosol benchmarks:
  lb N STEPS    a periodic N^3 LB fluid at rest (Table A1's grid, time step and viscosity):
                prints MLUPS=..., beside bench_fluid's BM_FluidStep/N^3 double
  rbc MESH STEPS  the tweezers' scene without DPs: the stored ESPResSo point release_rule
                (reference/espresso/tweezers.json: the 1002-node RBC from cytosol's PyOIF files
                MESH, Table A2, the rule's friction) in its periodic box at dt 0.05 us, unloaded:
                prints ms_per_step=... and node_steps_per_s=..., beside bench_rbc's BM_RbcStep/phi0
The first 10% of the steps are not timed (start-up)."""
import json
import os
import sys
import time

import numpy as np

import scene

TABLE_A1 = {"grid_um": 1.0, "dt_us": 0.05, "viscosity_mPas": 1.2, "density_pg_um3": 1.0}
STORED = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "reference", "espresso",
                      "tweezers.json")


def timed(system, steps):
    system.integrator.run(max(1, steps // 10))
    t0 = time.perf_counter()
    system.integrator.run(steps)
    return time.perf_counter() - t0


def main(what, arg, steps):
    steps = int(steps)
    if what == "lb":
        n = int(arg)
        system = scene.make_system([n] * 3, TABLE_A1["dt_us"], (False,) * 3)
        scene.add_fluid(system, TABLE_A1, [n] * 3, (False,) * 3, 0.0)
        print(f"MLUPS={n ** 3 * steps / timed(system, steps) * 1e-6:.4g}")
    elif what == "rbc":
        with open(STORED) as f:
            point = next(p for p in json.load(f)["points"] if p["tag"] == "release_rule")
        p = {**point["parameters"], "dt_us": TABLE_A1["dt_us"]}
        box = [p["box_x_um"], p["box_y_um"], p["box_z_um"]]
        system = scene.make_system(box, p["dt_us"], (False,) * 3, scene.CELL_BOND_REACH_UM)
        scene.add_fluid(system, p, box, (False,) * 3, point["measured"]["coupling_gamma_pg_us"])
        cell = scene.add_cell(system, p, arg, 0.5 * np.array(box))
        s = timed(system, steps)
        print(f"ms_per_step={1e3 * s / steps:.4g} node_steps_per_s={len(cell.mesh.points) * steps / s:.4g}")
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    scene.script(main, __doc__, 3)
