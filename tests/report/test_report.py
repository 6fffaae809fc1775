"""The report renders every synthetic case: summary counts, diff tables, figures, accuracy against cost."""

import json
import tempfile
import unittest
from collections import Counter
from pathlib import Path

import support  # first: puts reports/ on the path
import synthetic

import accuracy
import content
import figures
import names
from results import References, Result, load_results


def expected_counts(results_dir):
    """The check statuses counted straight from the result files."""
    files = [json.loads(p.read_text()) for p in Path(results_dir).glob("*.json")]
    return Counter(c["status"] for f in files for c in f["checks"]), files


class ReportTest(support.RenderedEverything, unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.html = (cls.out / "index.html").read_text()
        cls.md = (cls.out / "report.md").read_text()

    def test_exit_status_without_baseline_is_zero(self):
        self.assertEqual(self.code, 0)
        self.assertIn("No baseline given", self.html)
        self.assertIn("No baseline given", self.md)

    def test_summary_counts_match_the_result_files(self):
        statuses, files = expected_counts(self.results)
        self.assertGreater(statuses["FAIL"], 0)  # the synthetic set has one of each kind worth counting
        self.assertGreater(statuses["XFAIL"], 0)
        self.assertGreater(statuses["SKIP"], 0)
        summary = support.summary_table(self.html)
        expected = {"cases": len({f["case"] for f in files}), "result files": len(files),
                    "checks": sum(statuses.values()), "passed": statuses["PASS"], "failed": statuses["FAIL"],
                    "expected failures (XFAIL)": statuses["XFAIL"], "skipped": statuses["SKIP"],
                    "errors": statuses["ERROR"]}
        for label, n in expected.items():
            self.assertEqual(summary[label], str(n), label)
            self.assertIn(f"| {label} | {n} |", self.md)

    def test_the_score_comes_first_and_agrees_with_a_hand_count(self):
        refs = References(synthetic.REPO / "reference")
        hand = Counter()
        for f in (json.loads(p.read_text()) for p in Path(self.results).glob("*.json")):
            for c in [] if f.get("label") else f["checks"]:
                name = c.get("reference_name", "")
                if refs.table(name) and not name.startswith("espresso.") and not c.get("variant"):
                    hand[c["status"]] += 1
        rows = support.read_html(self.html)[0]["score"]
        self.assertEqual(rows[0], ["paper", "reproduced", "calibrated", "xfail", "failed", "not run", "proxy"])
        total = dict(zip(rows[0], rows[-1]))
        self.assertEqual(total["paper"], "all")
        self.assertGreater(hand["PASS"], 0)
        self.assertEqual(int(total["reproduced"]), hand["PASS"])
        self.assertEqual(int(total["calibrated"]), hand["CALIBRATED"])
        self.assertEqual(int(total["xfail"]), hand["XFAIL"])
        self.assertEqual(int(total["failed"]), hand["FAIL"] + hand["XPASS"] + hand["ERROR"])
        self.assertEqual(int(total["not run"]), hand["SKIP"])
        self.assertLess(self.md.index("Score against the paper"), self.md.index("## Summary"))

    def test_every_result_has_its_sections(self):
        for r in load_results(self.results):
            tables = support.read_html(self.html)[0]
            rows = tables[f"checks-{r.name}"]
            self.assertEqual(len(rows) - 1, len(r.checks), r.name)
            self.assertIn(f"{r.name}: {r.data['title']}", self.md)
        self.assertIn("Assumptions", self.md)
        self.assertIn("time in fluid", self.md)

    def test_diff_table_gives_difference_and_tolerance(self):
        rows = support.read_html(self.html)[0]["checks-stokes_drag_box_sweep.full"]
        header, first = rows[0], dict(zip(rows[0], rows[1]))
        self.assertEqual(header[:8], ["check", "at", "measured", "paper", "unit", "difference", "tolerance", "status"])
        self.assertIn("%", first["difference"])
        self.assertEqual(first["tolerance"], "rel 0.03")
        self.assertIn("Table 2", first["reference"])

    def test_a_check_over_several_points_names_its_point(self):
        rows = support.read_html(self.html)[0]["checks-empty_channel_viscosity.full"]
        sweep = [r[1] for r in rows if r[0] == "viscosity_mPas (every point of the sweep)"]
        self.assertEqual(len(sweep), 20)
        self.assertEqual(len(set(sweep)), 20, "each row should name its own point")
        self.assertIn("channel_height_um = 5", sweep[0])

    def test_every_figure_is_drawn(self):
        images = support.read_html(self.html)[1]
        self.assertTrue(images)
        for src in images:
            self.assertTrue((self.out / src).stat().st_size > 1000, src)
        self.assertNotIn("not drawn:", self.md)
        drawn = {Path(src).name.split(".")[0] for src in images}
        self.assertEqual(set(figures.REGISTRY) - drawn, set(), "a registered case drew nothing")

    def test_every_registered_case_has_synthetic_data(self):
        self.assertEqual(set(figures.REGISTRY) - set(synthetic.CASES), set())

    def test_accuracy_against_cost(self):
        self.assertTrue((self.out / "empty_channel_viscosity.full.accuracy_cost.png").exists())
        self.assertFalse((self.out / "empty_channel_viscosity.quick.accuracy_cost.png").exists())
        full = next(r for r in load_results(self.results) if r.name == "empty_channel_viscosity.full")
        s = accuracy.study(full)
        self.assertEqual((s.error, s.tolerance), ("viscosity_error_rel", 0.01))
        ok = [p for p in full.points if p["measured"]["viscosity_error_rel"] <= 0.01]
        cheapest = min(ok, key=lambda p: p["cost"]["wall_s"])["parameters"]
        self.assertIn(names.settings(cheapest, s.knobs), accuracy.sentence(s))
        self.assertIn(accuracy.sentence(s), self.md)
        front = accuracy.pareto(s)
        self.assertTrue(front["wall_s"].is_monotonic_increasing)
        self.assertTrue(front["viscosity_error_rel"].is_monotonic_decreasing)


class DerivedAccuracyTest(unittest.TestCase):
    """A result without an error of its own is judged against its dearest setting, group by group."""

    @staticmethod
    def release(points):
        pts = [synthetic.point({"phi": phi, "dt_us": dt, "precision": prec, "max_steps": steps},
                               {"t_c_s": t_c}, wall_s=wall) for phi, dt, prec, steps, t_c, wall in points]
        return Result(Path("release.json"), synthetic.result(
            "rbc_release", "nightly", pts, [synthetic.check("t_c_s", 1.1e-3, 1e-3, rel=0.35, reference_name="x")]))

    def test_each_point_against_the_dearest_of_its_group(self):
        s = accuracy.study(self.release([(0.0, 0.05, "f64", 160000, 1.000e-3, 10.0),
                                         (0.0, 0.05, "f32", 160000, 1.001e-3, 9.0),
                                         (0.0, 0.2, "f64", 400000, 1.050e-3, 3.0),
                                         (0.485, 0.05, "f64", 400000, 3.0e-3, 50.0)]))
        self.assertTrue(s.derived)
        self.assertEqual((s.error, s.knobs, s.tolerance), ("t_c_error_rel", ["dt_us", "precision"], 0.35))
        self.assertEqual(list(s.frame["point"]), [0, 1, 2])  # the phi 0.485 point has no cheaper sibling
        self.assertEqual(list(s.frame["t_c_error_rel"].round(6)), [0.0, 0.001, 0.05])
        self.assertIn("dearest setting", accuracy.sentence(s))

    def test_no_group_of_three_is_no_study(self):
        self.assertIsNone(accuracy.study(self.release([(0.0, 0.05, "f64", 160000, 1.0e-3, 10.0),
                                                       (0.0, 0.2, "f64", 400000, 1.05e-3, 3.0),
                                                       (0.485, 0.05, "f64", 400000, 3.0e-3, 50.0)])))


class FigureTest(unittest.TestCase):
    def test_a_result_without_the_expected_shape_is_skipped_not_fatal(self):
        r = synthetic.rbc_release()
        for p in r["points"]:
            p["series"] = {}
            p["measured"] = {}
            p.pop("snapshots", None)  # the pictures have nothing to draw: left out, not skipped
        with tempfile.TemporaryDirectory() as tmp:
            [res] = load_results(synthetic.write(Path(tmp) / "r", [r]))
            drawn = figures.draw_case(res, References(synthetic.REPO / "reference" / "paper.json"), tmp)
        self.assertEqual([d.png for d in drawn], [None])
        self.assertIn("no point has the series", drawn[0].note)

    def test_the_scene_pictures_draw_from_the_snapshots_beside_the_result(self):
        refs = References(synthetic.REPO / "reference" / "paper.json")
        for make, pictures in ((synthetic.rbc_release, {"cell_views"}), (synthetic.rbc_stretching, {"cell_views", "dp_cut"}),
                               (synthetic.drag_in_suspension, {"flow_cut"})):
            with tempfile.TemporaryDirectory() as tmp:
                [res] = load_results(synthetic.write(Path(tmp) / "r", [make()]))
                drawn = {d.png.split(".")[-2] for d in figures.draw_case(res, refs, tmp) if d.png}
                self.assertLessEqual(pictures, drawn, res.case)
                for pvd in (Path(tmp) / "r").glob("*.pvd"):
                    pvd.unlink()
                notes = [d.note for d in figures.draw_case(res, refs, tmp) if not d.png]
                self.assertTrue(any("is not beside the result" in n for n in notes), notes)

    def test_an_unregistered_case_has_no_figures(self):
        r = synthetic.rbc_release()
        r["case"] = "something_new"
        with tempfile.TemporaryDirectory() as tmp:
            support.run_report(synthetic.write(Path(tmp) / "r", [r]), Path(tmp) / "out")
            self.assertIn("something_new.full", (Path(tmp) / "out" / "report.md").read_text())


class NamesTest(unittest.TestCase):
    def test_an_assumed_list_or_object_reads_element_by_element(self):
        self.assertEqual(names.number([1, 2.5, None]), "[1, 2.5, –]")
        self.assertEqual(names.number({"box_um": 50, "phi": [0.5]}), "box_um 50, phi [0.5]")

    def test_axis_labels_carry_units(self):
        self.assertEqual(names.axis_label("viscosity_mPas"), "viscosity (mPa s)")
        self.assertEqual(names.axis_label("shear_rate_s"), "shear rate (1/s)")
        self.assertEqual(names.axis_label("r_h_um"), "r_h (µm)")
        self.assertEqual(names.axis_label("t_s"), "t (s)")
        self.assertEqual(names.axis_label("boundary_effect_pct"), "boundary effect (%)")
        self.assertEqual(names.axis_label("viscosity_error_rel"), "relative viscosity error")

    def test_a_results_declared_units_come_before_the_suffix(self):
        units = {"measures": {"coupling_gamma_pg_us": "nN s/m", "shear_rate_gap_s": "1/s", "n_pairs": ""},
                 "parameters": {"k_visc": "nN us/um"}}
        # The suffix alone reads a friction as a time and a rate as a time.
        self.assertEqual(names.unit_of("coupling_gamma_pg_us"), "µs")
        self.assertEqual(names.unit_of("coupling_gamma_pg_us", units), "nN s/m")
        self.assertEqual(names.axis_label("shear_rate_gap_s", units=units), "shear rate gap (1/s)")
        self.assertEqual(names.unit_of("k_visc", units), "nN µs/µm")
        self.assertEqual(names.unit_of("n_pairs", units), "")
        self.assertEqual(names.unit_of("coupling_gamma_pg_us_stderr", units), "nN s/m")
        self.assertEqual(names.unit_of("z_um", units), "µm", "a key the result does not declare: its suffix")

    def test_difference_is_absolute_and_relative(self):
        self.assertEqual(names.difference(1.212, 1.2), "+0.012 (+1%)")
        self.assertEqual(names.difference(None, 1.2), "–")


if __name__ == "__main__":
    unittest.main()


class BiasTest(unittest.TestCase):
    """Rows of one table that all pass high are one offset, not independent agreements."""

    refs = References(synthetic.REPO / "reference")
    rows = [f"table5.r0.5.g3.0.sr{sr}.viscosity_mPas" for sr in (27, 68)] + \
           [f"table5.r0.3.g3.0.sr{sr}.viscosity_mPas" for sr in (36, 64)]

    def plates(self, factors):
        names_ = (self.rows * 2)[:len(factors)]
        checks = [synthetic.check("viscosity_mPas", f * self.refs.value(n), self.refs.value(n), rel=0.15,
                                  reference_name=n) for n, f in zip(names_, factors)]
        return [Result(Path("plates.json"), synthetic.result("parallel_plates", "full", [], checks))]

    def test_the_sign_test(self):
        self.assertAlmostEqual(content.sign_test_p(5, 0), 2 / 32)
        self.assertAlmostEqual(content.sign_test_p(6, 0), 2 / 64)
        self.assertAlmostEqual(content.sign_test_p(3, 3), 1.0)

    def test_a_proxy_is_scored_apart_whatever_its_status(self):
        results = self.plates([1.0, 1.0])
        results[0].data["checks"][1]["proxy"] = "no DPs where the table has them"
        self.assertEqual(content.score_rows(results, self.refs)["Table 5"], Counter({"reproduced": 1, "proxy": 1}))

    def test_a_variant_is_scored_apart_from_the_default_model(self):
        results = self.plates([1.0, 1.0, 1.0])
        for c in results[0].data["checks"][1:]:
            c["variant"] = "c* 1.7 r_h"
        self.assertEqual(content.score_rows(results, self.refs)["Table 5"], Counter({"reproduced": 1}))
        self.assertEqual(content.score_rows(results, self.refs, "c* 1.7 r_h")["Table 5"], Counter({"reproduced": 2}))
        self.assertEqual(content.variants(results, self.refs), ["c* 1.7 r_h"])
        self.assertEqual(content.score_id("c* 1.7 r_h"), "score-c-1-7-r-h")
        tables = [b for b in content.score(results, self.refs) if getattr(b, "id", "").startswith("score")]
        self.assertEqual([t.id for t in tables], ["score", "score-c-1-7-r-h"])

    def test_every_row_high_is_a_bias_and_a_mixed_table_is_not(self):
        found = content.biases(self.plates([1.08, 1.1, 1.12, 1.15, 1.09, 1.11]), self.refs)
        self.assertEqual([(t, n, h, lo) for t, n, h, lo, *_ in found], [("Table 5", 6, 6, 0)])
        self.assertAlmostEqual(found[0][4], 0.08)
        self.assertEqual(content.biases(self.plates([1.08, 0.9, 1.12, 0.95, 1.09, 1.11]), self.refs), [])
        self.assertEqual(content.biases(self.plates([1.08, 1.1, 1.12, 1.15]), self.refs), [])  # too few rows
        bounded = self.plates([0.5, 0.55, 0.6, 0.52, 0.58, 0.54])
        for c in bounded[0].data["checks"]:  # "below the reference": a bound, not a value to match
            c.update(rel=None, bounds=[0.0, c["reference"]])
        self.assertEqual(content.biases(bounded, self.refs), [])
