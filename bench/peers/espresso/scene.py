"""What the ESPResSo 4.2.2 scene scripts share: a cytosol point read from its result, the box,
the LB fluid with its walls, an OIF cell from cytosol's mesh files, the steady criterion,
and the result with its provenance. Run under ESPResSo's pypresso (bench/peers/espresso/run).

cytosol's scenes in ESPResSo's terms (simulation units: um, us, pg, as both codes use):
- A box of L grid cells with walls on an axis becomes L + 2 cells with one boundary layer on
  each face (PyOIF's own channels do so), halfway bounce-back walls at 1 and L + 1: every
  cytosol position is shifted by one grid cell on that axis.
- IB-DC coupling is the LB thermostat with kT = 0 (friction only); 4.2 has one gamma for
  every particle, so a scene couples one point set or several of the same friction.
- The LB is 4.2's CPU lattice with its default collision (MRT, bulk and ghost modes as 4.2
  sets them), not cytosol's TRT: that difference is part of what the comparison measures.
"""
import json
import math
import os
import platform
import subprocess
import sys
import time

import numpy as np

import espressomd
import espressomd.lb
import espressomd.version
import espressomd.lbboundaries
import espressomd.shapes
import object_in_fluid as oif

REQUIRED_FEATURES = ["EXTERNAL_FORCES", "MASS", "LB_BOUNDARIES"]


class PointError(Exception):
    pass


def load_point(result_path, index):
    """The resolved parameters and measures of point `index` of a cytosol result file."""
    with open(result_path) as f:
        result = json.load(f)
    points = result.get("points", [])
    if not 0 <= index < len(points):
        raise PointError(f"{result_path}: points[{index}]: the result has {len(points)} points")
    return result, points[index]


def make_system(box_um, dt_us, walls, bond_reach_um=0.0):
    """A System of the cytosol box `box_um` (walls: which axes have them), time step dt_us;
    bond_reach_um: how far a bond's partners may lie apart (a cell's OIF bonds)."""
    missing = [f for f in REQUIRED_FEATURES if f not in espressomd.features()]
    if missing:
        raise PointError(f"ESPResSo was built without {missing} (ci/deps-espresso sets them)")
    box = [b + (2.0 if w else 0.0) for b, w in zip(box_um, walls)]
    system = espressomd.System(box_l=box)
    system.time_step = dt_us
    system.cell_system.skin = 0.2
    # OIF bonds declare no cutoff: across MPI ranks their partners must lie in the ghost layer.
    # Only where there are bonds: 4.2.2 segfaults in lb_init_boundaries with a ghost layer
    # wider than a 4 um box.
    if bond_reach_um > 0:
        system.min_global_cut = bond_reach_um
    return system


def shift(walls):
    """cytosol position -> ESPResSo position: one grid cell in from each walled face."""
    return np.array([1.0 if w else 0.0 for w in walls])


def add_fluid(system, params, box_um, walls, gamma, force_density=(0.0, 0.0, 0.0)):
    """The LB fluid of the point (grid_um, dt_us, viscosity_mPas, density) with halfway walls on
    the flagged axes, and the IB-DC friction gamma (pg/us = nN s/m) on every particle."""
    agrid = params["grid_um"]
    if abs(agrid - 1.0) > 1e-12:
        raise PointError("the walls' layout assumes grid_um 1 (the paper's Table A1)")
    rho = params["density_pg_um3"]
    lbf = espressomd.lb.LBFluid(agrid=agrid, dens=rho, visc=params["viscosity_mPas"] / rho,
                                tau=params["dt_us"], kT=0.0)
    system.actors.add(lbf)
    for axis, w in enumerate(walls):
        if not w:
            continue
        normal = np.zeros(3)
        normal[axis] = 1.0
        far = box_um[axis] + 1.0
        system.lbboundaries.add(espressomd.lbboundaries.LBBoundary(
            shape=espressomd.shapes.Wall(normal=list(normal), dist=1.0)))
        system.lbboundaries.add(espressomd.lbboundaries.LBBoundary(
            shape=espressomd.shapes.Wall(normal=list(-normal), dist=-far)))
    # after the boundaries: 4.2.2 segfaults in lb_init_boundaries when a fluid created with a
    # body force gets its first boundary
    if any(force_density):
        lbf.ext_force_density = list(force_density)
    system.thermostat.set_lb(LB_fluid=lbf, gamma=gamma, seed=1)
    return lbf


