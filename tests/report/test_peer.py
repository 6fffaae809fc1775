"""The paper's software beside cytosol (reports/peer.py): pairing and verdicts."""

import unittest

import support  # first: puts reports/ on the path
import synthetic

import matplotlib.figure

import peer
from blocks import Table
from figures import peer_series
from results import References, Result

AT = {"box_um": 50.0}


def result(checks):
    return Result(path=None, data=synthetic.result("stokes_drag_box_sweep", "quick",
                                                   [synthetic.point(AT, {"terminal_velocity_mm_s": 4.83})], checks))


def paper_check(status):
    return synthetic.check("terminal_velocity_mm_s", 4.83, 4.59, rel=0.05, at=AT,
                           reference_name="table2.v_term_mm_s.L50", status=status)


def peer_check(status, measured=4.83, reference=4.85):
    return synthetic.check("terminal_velocity_mm_s", measured, reference, rel=0.01, at=AT,
                           reference_name="espresso.stokes_drag.terminal_velocity_mm_s.L50_rule", status=status)


class PeerTest(unittest.TestCase):
    refs = References(synthetic.REPO / "reference")

    def verdicts(self, checks):
        return [v for *_, v, _table in peer.rows([result(checks)], self.refs)]

    def test_each_verdict(self):
        self.assertEqual(self.verdicts([paper_check("PASS"), peer_check("PASS")]), ["reproduced"])
        self.assertEqual(self.verdicts([paper_check("XFAIL"), peer_check("PASS")]), ["the paper's setup"])
        self.assertEqual(self.verdicts([paper_check("FAIL"), peer_check("PASS")]), ["the paper's setup"])
        self.assertEqual(self.verdicts([paper_check("PASS"), peer_check("XFAIL")]), ["cytosol ≠ ESPResSo"])
        self.assertEqual(self.verdicts([paper_check("XFAIL")]), ["not run in ESPResSo"])

    def test_a_peer_check_at_another_point_is_not_paired(self):
        other = synthetic.check("terminal_velocity_mm_s", 4.83, 4.85, rel=0.01, at={"box_um": 100.0},
                                reference_name="espresso.stokes_drag.terminal_velocity_mm_s.L100", status="PASS")
        self.assertEqual(self.verdicts([paper_check("XFAIL"), other]), ["not run in ESPResSo"])

    def test_section_counts_by_the_papers_table(self):
        blocks = peer.section([result([paper_check("XFAIL"), peer_check("PASS")])], self.refs)
        tables = [b for b in blocks if isinstance(b, Table)]
        counts, detail = tables
        table = self.refs.entries["table2.v_term_mm_s.L50"]["where"]["table"]
        self.assertEqual(counts.rows, [[table, "0", "1", "0", "0"]])
        self.assertEqual(len(detail.rows), 1)
        self.assertEqual(detail.rows[0][-2], "the paper's setup")

    def test_no_peer_checks_says_so(self):
        blocks = peer.section([result([paper_check("PASS")])], self.refs)
        self.assertFalse([b for b in blocks if isinstance(b, Table)])


class PeerSeriesTest(unittest.TestCase):
    def test_both_codes_series_of_the_matching_point_are_drawn(self):
        refs = References(synthetic.REPO / "reference")
        # the same cytosol point rebuilt as another scene first: not the drag's series
        refs.peer_points = [{"case": "stokes_drag_box_sweep", "scene": "suspension", "tag": "other", "match": AT,
                             "series": {"t_us": [0.0, 1000.0], "v_mm_s": [0.0, 9.9]}},
                            {"case": "stokes_drag_box_sweep", "scene": "stokes_drag", "tag": "L50_rule", "match": AT,
                             "series": {"t_us": [0.0, 1000.0], "v_mm_s": [0.0, 4.77]}},
                            {"case": "stokes_drag_box_sweep", "scene": "stokes_drag", "tag": "L100",
                             "match": {"box_um": 100.0}, "series": {"t_us": [0.0, 1000.0], "v_mm_s": [0.0, 5.2]}}]
        data = synthetic.result("stokes_drag_box_sweep", "quick",
                                [synthetic.point(AT, {}, {"t_us": [0.0, 1000.0], "v_mm_s": [0.0, 4.83]})], [],
                                protocol="drag_sphere")
        fig = matplotlib.figure.Figure()
        self.assertIsNot(peer_series.against_espresso(Result(path=None, data=data), refs, fig), False)
        lines = fig.axes[0].get_lines()
        self.assertEqual([l.get_ydata()[-1] for l in lines], [4.83, 4.77])  # cytosol, then ESPResSo; not L100, not the other scene

    def test_nothing_to_draw_without_a_peer_point(self):
        refs = References(synthetic.REPO / "reference")
        refs.peer_points = []
        fig = matplotlib.figure.Figure()
        self.assertFalse(peer_series.against_espresso(result([]), refs, fig))


if __name__ == "__main__":
    unittest.main()
