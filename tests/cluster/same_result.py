"""Exits 1 unless two result files hold the same points to the bit and the same checks.

    same_result.py MERGED.json DIRECT.json

The same points: the same parameters in the same order, and the same JSON text of each
point's measured values and series (JSON doubles round-trip exactly, so equal text is equal
bits); the same checks: name, status and measured value, one by one; the same status; and
nothing missing.
"""
import json
import sys


def main(merged_path, direct_path):
    merged, direct = (json.load(open(p)) for p in (merged_path, direct_path))
    problems = []
    if merged.get("missing"):
        problems.append(f"{len(merged['missing'])} points missing from the merge")
    a, b = merged["points"], direct["points"]
    if len(a) != len(b):
        problems.append(f"{len(a)} points merged, {len(b)} in the direct run")
    for i, (p, q) in enumerate(zip(a, b)):
        if p["parameters"] != q["parameters"]:
            problems.append(f"point {i}: parameters differ")
        for part in ("measured", "series"):
            if json.dumps(p[part], sort_keys=True) != json.dumps(q[part], sort_keys=True):
                problems.append(f"point {i}: {part} differ")
    checks = [[(k["name"], k["status"], k["measured"]) for k in r["checks"]] for r in (merged, direct)]
    if checks[0] != checks[1]:
        problems.append(f"checks differ: {checks[0]} vs {checks[1]}")
    if merged["status"] != direct["status"]:
        problems.append(f"status {merged['status']} merged, {direct['status']} direct")
    name = f"{merged['case']}.{merged['tier']}"
    if problems:
        print(f"{name}: merged != direct:\n  " + "\n  ".join(problems))
        return 1
    print(f"{name}: merged = direct: {len(a)} points to the bit, {len(checks[0])} checks, {merged['status']}")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
