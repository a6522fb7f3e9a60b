#!/usr/bin/env python3
"""Writes assets/demands.json, the demand matcher's default data, from its sources.

assets/demand_sources/ holds what the team wrote:
  written.json  whole sentences, already split into seen and unseen;
  groups.json   needs: the categories that satisfy each, and phrases of five kinds
                (function, place, activity, state: fragments; sentences: whole ones);
  names.json    what people call each category when they ask for it by name;
  frames.json   the sentence frames each fragment kind goes into, per part;
  outside.json  demands nothing in a house satisfies (one in five to the unseen part, by a
                hash of the text): the matcher calibrates refusal on them.
Inside every group and kind, a quarter of the phrases (by a hash of their text) goes to the
unseen part, and the unseen part uses its own frames: so unseen demands differ from seen ones
in their words, not by copying. Deterministic; --check exits 1 when the committed file
differs from what the sources give.
"""
import argparse
import hashlib
import json
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
SOURCES = ROOT / "assets" / "demand_sources"
OUT = ROOT / "assets" / "demands.json"
KINDS = ("function", "place", "activity", "state")


def digest(text):
    return int(hashlib.sha1(text.encode("utf-8")).hexdigest(), 16)


def sentence(frame, phrase):
    text = frame.replace("{}", phrase)
    words = text.split(" ")
    words = ["I" if w == "i" else "I" + w[1:] if w.startswith("i'") else w for w in words]
    text = " ".join(words)
    return text[0].upper() + text[1:]


def add(part, text, categories):
    answers = part.setdefault(text, [])
    answers.extend(c for c in categories if c not in answers)


def compose():
    written = json.loads((SOURCES / "written.json").read_text())
    groups = json.loads((SOURCES / "groups.json").read_text())["groups"]
    frames = json.loads((SOURCES / "frames.json").read_text())
    parts = {"seen": {}, "unseen": {}}
    for name in parts:
        for text, categories in written[name].items():
            add(parts[name], text, categories)
    for group in groups:
        cats = group["categories"]
        for kind in KINDS + ("sentences",):
            phrases = sorted(group.get(kind, []), key=digest)
            for k, phrase in enumerate(phrases):
                name = "unseen" if k % 4 == 3 else "seen"
                if kind == "sentences":
                    text = phrase[0].upper() + phrase[1:]
                else:
                    choices = frames[kind][name]
                    text = sentence(choices[digest(phrase) % len(choices)], phrase)
                add(parts[name], text, cats)
    names = json.loads((SOURCES / "names.json").read_text())["names"]
    for category, called in names.items():
        for k, name in enumerate(sorted(called, key=digest)):
            part = "unseen" if k % 4 == 3 else "seen"
            # a name goes into two frames of its part: asking by name is short, so the
            # frame words would otherwise weigh as much as the name
            choices = frames["name"][part]
            for j in range(2 if part == "seen" else 1):
                frame = choices[(digest(name) + j) % len(choices)]
                add(parts[part], sentence(frame, name), [category])
    for text in [t for t in parts["unseen"] if t in parts["seen"]]:
        del parts["unseen"][text]
    outside = {"seen": [], "unseen": []}
    for text in sorted(json.loads((SOURCES / "outside.json").read_text())["demands"]):
        outside["unseen" if digest(text) % 5 == 0 else "seen"].append(text)
    return {
        "version": 1,
        "about": "CogDDN Studio's own demand set: what a person might say at home, each with the "
        "object categories (assets/categories.json) that satisfy it. Written by the project "
        "team (assets/demand_sources/) and composed by scripts/compose_demands.py; no "
        "instruction is a near copy of a DDN instruction (tests/core/demands_asset_test.cpp). "
        "'seen' is the default training data of the demand matcher; 'unseen' is held out. "
        "'outside' lists demands nothing in a house satisfies, split the same way.",
        "seen": parts["seen"],
        "unseen": parts["unseen"],
        "outside": outside,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="only compare with the committed file")
    args = ap.parse_args()
    text = json.dumps(compose(), indent=1, ensure_ascii=False) + "\n"
    if args.check:
        if OUT.read_text() != text:
            sys.exit(f"{OUT} is not what scripts/compose_demands.py makes of assets/demand_sources/")
        return
    OUT.write_text(text)
    d = json.loads(text)
    print(f"{OUT}: seen {len(d['seen'])}, unseen {len(d['unseen'])}, outside "
          f"{len(d['outside']['seen'])} + {len(d['outside']['unseen'])}")


if __name__ == "__main__":
    main()
