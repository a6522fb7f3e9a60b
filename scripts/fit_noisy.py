#!/usr/bin/env python3
"""Fits noisy perception's rates to the learned detector's measured errors.

Reads the learned mode's figures in results/perception_eval/perception_eval.json (unseen
houses, at the model card's operating threshold) and writes results/noisy_fit.json: each rate
with the figure it comes from. core/perception/perception_spec.h carries these values as
noisy's defaults; a test holds the two equal. docs/perception.md shows the fit (the network
beside noisy, the same figures).

    scripts/fit_noisy.py [results/perception_eval/perception_eval.json] [results/noisy_fit.json]
"""
import json
import math
import random
import sys

CONFUSION = 0.03  # noisy's wrong-category rate: not measured for the network, kept


def normal_cdf(z):
    return 0.5 * math.erfc(-z / math.sqrt(2))


def normal_quantile(p):
    lo, hi = -10.0, 10.0
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if normal_cdf(mid) < p else (lo, mid)
    return 0.5 * (lo + hi)


def both_below(z, rho, steps=4000):
    """P(X < z, Y < z) for standard normals of correlation rho (one-dimensional integral)."""
    if rho <= 0:
        return normal_cdf(z) ** 2
    s = math.sqrt(1 - rho * rho)
    lo, total = -10.0, 0.0
    dx = (z - lo) / steps
    for i in range(steps):
        x = lo + (i + 0.5) * dx
        total += math.exp(-x * x / 2) / math.sqrt(2 * math.pi) * normal_cdf((z - rho * x) / s) * dx
    return total


def persistence(p, q):
    """The latent correlation whose misses (rate p) repeat with probability q."""
    if not 0 < p < 1 or q <= p:
        return 0.0
    z, target = normal_quantile(p), p * q
    lo, hi = 0.0, 0.99
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if both_below(z, mid) < target else (lo, mid)
    return 0.5 * (lo + hi)


def iou(a, b):
    w = min(a[2], b[2]) - max(a[0], b[0])
    h = min(a[3], b[3]) - max(a[1], b[1])
    if w <= 0 or h <= 0:
        return 0.0
    inter = w * h
    area = lambda r: max(0.0, r[2] - r[0]) * max(0.0, r[3] - r[1])
    return inter / (area(a) + area(b) - inter)


def jitter_median_iou(sigma, samples=20000):
    """Median IoU of a unit box whose edges move by sigma (x its side), among IoU >= 0.5."""
    rng = random.Random(0)
    values = []
    for _ in range(samples):
        box = [rng.gauss(0, sigma), rng.gauss(0, sigma), 1 + rng.gauss(0, sigma),
               1 + rng.gauss(0, sigma)]
        v = iou(box, [0, 0, 1, 1])
        if v >= 0.5:
            values.append(v)
    values.sort()
    return values[len(values) // 2] if values else 0.0


def box_noise(median_iou):
    lo, hi = 0.0, 0.5
    for _ in range(25):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if jitter_median_iou(mid) > median_iou else (lo, mid)
    return 0.5 * (lo + hi)


def main():
    source = sys.argv[1] if len(sys.argv) > 1 else "results/perception_eval/perception_eval.json"
    out = sys.argv[2] if len(sys.argv) > 2 else "results/noisy_fit.json"
    figures = json.load(open(source))
    net = figures["modes"]["learned"]
    rates, basis = {"min_pixels": figures["min_pixels"]}, {}

    # Recall by size: noisy finds an object when it neither misses nor confuses it.
    for name, b in zip(["small", "medium", "large"], net["recall_by_pixels"]):
        rates["miss_probability_" + name] = max(0.0, 1 - b["recall"] / (1 - CONFUSION))
        basis["miss_probability_" + name] = "recall %g%s px: %.4f" % (
            b["from"], "-%g" % b["to"] if b["to"] is not None else "+", b["recall"])

    # Beyond 4 m, a further miss only if the network's recall falls there.
    near = [b for b in net["recall_by_distance_m"] if b["to"] is not None and b["to"] <= 4]
    far = [b for b in net["recall_by_distance_m"] if b["from"] >= 4]
    recall = lambda bins: sum(b["recall"] * b["objects"] for b in bins) / max(
        1, sum(b["objects"] for b in bins))
    rates["far_m"] = 4.0
    rates["far_miss_probability"] = max(0.0, 1 - recall(far) / recall(near))
    basis["far_miss_probability"] = "recall within 4 m %.4f, beyond %.4f" % (recall(near),
                                                                              recall(far))

    runs = net["consecutive_misses"]
    rates["miss_persistence"] = persistence(runs["miss_rate"], runs["miss_after_miss"])
    basis["miss_persistence"] = "misses %.4f, after a miss %.4f (%d pairs)" % (
        runs["miss_rate"], runs["miss_after_miss"], runs["pairs"])

    # The median length of a 3D Gaussian of unit std per axis is 1.5382.
    centre = [b for b in net["center_error_by_distance_m"] if b["to"] is not None and b["to"] <= 4]
    relative = sum(b["median_relative"] * b["matches"] for b in centre) / max(
        1, sum(b["matches"] for b in centre))
    rates["center_noise_fraction"] = relative / 1.5382
    basis["center_noise_fraction"] = "median 3D centre error within 4 m %.4f x distance" % relative

    rates["box_noise_fraction"] = box_noise(net["true_positive_iou_median"])
    basis["box_noise_fraction"] = "median IoU of true positives %.4f" % net[
        "true_positive_iou_median"]

    # The network's false positives include its wrong categories; noisy makes those itself.
    per_frame_tp = net["true_positives"] / figures["frames"]
    rates["false_positives_per_frame"] = max(
        0.0, net["false_positives_per_frame"] - CONFUSION * per_frame_tp)
    basis["false_positives_per_frame"] = "%.4f per frame, less noisy's confusions" % net[
        "false_positives_per_frame"]
    rates["confusion_probability"] = CONFUSION
    basis["confusion_probability"] = "not measured for the network; kept"
    rates["confusion_neighbours"] = 3

    rounded = {k: (round(v, 3) if isinstance(v, float) else v) for k, v in rates.items()}
    json.dump({"source": source, "frames": figures["frames"], "scenes": figures["scenes"],
               "rates": rounded, "basis": basis}, open(out, "w"), indent=1)
    open(out, "a").write("\n")
    print(json.dumps(rounded, indent=1))


if __name__ == "__main__":
    main()
