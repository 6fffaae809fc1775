"""The figures' shared helpers draw what the result holds."""

import unittest

import pandas as pd

import support  # noqa: F401  first: puts reports/ on the path

from matplotlib.figure import Figure
from plotting import rule_friction


class RuleFrictionTest(unittest.TestCase):
    def vertical_lines(self, frame):
        ax = Figure().subplots()
        rule_friction(ax, frame)
        return [(line.get_xdata()[0], line.get_label()) for line in ax.get_lines()]

    def test_one_line_at_the_value_the_solver_computed(self):
        frame = pd.DataFrame({"coupling_pg_us": [0.5, 1.0, 2.0], "coupling_gamma_rule_pg_us": [0.4851, 0.4851, None]})
        self.assertEqual(self.vertical_lines(frame), [(0.485, "the group's rule, 0.485 nN s/m")])

    def test_nothing_for_a_result_without_the_measure(self):
        self.assertEqual(self.vertical_lines(pd.DataFrame({"coupling_pg_us": [0.5, 1.0]})), [])


if __name__ == "__main__":
    unittest.main()
