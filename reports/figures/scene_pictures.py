"""Pictures of the cells from the snapshots the quick tier writes (issue 34): the tweezers' cell at rest, at the
end of the stretch and in the release, its DPs in a cut, and the sphere in its suspension with the flow.

Each draws a result whose points name snapshots (snapshots.py) and is left out for one that has none."""

import matplotlib
import numpy as np
from matplotlib.collections import EllipseCollection
from matplotlib.patches import Circle
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

from figures import figure
from names import number
from plotting import Skip
from snapshots import moment, points_with_snapshots

# The tweezers' cases whose quick tier, or a run asked for snapshots, may hold them.
TWEEZERS = ("rbc_release", "rbc_stretching", "rbc_release_friction", "rbc_release_membrane_viscosity")
MOMENTS = (("rest", "at rest"), ("stretched", "end of the stretch"), ("released_1e", "release, Eq. (7) at 1/e"))
STRETCH = matplotlib.colormaps["coolwarm"]


def _tweezers_points(result):
    """The points with snapshots at the tier's largest force: Figure 6's and Table A6's 0.192 nN."""
    points = points_with_snapshots(result)
    if not points:
        return []
    top = max(p["parameters"].get("force_nN", 0) for p in points)
    return [p for p in points if p["parameters"].get("force_nN", 0) == top][:2]


def _label(result, point):
    p = point["parameters"]
    parts = [f"phi {number(p.get('phi'))}"]
    if len({q["parameters"].get("local_area") for q in points_with_snapshots(result)}) > 1:
        parts.append(p.get("local_area", ""))
    return ", ".join(parts)


ELEV, AZIM = 35, -70  # the view of every cell picture, degrees


def front_edges(surface, edges):
    """The edges of the triangles that face the viewer: what a still picture can show without the back."""
    x, t = surface.points, surface.cells
    n = face_normals(x, t)
    e, a = np.radians(ELEV), np.radians(AZIM)
    facing = t[n @ np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)]) > 0]
    seen = {tuple(sorted(p)) for tri in facing.tolist() for p in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0]))}
    return np.array([k for k, edge in enumerate(edges.cells.tolist()) if tuple(sorted(edge)) in seen])


CELL_VIEWS = (
    "The cell as the quick tier's snapshots hold it at the largest force: at rest, at the end of the stretch "
    "and, where the point is released, when Eq. (7) has fallen to 1/e (the state t_c describes); the edges "
    "facing the viewer are coloured by their stretch ratio L/L0 (red: stretched, blue: compressed, grey: "
    "at rest length). Look at the stretched cell: the edges along the load (x) are stretched and those "
    "across it compressed, so the membrane shears more than it dilates; a filled cell (phi > 0) stretches "
    "less, its DPs holding it out; in the release the colours fade back towards grey while the cell is "
    "still elongated.")


