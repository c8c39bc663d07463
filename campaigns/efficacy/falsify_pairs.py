#!/usr/bin/env python3
"""falsify_pairs.py OUT_DIR [--config JSON] [--seeds N] CAMPAIGN.json...: a copy
of each campaign whose methods are the recommended method ("falsify") over
every level and its one-level form (BO with the same failure-search settings
and confirmation rule, no design point) on the top level alone, the
campaign's total cost, iterations and seeds otherwise kept (--seeds: 0..N-1).
--config: acquisition_config keys added to both (e.g. '{"explore_share": 0}').
paired.py OUT_RESULTS then prints falsify MF ÷ falsify on the top level alone
(the MF run is method "mfbo", the top-level one "bo"). Standard library only."""
import argparse
import json
import os

# The falsify preset's failure-search settings (core/campaign/falsify.cpp).
PRESET = {"skip_refuted": True, "phase": "auto", "explore_share": 0.25, "probe_lead": True}
OPTIMIZER = {"candidates": 128, "starts": 2, "max_evals": 60}


def pair(campaign, extra, seeds):
    c = dict(campaign)
    c.pop("$schema", None)
    c["methods"] = [
        {"name": "falsify", "label": "falsify MF", "acquisition_config": dict(extra)},
        {"name": "bo", "label": "falsify top only", "acquisition": "failure-search",
         "acquisition_config": dict(PRESET, **extra), "confirm": "immediately", "optimizer": OPTIMIZER},
    ]
    if seeds is not None:
        c["seeds"] = seeds
    return c


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("campaigns", nargs="+")
    ap.add_argument("--config", default="{}")
    ap.add_argument("--seeds", type=int)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    for path in a.campaigns:
        with open(path) as f:
            c = pair(json.load(f), json.loads(a.config), a.seeds)
        with open(os.path.join(a.out, os.path.basename(path)), "w") as f:
            json.dump(c, f, indent=1)


if __name__ == "__main__":
    main()
