#!/usr/bin/env python3
"""Per-rule precision of `shadercheck lint` from hand-checked findings (docs/LINT.md).

  lint_precision.py sample FINDINGS.tsv N [--seed S]
      FINDINGS.tsv is scripts/lint_corpus.py --findings output. Picks up to N findings of each
      rule (on inputs glslangValidator accepted), prints each with its source lines for the
      reviewer, and writes FINDINGS.sample.tsv with empty verdict and why columns to fill in
      (tp, fp, unsure; why in a few words).
  lint_precision.py score VERDICTS.tsv... [--now FINDINGS.tsv...] [--split RULE:TEXT]...
      Counts tp / fp / unsure per rule over the filled-in samples. With --now, also the
      precision of the judged findings that today's linter still reports (a finding is the
      same when its file, line, column and rule are): what a change removed or kept. --split
      counts the findings of RULE whose message contains TEXT apart from the others (the kinds
      of a rule that gives them different severities).

The corpus itself is public code fetched for the measurement and not committed; the verdict
files are (tests/lint/precision/), with paths relative to the corpus folder.
"""
import argparse
import collections
import csv
import os
import random
import sys

RELATED = ("interface-input-not-written", "interface-mismatch", "unused-vertex-output")


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f, delimiter="\t"))


def key(r, root=""):
    f = r["file"]
    if root and f.startswith(root):
        f = f[len(root):].lstrip("/")
    return (f, r["line"], r["column"], r["rule"])


def sample(args):
    by = collections.defaultdict(list)
    for r in rows(args.findings):
        if r["severity"] == "note" and r["rule"] in RELATED and "declared here" in r["message"]:
            continue  # a related note is part of its finding
        if r["accepted"] == "yes":
            by[r["rule"]].append(r)
    rnd = random.Random(args.seed)
    out_path = args.findings[:-4] + ".sample.tsv" if args.findings.endswith(".tsv") else args.findings + ".sample"
    with open(out_path, "w", newline="") as out:
        w = csv.writer(out, delimiter="\t", lineterminator="\n")
        w.writerow(["id", "rule", "file", "line", "column", "severity", "message", "verdict", "why"])
        for rule in sorted(by):
            pick = by[rule] if len(by[rule]) <= args.n else rnd.sample(by[rule], args.n)
            pick.sort(key=lambda r: int(r["id"]))
            print("=" * 30, rule, len(by[rule]), "findings, sample", len(pick))
            for r in pick:
                print("--- #%s %s:%s:%s %s: %s" % (r["id"], r["file"], r["line"], r["column"], r["severity"],
                                                r["message"][:220]))
                try:
                    lines = open(r["file"], errors="replace").read().split("\n")
                    n = int(r["line"])
                    for k in range(max(1, n - 3), min(len(lines), n + 2) + 1):
                        print("   %s%4d| %s" % (">" if k == n else " ", k, lines[k - 1][:150]))
                except OSError as e:
                    print("   (%s)" % e)
                w.writerow([r["id"], rule, r["file"], r["line"], r["column"], r["severity"], r["message"], "", ""])
    print("wrote", out_path, file=sys.stderr)


def score(args):
    splits = [s.split(":", 1) for s in args.split or []]

    def kind(r):
        for rule, text in splits:
            if r["rule"] == rule:
                return "%s (%s%s)" % (rule, "" if text in r["message"] else "not ", text)
        return r["rule"]

    judged = {}
    for path in args.verdicts:
        for r in rows(path):
            if r["verdict"] in ("tp", "fp", "unsure"):
                judged[key(r, args.root)] = (r["verdict"], kind(r))
    now = None
    if args.now:
        now = set()
        for path in args.now:
            for r in rows(path):
                now.add(key(r, args.root))
    count = collections.defaultdict(collections.Counter)
    kept = collections.defaultdict(collections.Counter)
    for k, (v, name) in judged.items():
        count[name][v] += 1
        if now is not None and k in now:
            kept[name][v] += 1

    def pct(c):
        n = c["tp"] + c["fp"]
        return "%d %%" % round(100 * c["tp"] / n) if n else "-"

    head = "| rule | tp | fp | unsure | precision |" + (" still reported: tp / fp | precision |" if now is not None else "")
    print(head)
    print("|---" * (head.count("|") - 1) + "|")
    for rule in sorted(count):
        c = count[rule]
        line = "| %s | %d | %d | %d | %s |" % (rule, c["tp"], c["fp"], c["unsure"], pct(c))
        if now is not None:
            k = kept[rule]
            line += " %d / %d | %s |" % (k["tp"], k["fp"], pct(k))
        print(line)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("sample")
    s.add_argument("findings")
    s.add_argument("n", type=int)
    s.add_argument("--seed", type=int, default=19)
    c = sub.add_parser("score")
    c.add_argument("verdicts", nargs="+")
    c.add_argument("--now", nargs="+", metavar="FINDINGS")
    c.add_argument("--root", default="", help="the corpus folder the files' paths start with (left out)")
    c.add_argument("--split", action="append", metavar="RULE:TEXT")
    args = ap.parse_args()
    sample(args) if args.cmd == "sample" else score(args)


if __name__ == "__main__":
    main()
