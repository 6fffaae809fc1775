"""The paper's software beside cytosol: each paper number with ESPResSo's value on the same scene
(reference/espresso/, bench/peers/espresso/) and a verdict.

A paper check is paired with the ESPResSo check of the same result, measure and judged point.
Verdicts:
- reproduced: cytosol meets the paper and ESPResSo on the same scene;
- the paper's setup: cytosol = ESPResSo within the target, both miss the paper (the paper's
  number depends on something it does not state);
- cytosol ≠ ESPResSo: the two codes differ on the same scene (open, or a found cause in the
  check's xfail);
- not run in ESPResSo: no ESPResSo check at this point."""

from collections import Counter, defaultdict

import compare
from blocks import Heading, Para, Table
from names import difference, number, settings
from results import canonical, checked_at

PEER_PREFIX = "espresso."
VERDICTS = ("reproduced", "the paper's setup", "cytosol ≠ ESPResSo", "not run in ESPResSo")


def is_peer(check):
    return check.get("reference_name", "").startswith(PEER_PREFIX)


def verdict(paper, peer):
    """The verdict of a paper check given its ESPResSo check (None where there is none)."""
    if peer is None or peer.get("status") == "SKIP":
        return VERDICTS[3]
    if peer.get("status") != "PASS":
        return VERDICTS[2]
    return VERDICTS[0] if paper.get("status") == "PASS" else VERDICTS[1]


def rows(results, refs):
    """[(result, paper check, judged point, peer check or None, verdict, the paper's table)] for every
    paper check that judged a point (SKIPs are not paired)."""
    out = []
    for r in results:
        judged = checked_at(r)
        peers = {(c.get("measure"), canonical(at)): c for c, at in judged if is_peer(c)}
        for c, at in judged:
            if is_peer(c) or c.get("status") == "SKIP" or not c.get("reference_name"):
                continue
            peer = peers.get((c.get("measure"), canonical(at)))
            where = refs.entries.get(c["reference_name"], {}).get("where", {})
            out.append((r, c, at, peer, verdict(c, peer), where.get("table", c["reference_name"].split(".")[0])))
    return out


def section(results, refs):
    """The report's section: the verdict counts per paper table, then every ESPResSo check beside the
    paper's number where one judged the same point."""
    paired = rows(results, refs)
    # Where several paper checks judged the peer's point (a value and a range), the first with a value.
    paper_of = {}
    for _r, c, _at, p, v, _t in paired:
        if p is not None and (id(p) not in paper_of or paper_of[id(p)][0].get("reference") is None):
            paper_of[id(p)] = (c, v)
    side = [(r, c, at) for r in results for c, at in checked_at(r) if is_peer(c) and c.get("status") != "SKIP"]
    out = [Heading("Against the paper's software (ESPResSo 4.2.2, same scene)")]
    if not side:
        return out + [Para("No result holds a check against reference/espresso/ (bench/peers/espresso/run "
                           "makes them).", "note")]
    counts = defaultdict(Counter)
    for *_, v, table in paired:
        counts[table][v] += 1
    out.append(Table(["paper table", *VERDICTS],
                     [[t, *[str(counts[t][v]) for v in VERDICTS]] for t in sorted(counts)], id="peer-verdicts"))
    detail = []
    for r, c, at in side:
        paper, v = paper_of.get(id(c), (None, "no paper number here"))
        detail.append([r.name, c.get("measure", ""), settings(compare.shown_at(r, at)),
                       number(paper.get("reference")) if paper else "–",
                       number(c.get("reference")), number(c.get("measured")), c.get("unit", ""),
                       difference(c.get("measured"), c.get("reference")), c.get("status", ""), v,
                       c.get("xfail", "")])
    out.append(Table(["result", "measure", "at", "paper", "ESPResSo, same scene", "cytosol", "unit",
                      "cytosol - ESPResSo", "status", "verdict", "the difference's cause (xfail)"], detail,
                     id="peer-rows"))
    return out
