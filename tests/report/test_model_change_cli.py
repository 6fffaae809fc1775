"""ci/model-change over a two-case catalogue with the real program: the case with the changed key runs
with and without it, the case without it is not run and the report says so; a key no case has is refused.

Needs CYTOSOL (the built program), which ctest sets."""

import os
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

import support

CASES = ("empty_channel_viscosity", "phi_overlap")  # a fluid case and one without a fluid: seconds each


@unittest.skipUnless(os.environ.get("CYTOSOL"), "CYTOSOL names no built program")
class ModelChangeCliTest(unittest.TestCase):
    def model_change(self, tmp, *args):
        cases = tmp / "cases"
        cases.mkdir(exist_ok=True)
        for name in CASES:
            shutil.copy(support.REPO / "cases" / f"{name}.json", cases)
        env = {**os.environ, "CASES": str(cases), "RESULTS": str(tmp / "results"), "REPORT": str(tmp / "report"),
               "OMP_NUM_THREADS": "1"}
        return subprocess.run([str(support.REPO / "ci" / "model-change"), *args], env=env, capture_output=True,
                              text=True)

    def test_the_change_runs_where_its_key_exists_and_the_report_names_the_rest(self):
        with tempfile.TemporaryDirectory() as t:
            tmp = Path(t)
            done = self.model_change(tmp, "bgk", "collision=bgk")
            self.assertEqual(done.returncode, 0, done.stderr)
            self.assertEqual(sorted(p.name for p in (tmp / "results").glob("*.json")),
                             ["empty_channel_viscosity.quick.bgk.json", "empty_channel_viscosity.quick.json",
                              "phi_overlap.quick.json"])
            self.assertIn("phi_overlap: not run: protocol phi_overlap has no collision", done.stdout)
            rows = support.read_html((tmp / "report" / "index.html").read_text())[0]["catalogue-bgk"]
        by_result = {r[0]: dict(zip(rows[0], r)) for r in rows[1:]}
        self.assertEqual(by_result["phi_overlap.quick"]["bgk"], "not run: no collision in its protocol")
        # BGK at the quick tier's tau moves the measured viscosity (the wall slip of BGK, Section 5.2.1)
        self.assertNotEqual(by_result["empty_channel_viscosity.quick"]["measures moved"].split()[0], "0")

    def test_a_key_no_case_has_is_refused(self):
        with tempfile.TemporaryDirectory() as t:
            done = self.model_change(Path(t), "typo", "colision=bgk")
        self.assertEqual(done.returncode, 2)
        self.assertIn("no case in", done.stderr)
        self.assertIn("colision=bgk", done.stderr)


if __name__ == "__main__":
    unittest.main()
