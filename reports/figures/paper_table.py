"""A paper table beside the measured values, drawn as a figure (the report's blocks hold no per-case tables)."""

from names import number


def draw_table(fig, headers, rows, title):
    """rows: lists of numbers, strings or None (missing), each shown with names.number."""
    ax = fig.subplots()
    ax.axis("off")
    cells = [[number(v) for v in r] for r in rows]
    t = ax.table(cellText=cells, colLabels=headers, loc="center", cellLoc="center")
    t.auto_set_font_size(False)
    t.set_fontsize(7)
    t.scale(1.0, 1.4)
    ax.set_title(title, fontsize=8, wrap=True)
