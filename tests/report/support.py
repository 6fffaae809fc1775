"""What the report's tests share: running report.py in-process, and reading tables out of its HTML."""

import contextlib
import io
import sys
import tempfile
from html.parser import HTMLParser
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "reports"))

import report  # noqa: E402


def run_report(results_dir, out_dir, baseline=None):
    """report.py's exit status; the report lies in out_dir."""
    argv = [str(results_dir), "--out", str(out_dir)] + (["--baseline", str(baseline)] if baseline else [])
    with contextlib.redirect_stdout(io.StringIO()):
        return report.main(argv)


class RenderedEverything:
    """A test-class mixin: setUpClass writes every synthetic result and renders their report.

    Sets cls.tmp (a TemporaryDirectory), cls.results, cls.out (the report folder) and cls.code."""

    @classmethod
    def setUpClass(cls):
        import synthetic

        cls.tmp = tempfile.TemporaryDirectory()
        root = Path(cls.tmp.name)
        cls.results = synthetic.write(root / "results", synthetic.everything())
        cls.out = root / "report"
        cls.code = run_report(cls.results, cls.out)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()


class _Tables(HTMLParser):
    def __init__(self):
        super().__init__()
        self.tables, self.images, self.body = {}, [], {}
        self._rows = self._cell = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "table":
            self._rows = self.tables.setdefault(a.get("id") or f"table-{len(self.tables)}", [])
        elif tag == "tr" and self._rows is not None:
            self._rows.append([])
        elif tag in ("td", "th") and self._rows is not None:
            self._cell = []
        elif tag == "img":
            self.images.append(a.get("src"))
        elif tag == "body":
            self.body = a

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self._cell is not None:
            self._rows[-1].append("".join(self._cell).strip())
            self._cell = None
        elif tag == "table":
            self._rows = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell.append(data)


def read_html(text):
    """(tables {id: [[cell text]] with the header row first}, img srcs, body attributes)."""
    p = _Tables()
    p.feed(text)
    return p.tables, p.images, p.body


def summary_table(text):
    """{label: value} from the HTML summary table."""
    rows = read_html(text)[0]["summary"]
    return {r[0]: r[1] for r in rows[1:]}
