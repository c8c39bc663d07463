#!/usr/bin/env python3
"""Writes the family campaign files: a fixed, stratified sample of benchmark
family instances (plugins/simulators/family), one campaign per instance,
every method at the same total cost on the same seeds.

Each instance's strata are pinned in its levels' config (the plugin draws
the rest from the instance seed: the regions' shapes, places and sizes, the
cut axis, the cheap level's errors):
  volume     rare 0.05-0.3 %, moderate 0.3-2 %, common 2-10 % (log-uniform)
  dimension  low 2-5, mid 6-12, high 13-20
  cheap      faithful, biased, shifted, missing, spurious
  cost ratio 1:3, 1:10, 1:30, 1:100 (cheap level 1, exact level the ratio)
Instance i takes cheap quality i mod 5 and dimension stratum (i div 5) mod 3,
so those two strata cross evenly over 30 instances; volume stratum i mod 3
and cost ratio i mod 4 cycle on their own.

The tuning sample is instances 0-29 (this folder); the held-out samples,
instances 30-59 (holdout/), 60-89 (holdout2/) and 90-119 (holdout3/), each
drawn after the one before had been looked at, were drawn by the same rule
and run only to report figures (docs/benchmarks-family.md). --methods picks methods by label (the
baselines, falsify, a variant; VARIANTS only when named).

usage: generate.py [--first I] [--instances N] [--seeds S] [--out DIR]
                   [--methods LABEL,...]
"""
import argparse, json, os, random, sys

VOLUME = [("rare", 0.0005, 0.003), ("moderate", 0.003, 0.02), ("common", 0.02, 0.1)]
DIMENSION = [("low", 2, 5), ("mid", 6, 12), ("high", 13, 20)]
CHEAP = ["faithful", "biased", "shifted", "missing", "spurious"]
RATIO = [3, 10, 30, 100]
TOP_RUNS = 30          # total cost = this many exact-level runs
ITERATIONS = 60        # the baselines' search iterations at most (their CPU time; falsify: until the cost is spent)
OPTIMIZER = {"candidates": 128, "starts": 2, "max_evals": 60}

METHODS = [
    {"name": "mfbo", "label": "MF-BO+ES", "acquisition": "entropy-search", "optimizer": OPTIMIZER,
     "iterations": ITERATIONS},
    {"name": "bo", "label": "BO+EI", "acquisition": "ei", "optimizer": OPTIMIZER, "iterations": ITERATIONS},
    "falsify",
    {"name": "falsify", "label": "falsify, region discount", "acquisition_config": {"region_discount": 0.8}},
]
# Written only when --methods names them: falsify without a rule, to pair against.
VARIANTS = [
    {"name": "falsify", "label": "falsify without spend balance", "acquisition_config": {"search_balance": False}},
    {"name": "falsify", "label": "falsify without probe lead", "acquisition_config": {"probe_lead": False}},
]

def label(method):
    return method if isinstance(method, str) else method.get("label", method["name"])


def instance(i):
    rng = random.Random(1000 + i)
    vname, vlo, vhi = VOLUME[i % 3]
    dname, dlo, dhi = DIMENSION[(i // 5) % 3]
    cheap = CHEAP[i % 5]
    volume = float("%.3g" % (vlo * (vhi / vlo) ** rng.random()))
    dimension = rng.randint(dlo, dhi)
    regions = rng.randint(2 if cheap == "missing" else 1, 4)
    ratio = RATIO[i % 4]
    config = {"instance": i, "dimension": dimension, "regions": regions, "volume": volume, "cheap": cheap}
    strata = {"volume": vname, "dimension": dname, "cheap": cheap, "ratio": "1:%d" % ratio}
    return config, ratio, strata


SCHEMA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "schemas", "campaign.schema.json")


def campaign(i, seeds, methods, out):
    config, ratio, strata = instance(i)
    name = "family-%02d" % i
    levels = [{"simulator": "family-cheap", "config": dict(config, level="cheap"), "cost": 1},
              {"simulator": "family-exact", "config": dict(config, level="exact"), "cost": ratio}]
    return name, {
        "$schema": os.path.relpath(SCHEMA, out).replace(os.sep, "/"),
        "name": name,
        "experiment": name,
        "description": "Benchmark family instance %d: dimension %d, %d region(s), failure volume %.3g %% (%s), "
                       "cheap level %s, cost ratio %s (%s dimension)" % (
                           i, config["dimension"], config["regions"], 100 * config["volume"], strata["volume"],
                           strata["cheap"], strata["ratio"], strata["dimension"]),
        "system": {"levels": levels, "specification": {"formula": "always (y >= 0)"}},
        "methods": methods,
        "initial": {"points": [6, 3]},
        "budget": {"total_cost": TOP_RUNS * ratio},
        "confirm": "immediately",
        "seeds": seeds,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--instances", type=int, default=30)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--first", type=int, default=0, help="the first instance's number")
    ap.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("--methods", default=None, help="comma-separated labels (default: all)")
    args = ap.parse_args()
    methods = METHODS
    if args.methods:
        wanted = args.methods.split(",")
        methods = [m for m in METHODS + VARIANTS if label(m) in wanted]
        missing = set(wanted) - set(label(m) for m in methods)
        if missing:
            sys.exit("generate.py: --methods: no method labelled %s" % ", ".join(sorted(missing)))
    os.makedirs(args.out, exist_ok=True)
    for i in range(args.first, args.first + args.instances):
        name, doc = campaign(i, args.seeds, methods, args.out)
        with open(os.path.join(args.out, name + ".json"), "w") as f:
            json.dump(doc, f, indent=2)
            f.write("\n")


if __name__ == "__main__":
    main()
