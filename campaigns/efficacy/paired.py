#!/usr/bin/env python3
"""paired.py RESULTS_DIR [METHOD_A METHOD_B]: method A over method B (default
mfbo over bo) on every campaign under RESULTS_DIR (mfal run's output of one
campaign or of a folder), paired by seed: the mean distinct confirmed
counterexamples per unit of total cost of each, the ratio of the means with
a paired bootstrap 95 % interval (10,000 resamples of the seeds, generator
seed 0), the seeds where A is ahead / behind, and the mean regions found.
Standard library only."""
import json
import os
import random
import sys


def summaries(root):
    for dirpath, _, files in sorted(os.walk(root)):
        if "summary.json" in files and "campaign.json" in files:
            yield dirpath, json.load(open(os.path.join(dirpath, "summary.json")))


def per_seed(summary, method):
    out = {}
    for r in summary["runs"]:
        if r["method"] == method:
            e = r["efficacy"]
            out[r["seed"]] = (e["confirmed_per_cost"], e.get("regions_found", 0))
    return out


def ratio_interval(a, b, resamples=10000, seed=0):
    rng = random.Random(seed)
    n = len(a)
    ratios = []
    for _ in range(resamples):
        idx = [rng.randrange(n) for _ in range(n)]
        sb = sum(b[i] for i in idx)
        if sb > 0:
            ratios.append(sum(a[i] for i in idx) / sb)
    ratios.sort()
    return ratios[int(0.025 * len(ratios))], ratios[int(0.975 * len(ratios)) - 1]


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    ma, mb = (argv[2], argv[3]) if len(argv) > 3 else ("mfbo", "bo")
    print("| campaign | seeds | %s | %s | %s / %s [95 %%] | ahead / behind | regions %s, %s |" % (ma, mb, ma, mb, ma, mb))
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for path, s in summaries(argv[1]):
        a, b = per_seed(s, ma), per_seed(s, mb)
        seeds = sorted(set(a) & set(b))
        if not seeds:
            continue
        xa = [a[k][0] for k in seeds]
        xb = [b[k][0] for k in seeds]
        lo, hi = ratio_interval(xa, xb)
        mean_a, mean_b = sum(xa) / len(xa), sum(xb) / len(xb)
        ahead = sum(1 for u, v in zip(xa, xb) if u > v)
        behind = sum(1 for u, v in zip(xa, xb) if u < v)
        ra = sum(a[k][1] for k in seeds) / len(seeds)
        rb = sum(b[k][1] for k in seeds) / len(seeds)
        ratio = mean_a / mean_b if mean_b > 0 else float("inf")
        print("| `%s` | %d | %.4f | %.4f | %.2f [%.2f, %.2f] | %d / %d | %.1f, %.1f |"
              % (s.get("campaign", os.path.basename(path)), len(seeds), mean_a, mean_b, ratio, lo, hi, ahead, behind, ra, rb))


if __name__ == "__main__":
    main(sys.argv)
