"""The report as a list of blocks, which render_html and render_md each turn into a page."""

from dataclasses import dataclass, field


@dataclass
class Heading:
    text: str
    level: int = 2
    anchor: str = ""


@dataclass
class Para:
    text: str
    tone: str = ""  # "", "good", "bad" or "note"


@dataclass
class Link:
    text: str
    anchor: str


@dataclass
class Table:
    headers: list
    rows: list  # of lists of str or Link
    id: str = ""


@dataclass
class Image:
    src: str  # a file next to the page
    caption: str


@dataclass
class Report:
    title: str
    blocks: list = field(default_factory=list)

    def add(self, *blocks):
        self.blocks.extend(blocks)
