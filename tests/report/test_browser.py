"""The HTML report in headless Chromium: every figure loads, the summary counts match the result files.

Skipped when /usr/bin/chromium is absent (Debian: apt-get install chromium)."""

import subprocess
import unittest
from pathlib import Path

import support
from test_report import expected_counts

CHROMIUM = Path("/usr/bin/chromium")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]
TIMEOUT_S = 120


@unittest.skipUnless(CHROMIUM.exists(), f"{CHROMIUM} is not installed (apt-get install chromium)")
class BrowserTest(support.RenderedEverything, unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.page = (cls.out / "index.html").as_uri()
        cls.profile = Path(cls.tmp.name) / "profile"
        cls.dom = None

    def dumped_dom(self):
        if type(self).dom is None:
            type(self).dom = self.chromium("--dump-dom")
        return type(self).dom

    def chromium(self, *args):
        run = subprocess.run([str(CHROMIUM), *FLAGS, f"--user-data-dir={self.profile}", *args, self.page],
                             capture_output=True, text=True, timeout=TIMEOUT_S)
        self.assertEqual(run.returncode, 0, run.stderr[-2000:])
        return run.stdout

    def test_every_image_loads(self):
        tables, images, body = support.read_html(self.dumped_dom())
        pngs = sorted(p.name for p in self.out.glob("*.png"))
        self.assertEqual(sorted(images), pngs)
        self.assertEqual(body.get("data-images-total"), str(len(pngs)))
        self.assertEqual(body.get("data-images-loaded"), str(len(pngs)), "some <img> did not load")

    def test_summary_counts_match_the_result_files(self):
        statuses, files = expected_counts(self.results)
        summary = support.summary_table(self.dumped_dom())
        self.assertEqual(summary["result files"], str(len(files)))
        self.assertEqual(summary["checks"], str(sum(statuses.values())))
        self.assertEqual(summary["passed"], str(statuses["PASS"]))
        self.assertEqual(summary["failed"], str(statuses["FAIL"]))

    def test_screenshot(self):
        shot = Path(self.tmp.name) / "page.png"
        self.chromium(f"--screenshot={shot}", "--window-size=1280,2000")
        self.assertGreater(shot.stat().st_size, 10_000)


if __name__ == "__main__":
    unittest.main()
