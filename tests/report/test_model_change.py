"""A labelled result beside its unlabelled base is shown side by side, measure by measure."""

import tempfile
import unittest
from pathlib import Path

import support
import synthetic


class ModelChangeTest(unittest.TestCase):
    def test_variant_is_shown_against_its_base(self):
        base = synthetic.empty_channel_viscosity("quick")
        variant = synthetic.empty_channel_viscosity("quick")
        variant.update(label="f32", overrides={"precision": "f32"})
        p = variant["points"][0]
        p["parameters"]["precision"] = "f32"
        p["measured"]["viscosity_mPas"] += 0.5 * 0.012  # half the check's tolerance: flagged
        p["measured"]["tau"] *= 1 + 1e-9  # below the unchecked threshold: not flagged
        with tempfile.TemporaryDirectory() as tmp:
            results = synthetic.write(Path(tmp) / "results", [base, variant])
            self.assertEqual(support.run_report(results, Path(tmp) / "out"), 0)
            html = (Path(tmp) / "out" / "index.html").read_text()
            md = (Path(tmp) / "out" / "report.md").read_text()
        rows = support.read_html(html)[0]["variant-empty_channel_viscosity.quick.f32"]
        by_measure = {r[0]: dict(zip(rows[0], r)) for r in rows[1:]}
        self.assertEqual(by_measure["viscosity_mPas"][""], "moved")
        self.assertEqual(by_measure["tau"][""], "")
        self.assertIn("+0.006", by_measure["viscosity_mPas"]["difference"])
        self.assertIn("f32: empty_channel_viscosity.quick.f32 against empty_channel_viscosity.quick", md)
        self.assertIn("Overrides: precision = f32.", md)

    def test_catalogue_view_names_what_moved_and_what_the_change_does_not_reach(self):
        base = synthetic.empty_channel_viscosity("quick")
        variant = synthetic.empty_channel_viscosity("quick")
        variant.update(label="f32", overrides={"precision": "f32"})
        variant["points"][0]["parameters"]["precision"] = "f32"
        variant["points"][0]["measured"]["viscosity_mPas"] += 0.5  # far past the check: it fails
        variant["checks"][0].update(measured=variant["points"][0]["measured"]["viscosity_mPas"], status="FAIL")
        variant["status"] = "FAIL"
        untouched = synthetic.phi_overlap("quick")
        with tempfile.TemporaryDirectory() as tmp:
            results = synthetic.write(Path(tmp) / "results", [base, variant, untouched])
            support.run_report(results, Path(tmp) / "out")
            rows = support.read_html((Path(tmp) / "out" / "index.html").read_text())[0]["catalogue-f32"]
        by_result = {r[0]: dict(zip(rows[0], r)) for r in rows[1:]}
        channel = by_result["empty_channel_viscosity.quick"]
        self.assertEqual(channel["f32"], "empty_channel_viscosity.quick.f32")
        self.assertTrue(channel["measures moved"].startswith("1 of "), channel)
        self.assertIn(variant["checks"][0]["name"], channel["checks flipped"])
        self.assertEqual(channel["status"], "PASS → FAIL")
        self.assertEqual(by_result["phi_overlap.quick"]["f32"], "not run: no precision in its protocol")

    def test_no_variants_says_so(self):
        with tempfile.TemporaryDirectory() as tmp:
            results = synthetic.write(Path(tmp) / "results", [synthetic.empty_channel_viscosity("quick")])
            support.run_report(results, Path(tmp) / "out")
            self.assertIn("No labelled variants", (Path(tmp) / "out" / "report.md").read_text())


if __name__ == "__main__":
    unittest.main()
