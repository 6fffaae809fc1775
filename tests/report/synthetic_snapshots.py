"""Synthetic snapshots in the shape `cytosol run` writes them (harness/snapshot), for the report's pictures.

Written with VTK's own writers: an ellipsoidal cell per moment (its edges' stretch against the rest
sphere), DPs inside it or around a sphere, and a slab of a made-up flow. A point asks for them with
"snapshots": {"collection": ..., "moments": {name: t_us}} and a "shape" per moment, as synthetic.py sets."""

from pathlib import Path

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy

RNG = np.random.default_rng(34)


def _polydata(points, cells, point_data=None, cell_data=None):
    poly = vtk.vtkPolyData()
    pts = vtk.vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=float), deep=True))
    poly.SetPoints(pts)
    per = cells.shape[1]
    offsets = np.arange(0, per * (len(cells) + 1), per)
    array = vtk.vtkCellArray()
    array.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                  numpy_to_vtkIdTypeArray(np.ascontiguousarray(cells.ravel()), deep=True))
    {1: poly.SetVerts, 2: poly.SetLines, 3: poly.SetPolys}[per](array)
    for data, arrays in ((poly.GetPointData(), point_data or {}), (poly.GetCellData(), cell_data or {})):
        for name, values in arrays.items():
            a = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=True)
            a.SetName(name)
            data.AddArray(a)
    return poly


def _write(writer, data, path):
    writer.SetFileName(str(path))
    writer.SetInputData(data)
    writer.SetDataModeToBinary()
    writer.Write()


def _sphere():
    s = vtk.vtkSphereSource()
    s.SetThetaResolution(30)
    s.SetPhiResolution(20)
    s.Update()
    clean = vtk.vtkCleanPolyData()
    clean.SetInputData(s.GetOutput())
    clean.Update()
    out = clean.GetOutput()
    x = vtk_to_numpy(out.GetPoints().GetData()) * 2.0  # unit radius
    t = vtk_to_numpy(out.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return x, t


def _edges(t):
    return np.unique(np.sort(np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]]), axis=1), axis=0)


def write(directory, result):
    """The snapshot files of every point of result that asks for them, beside the result in directory."""
    for p in result["points"]:
        snaps = p.get("snapshots")
        if not snaps:
            continue
        base = Path(directory) / snaps["collection"][: -len(".pvd")]
        base.mkdir(parents=True, exist_ok=True)
        x0, t = _sphere()
        edges = _edges(t)
        rest = np.linalg.norm(x0[edges[:, 0]] - x0[edges[:, 1]], axis=1)
        entries = []
        for k, (name, t_us) in enumerate(snaps["moments"].items()):
            radii, centre = np.array(p["shapes"][name]), np.array([10.0, 10.0, 10.0])
            x = centre + x0 * radii
            pieces = {"cell0": _polydata(x, t, {"velocity_um_us": np.zeros_like(x)}),
                      "cell0_edges": _polydata(x, edges, cell_data={
                          "stretch_ratio": np.linalg.norm(x[edges[:, 0]] - x[edges[:, 1]], axis=1) / rest})}
            if p["parameters"].get("phi", 0) > 0:
                inside = radii.min() < 2  # a filled cell, else DPs around a sphere
                d = RNG.uniform(-1, 1, (4000, 3)) * (radii if inside else 10.0)
                r = np.linalg.norm(d / radii, axis=1)
                d = d[(r < 0.9) if inside else (r > 1.2)]
                pieces["dps"] = _polydata(centre + d, np.arange(len(d))[:, None],
                                          {"overlaps": RNG.integers(0, 4, len(d)), "velocity_um_us": np.zeros_like(d)})
                image = vtk.vtkImageData()
                image.SetExtent(0, 19, 0, 19, 10, 10)
                image.SetOrigin(0.5, 0.5, 0.5)
                image.SetSpacing(1.0, 1.0, 1.0)
                gx, gy = np.meshgrid(np.arange(20) + 0.5 - 10, np.arange(20) + 0.5 - 10)
                u = np.stack([1e-3 * np.exp(-(gx ** 2 + gy ** 2) / 30), -1e-4 * gy, 0 * gx], axis=-1).reshape(-1, 3)
                a = numpy_to_vtk(np.ascontiguousarray(u), deep=True)
                a.SetName("velocity_um_us")
                image.GetPointData().AddArray(a)
                pieces["fluid"] = image
            for part, (piece, data) in enumerate(pieces.items()):
                ext = ".vti" if piece == "fluid" else ".vtp"
                path = base / f"{piece}.{k}{ext}"
                writer = vtk.vtkXMLImageDataWriter() if ext == ".vti" else vtk.vtkXMLPolyDataWriter()
                _write(writer, data, path)
                entries.append(f'<DataSet timestep="{t_us}" group="" part="{part}" name="{piece}" '
                               f'file="{base.name}/{path.name}"/>')
        (Path(directory) / snaps["collection"]).write_text(
            '<?xml version="1.0"?>\n<VTKFile type="Collection" version="1.0" byte_order="LittleEndian">\n'
            "<Collection>\n" + "\n".join(entries) + "\n</Collection>\n</VTKFile>\n")
