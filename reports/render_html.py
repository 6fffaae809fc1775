"""The report as one HTML page: styles inline, figures as PNG files next to it, nothing fetched.

A small inline script marks <body> with data-images-loaded / data-images-total once the page has
loaded, so a headless browser can tell that every figure was found."""

from html import escape

from blocks import Heading, Image, Link, Para, Table
from results import STATUSES

STYLE = """
body { font-family: sans-serif; margin: 2em auto; max-width: 1200px; color: #222; line-height: 1.4; }
table { border-collapse: collapse; margin: 0.5em 0 1.2em; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 3px 7px; text-align: left; vertical-align: top; }
th { background: #f0f0f0; }
td.PASS, td.XFAIL { background: #dff3df; } td.FAIL, td.XPASS, td.ERROR { background: #f8d7d7; }
td.SKIP { background: #eee; } td.CALIBRATED { background: #fff3cd; } td.XFAIL { color: #555; }
p.good { color: #1a6e1a; } p.bad { color: #a01010; font-weight: bold; } p.note { color: #555; }
figure { margin: 0.5em 0 1.5em; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #444; max-width: 900px; }
h2 { border-bottom: 2px solid #ddd; padding-bottom: 0.2em; margin-top: 2em; }
"""

SCRIPT = """
window.addEventListener('load', function () {
  var imgs = document.images, ok = 0;
  for (var i = 0; i < imgs.length; i++) if (imgs[i].complete && imgs[i].naturalWidth > 0) ok++;
  document.body.setAttribute('data-images-loaded', ok);
  document.body.setAttribute('data-images-total', imgs.length);
});
"""


def _cell(value, tag):
    if isinstance(value, Link):
        return f'<{tag}><a href="#{escape(value.anchor)}">{escape(value.text)}</a></{tag}>'
    text = str(value)
    cls = f' class="{text}"' if text in STATUSES else ""
    return f"<{tag}{cls}>{escape(text)}</{tag}>"


def _block(b):
    if isinstance(b, Heading):
        anchor = f' id="{escape(b.anchor)}"' if b.anchor else ""
        return f"<h{b.level}{anchor}>{escape(b.text)}</h{b.level}>"
    if isinstance(b, Para):
        tone = f' class="{b.tone}"' if b.tone else ""
        return f"<p{tone}>{escape(b.text)}</p>"
    if isinstance(b, Table):
        ident = f' id="{escape(b.id)}"' if b.id else ""
        head = "".join(_cell(h, "th") for h in b.headers)
        body = "\n".join("<tr>" + "".join(_cell(c, "td") for c in row) + "</tr>" for row in b.rows)
        return f"<table{ident}>\n<tr>{head}</tr>\n{body}\n</table>"
    if isinstance(b, Image):
        return (f'<figure><img src="{escape(b.src)}" alt="{escape(b.caption)}">'
                f"<figcaption>{escape(b.caption)}</figcaption></figure>")
    raise TypeError(f"unknown block {b!r}")


def render(report):
    body = "\n".join(_block(b) for b in report.blocks)
    return (f'<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n'
            f"<title>{escape(report.title)}</title>\n"
            f"<style>{STYLE}</style>\n<script>{SCRIPT}</script>\n</head>\n<body>\n"
            f"<h1>{escape(report.title)}</h1>\n{body}\n</body>\n</html>\n")