def read_seeding(params, c_star_um):
    """The positions of the point's seeding_file, cytosol's relaxed seeding
    (harness/io/seeding_io.hpp), after checking that it was made with the point's phi, r_h and
    seed and this c* (the membrane repulsion it was relaxed against; 0: none)."""
    path = params.get("seeding_file", "")
    if not path or not os.path.exists(path):
        raise PointError("this point needs its seeding_file (the seeding cytosol ran)")
    with open(path) as f:
        header = f.readline().split()
    if header[:3] != ["#", "cytosol-seeding", "v2"]:
        raise PointError(f"{path}: not a cytosol-seeding v2 file")
    keys = dict(kv.split("=", 1) for kv in header[3:])
    if (float(keys["phi"]), float(keys["r_h_um"]), int(keys["seed"]), float(keys["c_star_um"])) != \
            (params["phi"], params["r_h_um"], int(params["seed"]), c_star_um):
        raise PointError(f"{path}: seeded with {keys}, not this point's")
    x = np.loadtxt(path, ndmin=2)
    if len(x) != int(keys["n"]):
        raise PointError(f"{path}: {len(x)} positions, the header says n={keys['n']}")
    return x


# Table A3's DP-DP pair: the soft sphere (a, n) and the hat's F_max, both of cutoff 2 r_h
SOFT_SPHERE_A, SOFT_SPHERE_N, HAT_F_MAX = 0.00032, 1.5, 0.6


def set_dp_pairs(system, dp_type, params):
    """Table A3's DP-DP pair between particles of dp_type as cytosol's dp_particles builds it:
    the hat with DPD of constant weight (cutoff 2 r_h, gamma_par = gamma_perp = gamma_dpd,
    kT 0) when gamma_dpd > 0, else the soft sphere; the conservative keys must name those."""
    r_h, g_dpd = params["r_h_um"], params["gamma_dpd"]
    if params["conservative"] != "hat" or params["conservative_without_dpd"] != "soft_sphere":
        raise PointError("the DP-DP pair is Table A3's hat (with DPD) or soft sphere (without)")
    pair = system.non_bonded_inter[dp_type, dp_type]
    if g_dpd > 0:
        pair.soft_sphere.set_params(a=0.0, n=SOFT_SPHERE_N, cutoff=0.0, offset=0.0)
        pair.hat.set_params(F_max=HAT_F_MAX, cutoff=2 * r_h)
        pair.dpd.set_params(weight_function=0, gamma=g_dpd, r_cut=2 * r_h, trans_weight_function=0,
                            trans_gamma=g_dpd, trans_r_cut=2 * r_h)
        system.thermostat.set_dpd(kT=0.0, seed=1)
    else:
        pair.soft_sphere.set_params(a=SOFT_SPHERE_A, n=SOFT_SPHERE_N, cutoff=2 * r_h, offset=0.0)


def add_dp_walls(system, dp_type, wall_type, box_um, walls, r_h):
    """The DPs' repulsion from the walls of the walled axes as cytosol's (particles/walls.hpp):
    Table A3's soft sphere with the DP's mirror image, a / 2^(n+1), n, cutoff r_h from the wall."""
    for axis, w in enumerate(walls):
        if not w:
            continue
        normal = np.zeros(3)
        normal[axis] = 1.0
        for n, dist in ((normal, 1.0), (-normal, -(box_um[axis] + 1.0))):
            system.constraints.add(shape=espressomd.shapes.Wall(normal=list(n), dist=dist),
                                   particle_type=wall_type)
    system.non_bonded_inter[dp_type, wall_type].soft_sphere.set_params(
        a=SOFT_SPHERE_A * 2 ** -(SOFT_SPHERE_N + 1), n=SOFT_SPHERE_N, cutoff=r_h, offset=0.0)


def one_friction(point):
    """The IB-DC friction of every particle: the nodes' as cytosol coupled them, which the DPs'
    must equal where the point has DPs (4.2's LB thermostat has one gamma)."""
    m, p = point["measured"], point["parameters"]
    gamma = m["coupling_gamma_pg_us"]
    if p.get("phi", 0.0) > 0 and abs(m["dp_coupling_gamma_pg_us"] - gamma) > 1e-12 * gamma:
        raise PointError(f"the nodes couple at {gamma}, the DPs at {m['dp_coupling_gamma_pg_us']} "
                         "nN s/m: ESPResSo 4.2 has one friction")
    return gamma


# a stretched edge and its wings: edges of 0.4-0.7 um, up to 3x (cytosol's strain_limit)
CELL_BOND_REACH_UM = 3.0


def add_cell(system, params, mesh_prefix, centre, particle_type=0):
    """An OIF cell of cytosol's mesh files (PyOIF pair) with the point's Table A2 moduli and
    node mass, its node centroid at `centre` (as cytosol places a cell). PyOIF re-orients the
    triangles itself (check_orientation), whatever the files' winding."""
    origin = np.asarray(centre) - np.loadtxt(mesh_prefix + "nodes.dat").mean(axis=0)
    if params.get("local_area", "oif") != "oif":
        raise PointError(f"local_area {params['local_area']!r}: ESPResSo has the oif form only")
    cell_type = oif.OifCellType(
        nodes_file=mesh_prefix + "nodes.dat", triangles_file=mesh_prefix + "triangles.dat",
        system=system, ks=float(params["k_s"]), kb=float(params["k_b"]),
        kal=float(params["k_al"]), kag=float(params["k_ag"]), kv=float(params["k_v"]),
        kvisc=float(params.get("k_visc", 0.0)), check_orientation=True)
    cell = oif.OifCell(cell_type=cell_type, particle_type=particle_type,
                       origin=[float(o) for o in origin],
                       particle_mass=float(params["node_mass_pg"]))
    return cell