@figure(*TWEEZERS, size=(9.6, 6.4), caption=CELL_VIEWS)
def cell_views(result, refs, fig):
    points = _tweezers_points(result)
    if not points:
        return False
    rows = [[(m, title, moment(result, p, m)) for m, title in MOMENTS] for p in points]
    rows = [[c for c in row if c[2] is not None] for row in rows]
    ncol = max(len(r) for r in rows)
    drawn = [(i, j, title, snap, front_edges(snap["cell0"], snap["cell0_edges"]))
             for i, row in enumerate(rows) for j, (_, title, snap) in enumerate(row)]
    values = np.concatenate([snap["cell0_edges"].cell_data["stretch_ratio"] for *_, snap, _ in drawn])
    norm = matplotlib.colors.TwoSlopeNorm(1.0, min(values.min(), 0.99), max(values.max(), 1.01))
    # One scale for every panel: the largest extent of any snapshot on each axis.
    half = 0.5 * np.max([np.ptp(snap["cell0"].points, axis=0) for _, _, _, snap, _ in drawn], axis=0)
    grid = fig.add_gridspec(len(rows), ncol + 1, width_ratios=[1] * ncol + [0.04])
    for i, j, title, snap, front in drawn:
        ax = fig.add_subplot(grid[i, j], projection="3d")
        ax.computed_zorder = False  # the edges over the surface they lie on
        x, t = snap["cell0"].points, snap["cell0"].cells
        centre = 0.5 * (x.min(axis=0) + x.max(axis=0))
        grey = np.outer(shading(x, t), [0.85, 0.85, 0.85])
        ax.add_collection3d(Poly3DCollection(x[t], facecolors=grey, edgecolor="none", zorder=1))
        edges = snap["cell0_edges"]
        ax.add_collection3d(Line3DCollection(x[edges.cells[front]], zorder=2, linewidths=1.1,
                                             colors=STRETCH(norm(edges.cell_data["stretch_ratio"][front]))))
        for a, setter in enumerate((ax.set_xlim, ax.set_ylim, ax.set_zlim)):
            setter(centre[a] - half[a], centre[a] + half[a])
        ax.set_box_aspect(tuple(half), zoom=1.15)
        ax.view_init(elev=ELEV, azim=AZIM)
        ax.set_axis_off()
        ax.set_title(f"{_label(result, points[i])}: {title}\nt = {number(snap['t_us'] / 1e3, 3)} ms", fontsize=8)
    fig.colorbar(matplotlib.cm.ScalarMappable(norm, STRETCH), cax=fig.add_subplot(grid[:, -1]),
                 label="stretch ratio L/L0 of each edge")


def face_normals(x, triangles):
    """Each triangle's normal by its winding (outward on the written cells), of length twice its area."""
    return np.cross(x[triangles[:, 1]] - x[triangles[:, 0]], x[triangles[:, 2]] - x[triangles[:, 0]])


def shading(x, triangles):
    """Lambert shading of each triangle by its outward normal, so that the shape reads in a still picture."""
    n = face_normals(x, triangles)
    n /= np.linalg.norm(n, axis=1)[:, None]
    light = np.array([-0.4, -0.6, 1.0]) / np.linalg.norm([-0.4, -0.6, 1.0])
    return 0.55 + 0.45 * np.clip(n @ light, 0, 1)


DP_CUT = (
    "The DPs of the filled cell in a cut through its mid-plane (within 2 r_h of the plane z through "
    "the nodes' centroid), coloured by how many other DPs lie closer than 2 r_h (Table 3's "
    "overlapping pairs, per DP); grey: the membrane's nodes seen from above. Look at whether the "
    "DPs fill the cell to its rim and at the overlaps: a jammed cytosol shows overlapping DPs "
    "already at rest, and the stretch, which narrows the cell, packs them closer still.")


@figure(*TWEEZERS, size=(9.6, 3.6), caption=DP_CUT)
def dp_cut(result, refs, fig):
    points = [p for p in _tweezers_points(result) if p["parameters"].get("phi", 0) > 0]
    if not points:
        return False
    point = points[0]
    r_h = point["parameters"]["r_h_um"]
    snaps = [(title, moment(result, point, m)) for m, title in MOMENTS]
    snaps = [(title, s) for title, s in snaps if s is not None and "dps" in s]
    if not snaps:
        raise Skip("the filled point's snapshots hold no DPs")
    most = max(s["dps"].point_data["overlaps"].max() for _, s in snaps)
    grid = fig.add_gridspec(1, len(snaps) + 1, width_ratios=[1] * len(snaps) + [0.04])
    half = 0.5 * np.max([np.ptp(s["cell0"].points[:, :2], axis=0) for _, s in snaps], axis=0) + 0.5
    for j, (title, s) in enumerate(snaps):
        ax = fig.add_subplot(grid[0, j])
        nodes, x = s["cell0"].points, s["dps"].points
        centre = nodes.mean(axis=0)
        cut = np.abs(x[:, 2] - centre[2]) < 2 * r_h
        ax.scatter(nodes[:, 0] - centre[0], nodes[:, 1] - centre[1], s=1, color="0.75")
        sc = ax.scatter(x[cut, 0] - centre[0], x[cut, 1] - centre[1], s=4,
                        c=s["dps"].point_data["overlaps"][cut], cmap="viridis", vmin=0, vmax=max(most, 1))
        ax.set_xlim(-half[0], half[0])
        ax.set_ylim(-half[1], half[1])
        ax.set_aspect("equal")
        ax.set_xlabel("x (µm)")
        ax.set_ylabel("y (µm)")
        ax.set_title(f"{_label(result, point)}: {title}, t = {number(s['t_us'] / 1e3, 3)} ms\n"
                     f"{int(cut.sum())} of {len(x)} DPs in the cut", fontsize=8)
    fig.colorbar(sc, cax=fig.add_subplot(grid[0, -1]), label="overlaps (DPs closer than 2 r_h)")


