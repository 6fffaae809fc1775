"""The figures of each case: one module per case, one function per figure, registered by case name.

Adding a figure is one function and one line:

    @figure("my_case", caption="What it shows (the paper's Figure N).")
    def my_plot(result, refs, fig):      # result: results.Result, refs: results.References
        ax = fig.subplots()              # fig: a matplotlib Figure (Agg)
        ...                              # return False when there is nothing to draw

A figure that lacks what it needs raises plotting.Skip: the report says so and goes on. One that has
nothing to show for this result (a sweep plot of a single-point tier) returns False and is left out.
"""

import importlib
import pkgutil
from dataclasses import dataclass
from pathlib import Path

from plotting import SIZE, Skip, save

REGISTRY = {}  # case -> [Spec]


@dataclass
class Spec:
    name: str
    caption: str
    draw: object
    size: tuple


@dataclass
class Drawn:
    """A figure of the report: its PNG (None when not drawn), caption, and a note when not drawn."""

    png: str
    caption: str
    note: str = ""


def figure(*cases, caption, size=SIZE):
    """Registers the decorated function as a figure of each named case."""

    def register(fn):
        for case in cases:
            REGISTRY.setdefault(case, []).append(Spec(fn.__name__, caption, fn, size))
        return fn

    return register


def draw_case(result, refs, out_dir):
    """Every registered figure of result's case, as Drawn, written to out_dir/<result>.<figure>.png.

    A figure that returned False (nothing to draw in this tier) is left out; one that raised Skip, or
    failed on data of an unexpected shape, is kept with a note, so that the report says so."""
    drawn = []
    for spec in REGISTRY.get(result.case, []):
        png = f"{result.name}.{spec.name}.png"
        try:
            if save(Path(out_dir) / png, lambda fig: spec.draw(result, refs, fig), spec.size):
                drawn.append(Drawn(png, spec.caption))
        except Skip as e:
            drawn.append(Drawn(None, spec.caption, str(e)))
        except (KeyError, ValueError, TypeError, IndexError) as e:
            drawn.append(Drawn(None, spec.caption, f"not drawn: {type(e).__name__}: {e}"))
    return drawn


def _load_modules():
    for m in pkgutil.iter_modules(__path__):
        importlib.import_module(f"{__name__}.{m.name}")


_load_modules()
