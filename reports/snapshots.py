"""A point's snapshots (`cytosol run --snapshot-every-us`, a tier's "snapshots"; README, "Snapshots for ParaView"),
read with VTK's own readers (python3-vtk9) into numpy arrays.

The result's point names its collection and the protocol's moments: points[i]["snapshots"] =
{"collection": "<case>.<tier>.p<i>.pvd", "moments": {"rest": t_us, ...}}, the .pvd beside the result file.
VTK 9.1 has no reader for the .pvd (ParaView's is not in VTK): VTK's XML parser reads it."""

from dataclasses import dataclass
from pathlib import Path

from plotting import Skip


def _vtk():
    try:
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy
    except ImportError as e:
        raise Skip("python3-vtk9 is not installed (ci/deps)") from e
    return vtk, vtk_to_numpy


@dataclass
class Piece:
    """One file of a snapshot: points (n, 3), cells (m, nodes per cell; none for an image), and its arrays."""

    points: object
    cells: object
    point_data: dict
    cell_data: dict
    extent: tuple = None  # an image's (i0, i1, j0, j1, k0, k1)
    origin: tuple = None
    spacing: float = None


def collection(pvd):
    """[(time_us, name, path)] of a .pvd, in its order."""
    vtk, _ = _vtk()
    root = vtk.vtkXMLUtilities.ReadElementFromFile(str(pvd))
    if root is None or root.GetAttribute("type") != "Collection":
        raise ValueError(f"{pvd} is not a VTK collection")
    sets = root.FindNestedElementWithName("Collection")
    return [(float(e.GetAttribute("timestep")), e.GetAttribute("name"), Path(pvd).parent / e.GetAttribute("file"))
            for e in (sets.GetNestedElement(i) for i in range(sets.GetNumberOfNestedElements()))]


class _Errors:
    """Counts what a VTK reader reports as errors (it prints them and goes on)."""

    def __init__(self, reader):
        self.n = 0
        reader.AddObserver("ErrorEvent", self)

    def __call__(self, *_):
        self.n += 1


def read(path):
    """A .vtp or .vti as a Piece; ValueError when VTK's reader reports an error."""
    vtk, to_numpy = _vtk()
    path = Path(path)
    reader = {".vtp": vtk.vtkXMLPolyDataReader, ".vti": vtk.vtkXMLImageDataReader}[path.suffix]()
    errors = _Errors(reader)
    reader.SetFileName(str(path))
    reader.Update()
    if errors.n or not path.exists():
        raise ValueError(f"VTK could not read {path}")
    data = reader.GetOutput()

    def arrays(d):
        return {d.GetArrayName(i): to_numpy(d.GetArray(i)) for i in range(d.GetNumberOfArrays())}

    if path.suffix == ".vti":
        return Piece(None, None, arrays(data.GetPointData()), {}, tuple(data.GetExtent()), tuple(data.GetOrigin()),
                     data.GetSpacing()[0])
    cells = None
    for kind in (data.GetPolys(), data.GetLines(), data.GetVerts()):
        if kind.GetNumberOfCells():
            cells = to_numpy(kind.GetConnectivityArray()).reshape(kind.GetNumberOfCells(), -1)
    return Piece(to_numpy(data.GetPoints().GetData()), cells, arrays(data.GetPointData()),
                 arrays(data.GetCellData()))


def points_with_snapshots(result):
    """The result's points that name a collection."""
    return [p for p in result.points if (p.get("snapshots") or {}).get("collection")]


def moment(result, point, name):
    """{piece name: Piece} of the point's moment `name` (with "t_us"), or None when it has no such moment."""
    snaps = point["snapshots"]
    if name not in snaps.get("moments", {}):
        return None
    t = snaps["moments"][name]
    pvd = Path(result.path).parent / snaps["collection"]
    if not pvd.exists():
        raise Skip(f"{pvd.name} is not beside the result")
    pieces = {n: read(p) for time, n, p in collection(pvd) if abs(time - t) <= 1e-9 * max(1.0, abs(t))}
    return {"t_us": t, **pieces}