FLOW_CUT = (
    "A cut through the box at the end of the quick run, in the plane through the sphere's centre "
    "where the tier writes the fluid's slab of nodes normal to z: the DPs as the plane cuts them "
    "(green discs; their share of the plane is the suspension's volume fraction), the sphere's "
    "cut (black) and the fluid's velocity in the plane (arrows, lab frame). Look at the empty "
    "shell around the sphere (the DPs are kept beyond R + c* of its nodes), at the DPs' layers "
    "against the walls, and at the flow: forward through and beside the sphere, bending around it "
    "into the return flow that the closed box (no-slip walls) forces.")


@figure("drag_in_suspension", size=(7.0, 5.6), caption=FLOW_CUT)
def flow_cut(result, refs, fig):
    point = next(iter(points_with_snapshots(result)), None)
    if point is None:
        return False
    s = moment(result, point, "end")
    if s is None or "fluid" not in s or "dps" not in s:
        raise Skip("the point's snapshots hold no end state with the fluid and the DPs")
    fluid = s["fluid"]
    i0, i1, j0, j1, k0, k1 = fluid.extent
    if k0 != k1:
        raise Skip("the snapshot's fluid is not a slab normal to z (the tier writes \"fluid\": \"slab_z\")")
    a = fluid.spacing
    z = fluid.origin[2] + a * k0
    xs, ys = fluid.origin[0] + a * np.arange(i0, i1 + 1), fluid.origin[1] + a * np.arange(j0, j1 + 1)
    u = fluid.point_data["velocity_um_us"].reshape(len(ys), len(xs), 3)
    r_h = point["parameters"]["r_h_um"]
    x = s["dps"].points
    cut = np.abs(x[:, 2] - z) < r_h
    discs = 2 * np.sqrt(r_h ** 2 - (x[cut, 2] - z) ** 2)
    ax = fig.subplots()
    ax.add_collection(EllipseCollection(discs, discs, 0, units="xy", offsets=x[cut, :2], offset_transform=ax.transData,
                                        facecolors="tab:green", alpha=0.6))
    nodes = s["cell0"].points
    centre = nodes.mean(axis=0)
    R = np.linalg.norm(nodes - centre, axis=1).mean()
    if abs(centre[2] - z) < R:
        ax.add_patch(Circle(centre[:2], np.sqrt(R ** 2 - (centre[2] - z) ** 2), fill=False, color="black", lw=1.5))
    ax.quiver(xs, ys, u[:, :, 0] * 1e3, u[:, :, 1] * 1e3, color="tab:blue", angles="xy")
    box = point["parameters"]["box_um"]
    ax.set_xlim(0, box)
    ax.set_ylim(0, box)
    ax.set_aspect("equal")
    ax.set_xlabel("x (µm)")
    ax.set_ylabel("y (µm)")
    speed = np.linalg.norm(u[:, :, :2], axis=2).max() * 1e3
    covered = np.pi * (discs / 2) ** 2
    outside = box ** 2 - np.pi * R ** 2 if abs(centre[2] - z) < R else box ** 2
    ax.set_title(f"z = {number(z, 3)} µm, t = {number(s['t_us'] / 1e3, 3)} ms: DPs cover "
                 f"{number(100 * covered.sum() / outside, 2)}% of the plane outside the sphere; largest in-plane "
                 f"flow {number(speed, 3)} mm/s", fontsize=8)
