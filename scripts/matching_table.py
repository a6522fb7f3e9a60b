#!/usr/bin/env python3
"""Writes results/matching/table.md and the figures section of docs/matching.md from the JSON
files scripts/matching_results.sh makes."""
import argparse
import json
import os
import re

ROWS = [  # file, what was trained on, what was tested on
    ("embedded-on-ddn-val", "embedded (assets/demands.json:seen)", "DDN val (241)"),
    ("embedded-on-own-unseen", "embedded", "assets/demands.json:unseen"),
    ("embedded-on-ddn-train", "embedded", "DDN train (the development set)"),
    ("embedded-table-affordances-only-on-ddn-val",
     "embedded, attributes from the category table only", "DDN val"),
    ("ddn-on-ddn-val", "DDN train", "DDN val"),
    ("ddn-cv5", "DDN train, 5-fold cross-validation", "its held-out folds"),
]


def load(path):
    with open(path) as f:
        return json.load(f)


def miss_kinds(misses_path, groups_path, out_path):
    """Counts (never texts) of the development misses: is an answer among the three best, and
    does the demand set list the category picked instead beside an answer in one need (so
    both satisfy that need in the team's reading: a difference of labelling convention)."""
    with open(groups_path) as f:
        needs = [set(g["categories"]) for g in json.load(f)["groups"]]
    counts = {"misses": 0, "answer_in_top3": 0, "pick_shares_a_need_with_an_answer": 0}
    with open(misses_path) as f:
        for line in f:
            if not line.strip():
                continue
            m = json.loads(line)
            answers, top3 = set(m["answers"]), [c["category"] for c in m["top3"]]
            counts["misses"] += 1
            counts["answer_in_top3"] += bool(answers & set(top3))
            counts["pick_shares_a_need_with_an_answer"] += any(
                top3[0] in n and n & answers for n in needs)
    with open(out_path, "w") as f:
        json.dump(counts, f, indent=1)
        f.write("\n")


def figures(results):
    md = ["| trained on | tested on | method | top-1 | recall@3 | refusal-P | refusal-R | "
          "matched-right | threshold |\n|---|---|---|---:|---:|---:|---:|---:|---:|\n"]
    for name, trained, tested in ROWS:
        d = load(os.path.join(results, name + ".json"))
        for m in d["methods"]:
            md.append("| %s | %s | %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n" % (
                trained, tested, m["method"], m["top1"], m["recall_at_3"],
                m["refusal_precision"], m["refusal_recall"], m["matched_right"], m["threshold"]))
    nav = [("DDN train", "navigation-ddn-matcher.json"),
           ("embedded", "navigation-embedded-matcher.json")]
    md.append("\nNavigation with each matcher, on the same unseen-scene episodes with DDN's "
              "validation instructions (`cogddn eval`, noisy perception, no expert knowledge "
              "base):\n\n| matcher trained on | episodes | NSR [95 % CI] | SPL [95 % CI] | "
              "SSR [95 % CI] |\n|---|---:|---|---|---|\n")
    nsr, causes = {}, {}
    for trained, f in nav:
        c = load(os.path.join(results, f))["cells"]["unseen-unseen"]
        ci = lambda k: "%.1f [%.1f, %.1f]" % (100 * c[k], 100 * c[k + "_ci"][0],
                                              100 * c[k + "_ci"][1])
        md.append("| %s | %d | %s | %s | %s |\n" % (trained, c["episodes"], ci("nsr"),
                                                     ci("spl"), ci("ssr")))
        nsr[trained] = c["nsr"]
        causes[trained] = {}  # "failure: cause" keys, summed by cause
        for key, n in c["causes"].items():
            cause = key.split(": ", 1)[-1]
            causes[trained][cause] = causes[trained].get(cause, 0) + n
    md.append("\nNSR difference (embedded minus DDN-trained): %+.1f points.\n" %
              (100 * (nsr["embedded"] - nsr["DDN train"])))
    kinds = ("Done at a non-goal category", "goal detected, never matched")
    md.append("Failures by cause (of %d episodes each): %s.\n" % (
        c["episodes"], "; ".join("%s: %d with the DDN-trained matcher, %d with the embedded" % (
            k, causes["DDN train"].get(k, 0), causes["embedded"].get(k, 0)) for k in kinds)))
    dev = load(os.path.join(results, "embedded-on-ddn-train-misses.json"))
    md.append("\nThe embedded matcher's %d misses on the development set (DDN train; counted, "
              "never read): an answer is among its three best in %d; in %d the category it "
              "picked instead satisfies, by the demand set, a need together with one of the "
              "answers.\n" % (dev["misses"], dev["answer_in_top3"],
                               dev["pick_shares_a_need_with_an_answer"]))
    return "".join(md)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", required=True)
    ap.add_argument("--docs", required=True)
    ap.add_argument("--wall-s", type=float, required=True)
    ap.add_argument("--dev-misses", required=True, help="match eval --misses of DDN train")
    ap.add_argument("--groups", required=True, help="assets/demand_sources/groups.json")
    a = ap.parse_args()
    miss_kinds(a.dev_misses, a.groups,
               os.path.join(a.results, "embedded-on-ddn-train-misses.json"))
    text = ("Generated by `scripts/matching_results.sh` from `results/matching/*.json`; edit "
            "neither by hand. It took %.0f min here (2 cores).\n\n" % (a.wall_s / 60) +
            figures(a.results))
    with open(os.path.join(a.results, "table.md"), "w") as f:
        f.write(text)
    with open(a.docs) as f:
        doc = f.read()
    begin, end = "<!-- matching:begin -->\n", "<!-- matching:end -->"
    if begin not in doc or end not in doc:
        raise SystemExit("%s has no %s ... %s section" % (a.docs, begin.strip(), end))
    doc = re.sub(re.escape(begin) + ".*?" + re.escape(end), lambda _: begin + text + end, doc,
                 flags=re.S)
    with open(a.docs, "w") as f:
        f.write(doc)
    print("wrote %s/table.md and the figures of %s" % (a.results, a.docs))


if __name__ == "__main__":
    main()
