"""Snapshots read back with VTK's own readers (Debian's python3-vtk9), checked against the run that wrote
them: counts, array names, and values the result measured from the same state (issue 34).

Runs the built program (CYTOSOL, set by ctest) on rbc_release's quick tier, one point, every 500 us,
and on a point made to stop unstable. VTK 9.1 has no reader for the .pvd collection (ParaView's is
not in VTK), so the collection is parsed with VTK's XML parser and each of its files read with VTK's
reader for its type."""

import json
import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import numpy as np
import vtk

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "reports"))
from snapshots import collection, read  # noqa: E402  (VTK's XML parser and readers)

CYTOSOL = os.environ.get("CYTOSOL")


def run(case, out, *args):
    return subprocess.run([CYTOSOL, "run", str(REPO / "cases" / f"{case}.json"), "--tier", "quick",
                           "--out", str(out), "--quiet", *args], capture_output=True, text=True,
                          env={**os.environ, "OMP_NUM_THREADS": "1"})


def mass_properties(path):
    """VTK's own volume and area of a written surface."""
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    m = vtk.vtkMassProperties()
    m.SetInputConnection(reader.GetOutputPort())
    m.Update()
    return m.GetVolume(), m.GetSurfaceArea()


@unittest.skipUnless(CYTOSOL, "CYTOSOL names no built program")
class ReleaseSeries(unittest.TestCase):
    """`cytosol run cases/rbc_release.json --tier quick --snapshot-every-us 500`, its oif point."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        out = Path(cls.tmp.name)
        done = run("rbc_release", out, "--snapshot-every-us", "500", "--only", "local_area=oif", "--label", "snap")
        assert done.returncode == 0, done.stderr
        cls.result = json.loads((out / "rbc_release.quick.snap.json").read_text())
        cls.point = cls.result["points"][0]
        cls.pvd = out / cls.point["snapshots"]["collection"]
        cls.entries = collection(cls.pvd)
        cls.dt_us = cls.point["parameters"]["dt_us"]

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def path(self, t_us, name):
        [path] = [p for t, n, p in self.entries if n == name and abs(t - t_us) < 1e-9]
        return path

    def at(self, t_us, name):
        return read(self.path(t_us, name))

    def test_every_file_of_the_collection_reads_back_with_the_scenes_counts(self):
        names = {n for _, n, _ in self.entries}
        self.assertEqual(names, {"cell0", "cell0_edges", "fluid"})
        p = self.point["parameters"]
        for t, name, path in self.entries:
            data = read(path)
            if name == "cell0":
                self.assertEqual((data.points.shape, data.cells.shape), ((1002, 3), (2000, 3)))
                self.assertLessEqual({"velocity_um_us", "force_nN"}, set(data.point_data))
                self.assertEqual(set(data.cell_data), {"area_ratio"})
            elif name == "cell0_edges":
                self.assertEqual((data.points.shape, data.cells.shape), ((1002, 3), (3000, 2)))
                self.assertEqual(set(data.cell_data), {"stretch_ratio"})
            else:
                n = [round(p[f"box_{a}_um"] / p["grid_um"]) for a in "xyz"]
                self.assertEqual(data.extent, (0, n[0] - 1, 0, n[1] - 1, 0, n[2] - 1))
                self.assertEqual(data.origin, (0.5 * p["grid_um"],) * 3)
                rho = data.point_data["density_pg_um3"]
                self.assertLess(np.abs(rho / p["density_pg_um3"] - 1).max(), 0.01)
                self.assertEqual(data.point_data["velocity_um_us"].shape, (np.prod(n), 3))

    def test_the_times_are_the_requested_ones_and_the_protocols_moments(self):
        times = sorted({t for t, _, _ in self.entries})
        moments = self.point["snapshots"]["moments"]
        self.assertEqual(set(moments), {"rest", "stretched", "released_1e"})
        every = [t for t in times if abs(t / 500 - round(t / 500)) < 1e-9]
        end = self.point["cost"]["steps"] * self.dt_us
        self.assertEqual(len(every), int(end // 500) + 1)  # 0, 500, ... to the end
        self.assertEqual(sorted(set(every) | set(moments.values())), times)

    def test_the_stretched_mesh_is_the_one_the_result_measured(self):
        m = self.point["measured"]
        stretched = self.point["snapshots"]["moments"]["stretched"]
        x = self.at(stretched, "cell0").points
        self.assertAlmostEqual(np.ptp(x[:, 0]), m["d_a_um"], places=12)
        self.assertAlmostEqual(np.ptp(x[:, 1]), m["d_t_um"], places=12)
        v0, a0 = mass_properties(self.path(0.0, "cell0"))
        v, a = mass_properties(self.path(stretched, "cell0"))
        self.assertAlmostEqual(v / v0, m["volume_rel"], places=6)
        self.assertAlmostEqual(a / a0, m["area_rel"], places=6)

    def test_the_ratios_are_one_at_rest_and_the_stretch_opens_the_edges(self):
        rest = self.at(0.0, "cell0_edges").cell_data["stretch_ratio"]
        np.testing.assert_allclose(rest, 1.0, atol=1e-6)
        np.testing.assert_allclose(self.at(0.0, "cell0").cell_data["area_ratio"], 1.0, atol=1e-6)
        stretched = self.at(self.point["snapshots"]["moments"]["stretched"], "cell0_edges").cell_data
        self.assertGreater(stretched["stretch_ratio"].max(), 1.2)

    def test_the_forces_by_effect_add_up_and_the_load_is_the_tweezers(self):
        times = sorted({t for t, n, _ in self.entries if n == "cell0" and 0 < t < 4000})
        self.assertTrue(times)
        F = self.point["parameters"]["force_nN"]
        for t in times:
            a = self.at(t, "cell0").point_data
            shares = [k for k in a if k.startswith("force_") and k != "force_nN"]
            self.assertEqual(set(shares), {"force_membrane_nN", "force_coupling_nN", "force_point_loads_nN"}, t)
            total = sum(a[k].astype(float) for k in shares)
            scale = np.abs(a["force_membrane_nN"]).max()
            self.assertLess(np.abs(total - a["force_nN"]).max(), 1e-5 * scale)
            pull = a["force_point_loads_nN"][:, 0]
            self.assertAlmostEqual(pull[pull > 0].sum(), F, places=5)
            self.assertAlmostEqual(pull[pull < 0].sum(), -F, places=5)


@unittest.skipUnless(CYTOSOL, "CYTOSOL names no built program")
class SuspensionMoments(unittest.TestCase):
    """drag_in_suspension's quick tier as it is: its own request, the moments with a slab of the fluid."""

    def test_the_dps_and_the_slab_read_back_as_the_scene_had_them(self):
        with tempfile.TemporaryDirectory() as t:
            out = Path(t)
            done = run("drag_in_suspension", out)
            self.assertIn(done.returncode, (0, 1), done.stderr)
            point = json.loads((out / "drag_in_suspension.quick.json").read_text())["points"][0]
            p, snaps = point["parameters"], point["snapshots"]
            self.assertEqual(set(snaps["moments"]), {"seeded", "end"})
            entries = collection(out / snaps["collection"])
            end = {n: read(f) for ti, n, f in entries if ti == snaps["moments"]["end"]}
        self.assertEqual(set(end), {"cell0", "cell0_edges", "dps", "fluid"})
        dps = end["dps"]
        self.assertEqual(len(dps.points), point["measured"]["n_particles"])
        self.assertEqual(dps.cells.shape, (len(dps.points), 1))
        # The overlaps and the distance to the membrane, recomputed from the written positions
        # (walls on every face: no periodic image).
        x, contact = dps.points, 2 * p["r_h_um"]
        overlaps = np.zeros(len(x))
        for i in range(0, len(x), 500):
            d = np.linalg.norm(x[i:i + 500, None, :] - x[None, :, :], axis=2)
            overlaps[i:i + 500] = (d < contact).sum(axis=1) - 1
        np.testing.assert_array_equal(dps.point_data["overlaps"], overlaps)
        self.assertGreater(overlaps.sum(), 0)
        nodes = end["cell0"].points
        nearest = np.linalg.norm(x[:, None, :] - nodes[None, :, :], axis=2).min(axis=1)
        np.testing.assert_allclose(dps.point_data["membrane_distance_um"], nearest, rtol=1e-6)
        n = round(p["box_um"] / p["grid_um"])
        self.assertEqual(end["fluid"].extent, (0, n - 1, 0, n - 1, n // 2, n // 2))  # slab_z
        self.assertEqual(end["fluid"].point_data["velocity_um_us"].shape, (n * n, 3))


@unittest.skipUnless(CYTOSOL, "CYTOSOL names no built program")
class LastPicture(unittest.TestCase):
    """A point that stops unstable names its last picture in its message, without being asked (this
    case's quick tier asks for no snapshots)."""

    def test_the_watchdogs_stop_writes_the_step_it_stopped_at(self):
        with tempfile.TemporaryDirectory() as t:
            out = Path(t)
            # An edge stretched by 2% counts as runaway: the load trips it within the first watch.
            done = run("rbc_release_friction", out, "--label", "unstable", "--set", "strain_limit=1.02")
            self.assertEqual(done.returncode, 3, done.stderr)
            message = done.stderr
            self.assertIn("membrane:", message)
            self.assertIn("the last picture: ", message)
            pvd = Path(message.split("the last picture: ")[1].split(" (step ")[0])
            step = int(message.split(" (step ")[1].split(")")[0])
            self.assertEqual(pvd, out / "rbc_release_friction.quick.unstable.p0.unstable.pvd")
            self.assertIn(f"at step {step}", message)
            entries = collection(pvd)
            self.assertEqual({n for _, n, _ in entries}, {"cell0", "cell0_edges", "fluid"})
            self.assertEqual({ti for ti, _, _ in entries}, {step * 0.2})
            ratio = read(next(p for _, n, p in entries if n == "cell0_edges")).cell_data["stretch_ratio"]
            self.assertGreater(max(ratio.max(), 1 / ratio.min()), 1.02)  # what the watchdog saw
            self.assertFalse((out / "rbc_release_friction.quick.unstable.p0.pvd").exists())  # nothing asked


if __name__ == "__main__":
    unittest.main()
