#!/usr/bin/env python3
"""compare_reports.py KIND A B: exits 1 (saying where) unless A and B hold the same
outputs, field by field, leaving out the fields that hold times, the run's wall clock
or host, and with the two runs' output folders named alike.

  json   two `run --json` reports
  junit  two `run --junit` reports
  grades two `grade --out` folders: gradebook.csv, summary.md and every student's
         report.md / report.html byte for byte; results.json field by field"""
import json, os, re, sys
import xml.etree.ElementTree as ET

TIME_KEYS = {"time_ms", "phases_ms", "wall_ms", "time", "timestamp", "hostname"}


def strip(x, a_dir, b_dir):
    if isinstance(x, dict):
        return {k: strip(v, a_dir, b_dir) for k, v in x.items() if k not in TIME_KEYS}
    if isinstance(x, list):
        return [strip(v, a_dir, b_dir) for v in x]
    if isinstance(x, str) and a_dir:
        return x.replace(a_dir, "OUT").replace(b_dir, "OUT")
    return x


def diff(a, b, path="$"):
    if type(a) != type(b):
        return f"{path}: {a!r} != {b!r}"
    if isinstance(a, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                return f"{path}.{k}: only in {'B' if k not in a else 'A'}"
            d = diff(a[k], b[k], f"{path}.{k}")
            if d: return d
        return None
    if isinstance(a, list):
        if len(a) != len(b):
            return f"{path}: {len(a)} entries != {len(b)}"
        for i, (x, y) in enumerate(zip(a, b)):
            d = diff(x, y, f"{path}[{i}]")
            if d: return d
        return None
    return None if a == b else f"{path}: {a!r} != {b!r}"


def xml_tree(path):
    def conv(e):
        return {"tag": e.tag, "attrib": {k: v for k, v in e.attrib.items() if k not in TIME_KEYS},
                "text": (e.text or "").strip(), "children": [conv(c) for c in e]}
    return conv(ET.parse(path).getroot())


def main():
    kind, a, b = sys.argv[1:4]
    if kind == "json":
        d = diff(strip(json.load(open(a)), "", ""), strip(json.load(open(b)), "", ""))
    elif kind == "junit":
        d = diff(xml_tree(a), xml_tree(b))
    elif kind == "grades":
        d = None
        files = ["gradebook.csv", "summary.md"]
        for root, _, names in os.walk(os.path.join(a, "students")):
            files += [os.path.relpath(os.path.join(root, n), a) for n in names if n.startswith("report.")]
        for rel in sorted(files):
            fa, fb = os.path.join(a, rel), os.path.join(b, rel)
            if not os.path.exists(fb):
                d = f"{rel}: missing in {b}"
                break
            ta, tb = open(fa, "rb").read(), open(fb, "rb").read()
            if rel == "summary.md":  # its last lines say how long the run took
                ta, tb = (re.sub(rb"[0-9.]+ s\b", b"T s", t) for t in (ta, tb))
            if ta != tb:
                d = f"{rel}: differs"
                break
        if not d:
            ja = strip(json.load(open(os.path.join(a, "results.json"))), os.path.abspath(a), os.path.abspath(b))
            jb = strip(json.load(open(os.path.join(b, "results.json"))), os.path.abspath(a), os.path.abspath(b))
            d = diff(ja, jb, "results.json")
        if not d:  # every image the reports link to is there too
            for root, _, names in os.walk(a):
                for n in names:
                    if n.endswith(".png"):
                        rel = os.path.relpath(os.path.join(root, n), a)
                        if not os.path.exists(os.path.join(b, rel)):
                            d = f"{rel}: image missing in {b}"
    else:
        sys.exit("unknown kind " + kind)
    if d:
        print(f"{a} and {b} differ: {d}", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
