"""What the DP-filled cell's scenes share (7, the tweezers, and 6, the packing): the DPs of
cytosol's seeding file placed in the cell as cytosol places them, their pairs with each other
and with the membrane's nodes, and what is counted of them (pairs, leaks).
"""
import math

import numpy as np

import scene

NODE, DP = 0, 1
A_STAR, N_STAR = 0.02, 1.5  # Table A4, inner


def dp_pairs(x, r_h):
    """DP pairs closer than 2 r_h (the cell lies inside the box: no images)."""
    d2 = ((x[:, None, :] - x[None, :, :]) ** 2).sum(axis=2)
    return int((np.triu(d2, 1)[np.triu_indices(len(x), 1)] < (2 * r_h) ** 2).sum())


def outside(x, nodes, triangles):
    """How many points x lie outside the closed mesh."""
    return int(outside_mask(x, nodes, triangles).sum())


def outside_mask(x, nodes, triangles):
    """Which points x lie outside the closed mesh: the total solid angle of its triangles
    (Van Oosterom and Strackee) is near 0 outside and 4 pi inside, whatever their winding."""
    a, b, c = (nodes[triangles[:, k]][None, :, :] - x[:, None, :] for k in range(3))
    la, lb, lc = (np.linalg.norm(v, axis=2) for v in (a, b, c))
    num = np.einsum("ijk,ijk->ij", a, np.cross(b, c))
    den = la * lb * lc + np.einsum("ijk,ijk->ij", a, b) * lc + np.einsum("ijk,ijk->ij", a, c) * lb \
        + np.einsum("ijk,ijk->ij", b, c) * la
    omega = 2 * np.arctan2(num, den).sum(axis=1)
    return np.abs(omega) < 2 * math.pi


def seeded_in_cell(p, mesh_prefix, centre):
    """The DPs of the point's seeding file in the cell placed with its node centroid at
    `centre`, as cytosol's place_in_cell puts them."""
    seeds = scene.read_seeding(p, p["c_star_r_h"] * p["r_h_um"])
    nodes = np.loadtxt(mesh_prefix + "nodes.dat")
    return seeds + nodes.min(axis=0) - nodes.mean(axis=0) + np.asarray(centre)


def add_dps(system, p, x):
    """DPs at x with their pairs and F*_soft with the membrane's nodes (c* = c_star_r_h r_h);
    their ids."""
    first = len(system.part.all())
    system.part.add(pos=x, type=[DP] * len(x), mass=[p["dp_mass_pg"]] * len(x))
    scene.set_dp_pairs(system, DP, p)
    system.non_bonded_inter[DP, NODE].soft_sphere.set_params(a=A_STAR, n=N_STAR, cutoff=p["c_star_r_h"] * p["r_h_um"],
                                                             offset=0.0)
    return np.arange(first, first + len(x))


def add_cytosol(system, p, mesh_prefix, centre):
    """The DPs of the point's seeding file in the cell placed at `centre` (add_dps); their ids."""
    return add_dps(system, p, seeded_in_cell(p, mesh_prefix, centre))
