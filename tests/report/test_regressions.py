"""--baseline: a planted regression is flagged, an unchanged baseline flags nothing."""

import json
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

import support
import synthetic

import compare
from results import load_results

FULL = "empty_channel_viscosity.full.json"


def edit(path, change):
    data = json.loads(path.read_text())
    change(data)
    path.write_text(json.dumps(data))


def trt_f64_point(data):
    """The index of a point that the sweep-wide viscosity check covers, and that check's tolerance."""
    i = next(i for i, p in enumerate(data["points"])
             if p["parameters"]["collision"] == "trt" and p["parameters"]["precision"] == "f64")
    return i, 0.01 * 1.2


class RegressionTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = Path(self.tmp.name)
        self.old = synthetic.write(self.root / "old", synthetic.everything())
        self.new = self.root / "new"
        shutil.copytree(self.old, self.new)

    def tearDown(self):
        self.tmp.cleanup()

    def findings(self):
        return compare.regressions(load_results(self.old), load_results(self.new))

    def report(self):
        code = support.run_report(self.new, self.root / "out", self.old)
        return code, (self.root / "out" / "index.html").read_text(), (self.root / "out" / "report.md").read_text()

    def test_unchanged_baseline_flags_nothing(self):
        self.assertEqual(self.findings(), [])
        code, html, md = self.report()
        self.assertEqual(code, 0)
        self.assertIn("None: every result agrees with the baseline.", md)
        self.assertNotIn('id="regressions"', html)

    def test_planted_regressions_are_flagged(self):
        def plant(d):
            i, tol = trt_f64_point(d)
            d["points"][i]["measured"]["viscosity_mPas"] += 0.5 * tol  # moved by half its tolerance
            d["checks"][1]["status"] = "FAIL"  # a check flipped
            d["cost"]["wall_s"] *= 2  # twice the cost
        edit(self.new / FULL, plant)
        kinds = sorted(f.kind for f in self.findings())
        self.assertEqual(kinds, ["check", "cost", "measured"])
        code, html, md = self.report()
        self.assertEqual(code, 1)
        rows = support.read_html(html)[0]["regressions"]
        self.assertEqual(sorted(r[1] for r in rows[1:]), kinds)
        self.assertIn("viscosity_mPas", md.split("## Cases")[0])

    def test_a_flip_names_the_point_of_a_check_over_several_points(self):
        data = json.loads((self.new / FULL).read_text())
        sweep = [i for i, c in enumerate(data["checks"]) if c["name"].startswith("viscosity_mPas (every")]
        points = [p["parameters"] for p in data["points"]
                  if (p["parameters"]["collision"], p["parameters"]["precision"]) == ("trt", "f64")]
        self.assertEqual(len(sweep), len(points))  # one check per covered point, in point order
        edit(self.new / FULL, lambda d: d["checks"][sweep[7]].update(status="FAIL"))
        [f] = self.findings()
        self.assertEqual((f.kind, f.old, f.new), ("check", "PASS", "FAIL"))
        self.assertEqual(f.at, {k: points[7][k] for k in ("dt_us", "collision", "precision", "channel_height_um")})

    def test_small_moves_and_small_cost_growth_are_not_flagged(self):
        def nudge(d):
            i, tol = trt_f64_point(d)
            d["points"][i]["measured"]["viscosity_mPas"] += 0.1 * tol
            d["cost"]["wall_s"] *= 1.1
        edit(self.new / FULL, nudge)
        self.assertEqual(self.findings(), [])

    def test_an_unchecked_measure_flags_at_the_relative_threshold(self):
        def move(factor):
            return lambda d: d["points"][0]["measured"].update(tau=d["points"][0]["measured"]["tau"] * factor)
        edit(self.new / FULL, move(1 + 0.1 * compare.UNCHECKED_REL))
        self.assertEqual(self.findings(), [])
        edit(self.new / FULL, move(1 + 10 * compare.UNCHECKED_REL))
        [f] = self.findings()
        self.assertEqual((f.kind, f.what), ("measured", "tau"))

    def test_a_missing_result_or_point_is_flagged(self):
        (self.new / "rbc_release.full.json").unlink()
        edit(self.new / FULL, lambda d: d["points"].pop())
        self.assertEqual(sorted((f.kind, f.what) for f in self.findings()),
                         [("missing", "point"), ("missing", "result file")])

    def test_command_line_exit_status(self):
        edit(self.new / FULL, lambda d: d["cost"].update(wall_s=d["cost"]["wall_s"] * 2))
        run = subprocess.run(["/usr/bin/python3", str(support.REPO / "reports" / "report.py"), str(self.new),
                              "--out", str(self.root / "cli"), "--baseline", str(self.old)],
                             capture_output=True, text=True)
        self.assertEqual(run.returncode, 1, run.stderr)
        self.assertIn("1 regression(s)", run.stdout)


if __name__ == "__main__":
    unittest.main()
