"""The report as Markdown (GitHub flavour), figures as PNG files next to it."""

from blocks import Heading, Image, Link, Para, Table


def _cell(value):
    text = f"[{value.text}](#{value.anchor})" if isinstance(value, Link) else str(value)
    return text.replace("|", "\\|").replace("\n", " ")


def _block(b):
    if isinstance(b, Heading):
        anchor = f'<a id="{b.anchor}"></a>\n\n' if b.anchor else ""
        return anchor + "#" * b.level + " " + b.text
    if isinstance(b, Para):
        return f"**{b.text}**" if b.tone == "bad" else b.text
    if isinstance(b, Table):
        lines = ["| " + " | ".join(_cell(h) for h in b.headers) + " |", "|" + " --- |" * len(b.headers)]
        lines += ["| " + " | ".join(_cell(c) for c in row) + " |" for row in b.rows]
        return "\n".join(lines)
    if isinstance(b, Image):
        return f"![{b.caption}]({b.src})\n\n*{b.caption}*"
    raise TypeError(f"unknown block {b!r}")


def render(report):
    return f"# {report.title}\n\n" + "\n\n".join(_block(b) for b in report.blocks) + "\n"