def node_ids(cell):
    return [p.part_id for p in cell.mesh.points]


def positions(system, ids):
    return np.array(system.part.by_ids(ids).pos)


def velocities(system, ids):
    return np.array(system.part.by_ids(ids).v)


def block_mean(x, blocks=10):
    """Mean and its standard error from `blocks` block means (harness/measure/block_mean.hpp)."""
    x = np.asarray(x)
    n = len(x) // blocks
    means = x[: n * blocks].reshape(blocks, n).mean(axis=1)
    return float(x.mean()), float(means.std(ddof=1) / math.sqrt(blocks))


class Steady:
    """cytosol's steady criterion (harness/measure/steady_state.hpp): after at least min_steps,
    the probe changed by at most steady_tol over the last check_every steps and, where
    halfway_tol > 0, by at most halfway_tol since half the steps run so far."""

    def __init__(self, params, halfway_key=None):
        self.every = int(params["check_every"])
        self.tol = float(params["steady_tol"])
        self.halfway_tol = float(params[halfway_key]) if halfway_key else 0.0
        self.min_steps = int(params["min_steps"])
        self.max_steps = int(params["max_steps"])

    def run(self, system, probe):
        values, steps = [probe()], 0
        change = halfway = 0.0
        converged = False
        while steps < self.max_steps:
            system.integrator.run(self.every)
            steps += self.every
            values.append(probe())
            last = len(values) - 1
            change = abs(values[last] - values[last - 1]) / max(abs(values[last]), 1e-300)
            halfway = abs(values[last] - values[last // 2]) / max(abs(values[last]), 1e-300)
            if steps >= self.min_steps and change <= self.tol and (
                    self.halfway_tol <= 0 or halfway <= self.halfway_tol):
                converged = True
                break
        return {"steps": steps, "converged": converged, "change_rel": change,
                "halfway_rel": halfway}


def source_tree():
    """ESPResSo's source tree: ESPRESSO_SRC, else the one ESPRESSO_BUILD was configured from."""
    src = os.environ.get("ESPRESSO_SRC", "")
    cache = os.path.join(os.environ.get("ESPRESSO_BUILD", ""), "CMakeCache.txt")
    if not src and os.path.exists(cache):
        with open(cache) as f:
            src = next((l.split("=", 1)[1].strip() for l in f if l.startswith("CMAKE_HOME_DIRECTORY")), "")
    return src


def release(src):
    """PROJECT_VERSION of the source tree (friendly() says 4.2 only)."""
    try:
        with open(os.path.join(src, "CMakeLists.txt")) as f:
            return next((l.split('"')[1] for l in f if l.startswith("set(PROJECT_VERSION")), "")
    except OSError:
        return ""


def provenance(system, script, params):
    """Where the point comes from; its parameters stand beside it in the point."""
    src = source_tree()
    commit = espressomd.version.git_commit()
    if src and os.path.isdir(os.path.join(src, ".git")):
        commit = subprocess.run(["git", "-C", src, "rev-parse", "HEAD"], capture_output=True,
                                text=True).stdout.strip() or commit
    cpu = ""
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next((l.split(":", 1)[1].strip() for l in f if l.startswith("model name")), "")
    except OSError:
        pass
    return {"code": "ESPResSo", "version": release(src) or espressomd.version.friendly(), "commit": commit,
            "features": sorted(espressomd.features()), "script": os.path.basename(script),
            "seed": params.get("seed"), "machine": {
                "host": platform.node(), "cpu": cpu, "cores": os.cpu_count(),
                "mpi_ranks": system.cell_system.get_state()["n_nodes"]},
            "python": sys.version.split()[0]}


def write_point(out_path, system, scene, case, tag, params, measured, series, steps, wall_s, script):
    """One point of a scene in cytosol's result layout (parameters, measured, series, cost)
    with its provenance, written whole or not at all."""
    point = {"scene": scene, "case": case, "tag": tag, "parameters": params,
             "measured": measured, "series": series,
             "cost": {"wall_s": wall_s, "steps": steps, "steps_per_s": steps / max(wall_s, 1e-9)},
             "provenance": provenance(system, script, params)}
    tmp = out_path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(point, f, indent=1)
        f.write("\n")
    os.replace(tmp, out_path)


class Clock:
    def __init__(self):
        self.t0 = time.time()

    def wall_s(self):
        return time.time() - self.t0


def script(main, doc, *arg_counts):
    """A scene script's command line: main(*args) when their count is one of arg_counts, else
    the usage (doc) and exit status 1."""
    if len(sys.argv) - 1 not in arg_counts:
        sys.exit(doc)
    main(*sys.argv[1:])
