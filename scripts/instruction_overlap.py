#!/usr/bin/env python3
"""How close DDN's val instructions are to its train instructions.

Writes results/instruction_overlap.json (docs/evaluation.md quotes it):
  near_paraphrase  val instructions whose most similar train instruction has TF-IDF cosine
                   >= 0.8 (word unigrams, lower case, idf = ln((1 + N) / (1 + df)) + 1 over
                   both files, vectors scaled to unit length)
  same_answer_set  val instructions whose category set equals some train instruction's
  cosine_at_least  the same count for other thresholds

  scripts/instruction_overlap.py [--ddn ../shared/data/ddn] [--out results/instruction_overlap.json]
"""
import argparse
import collections
import json
import math
import os
import re


def words(text):
    return re.findall(r"[a-z0-9']+", text.lower())


def tfidf(docs, idf):
    out = []
    for d in docs:
        counts = collections.Counter(words(d))
        v = {w: c * idf[w] for w, c in counts.items()}
        norm = math.sqrt(sum(x * x for x in v.values())) or 1.0
        out.append({w: x / norm for w, x in v.items()})
    return out


def cosine(a, b):
    if len(a) > len(b):
        a, b = b, a
    return sum(x * b.get(w, 0.0) for w, x in a.items())


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ddn", default="../shared/data/ddn")
    ap.add_argument("--out", default="results/instruction_overlap.json")
    a = ap.parse_args()
    with open(os.path.join(a.ddn, "instruction_train_check.json")) as f:
        train = json.load(f)
    with open(os.path.join(a.ddn, "instruction_val_check.json")) as f:
        val = json.load(f)
    train_texts, val_texts = list(train), list(val)
    docs = train_texts + val_texts
    df = collections.Counter(w for d in docs for w in set(words(d)))
    n = len(docs)
    idf = {w: math.log((1 + n) / (1 + c)) + 1 for w, c in df.items()}
    tv, vv = tfidf(train_texts, idf), tfidf(val_texts, idf)
    best = [max(cosine(v, t) for t in tv) for v in vv]
    train_sets = {frozenset(cats) for cats in train.values()}
    same = sum(frozenset(val[t]) in train_sets for t in val_texts)
    thresholds = [0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
    result = {
        "source": {"train": "instruction_train_check.json", "val": "instruction_val_check.json"},
        "train_instructions": len(train_texts),
        "val_instructions": len(val_texts),
        "exact_duplicates": sum(t in train for t in val_texts),
        "near_paraphrase": {"threshold": 0.8, "count": sum(b >= 0.8 - 1e-12 for b in best),
                            "share": sum(b >= 0.8 - 1e-12 for b in best) / len(best)},
        "same_answer_set": {"count": same, "share": same / len(val_texts)},
        "cosine_at_least": {str(t): sum(b >= t - 1e-12 for b in best) for t in thresholds},
        "median_best_cosine": sorted(best)[len(best) // 2],
        "made_by": "scripts/instruction_overlap.py",
    }
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    with open(a.out, "w") as f:
        json.dump(result, f, indent=1, sort_keys=True)
        f.write("\n")
    print(json.dumps(result, indent=1, sort_keys=True))


if __name__ == "__main__":
    main()
