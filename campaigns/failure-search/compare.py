#!/usr/bin/env python3
"""Falsification figures of a `mfal run campaigns/failure-search` results folder.

Per experiment and method, over seeds (mean and 95 % confidence interval,
Student t): distinct confirmed counterexamples (counterexamples.json's
distinct_top_level), total cost (every evaluation, confirmations included),
confirmed per unit of total cost, cost to the first confirmed counterexample
(journal order, design included; runs that never find one are counted as
censored and left out of the mean: "found in k/n"), and, for the analytic
benchmarks, the failure regions with a confirmed counterexample (region
rule written out here, independently of the simulator plugin).

usage: compare.py RESULTS_DIR
"""
import csv, json, math, os, sys
from collections import defaultdict

T975 = {2: 12.706, 3: 4.303, 4: 3.182, 5: 2.776, 6: 2.571, 7: 2.447, 8: 2.365, 9: 2.306, 10: 2.262,
        11: 2.228, 12: 2.201, 13: 2.179, 14: 2.160, 15: 2.145, 16: 2.131, 20: 2.093, 30: 2.045}


def four_branch_region(x1, x2):
    s = math.sqrt(2.0)
    g = [3 + (x1 - x2) ** 2 / 10 - (x1 + x2) / s, 3 + (x1 - x2) ** 2 / 10 + (x1 + x2) / s,
         (x1 - x2) + 7 / s, (x2 - x1) + 7 / s]
    return g.index(min(g))


def multimodal_region(x1, x2):
    return 0 if x1 < -3 * math.pi / 5 else (1 if x1 < math.pi / 5 else 2)


REGIONS = {"four-branch": four_branch_region, "multimodal": multimodal_region}  # by experiment


def ci(values):
    n = len(values)
    if n == 0:
        return float("nan"), float("nan")
    mean = sum(values) / n
    if n < 2:
        return mean, float("nan")
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    t = T975.get(n, 1.96 if n > 30 else T975[min(k for k in T975 if k >= n)])
    return mean, t * sd / math.sqrt(n)


def campaign_rows(folder):
    with open(os.path.join(folder, "evaluations.csv")) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(folder, "counterexamples.json")) as f:
        cx = json.load(f)["counterexamples"]
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    return rows, cx, summary


def main(results):
    table = defaultdict(dict)
    for name in sorted(os.listdir(results)):
        folder = os.path.join(results, name)
        if not os.path.isfile(os.path.join(folder, "evaluations.csv")):
            continue
        rows, cx, summary = campaign_rows(folder)
        experiment = summary["experiment"]
        region_of = REGIONS.get(experiment)
        runs = defaultdict(list)
        for r in rows:
            runs[(r["label"], int(r["seed"]))].append(r)
        header = list(rows[0].keys())
        params = header[header.index("simulator") + 1:header.index("robustness")]
        per = defaultdict(lambda: defaultdict(list))
        for (label, seed), evs in sorted(runs.items()):
            evs.sort(key=lambda r: int(r["index"]))
            total = sum(float(r["cost"]) for r in evs)
            distinct = [c for c in cx if c["label"] == label and c["seed"] == seed and c["distinct_top_level"]]
            spent, first = 0.0, None
            for r in evs:
                spent += float(r["cost"])
                if int(r["level"]) == max(int(e["level"]) for e in evs) and float(r["robustness"]) < 0:
                    first = spent
                    break
            m = per[label]
            m["confirmed"].append(len(distinct))
            m["total cost"].append(total)
            m["confirmed / cost"].append(len(distinct) / total)
            m["first"].append(first)
            if region_of:
                found = {region_of(*[c["params"][p] for p in params]) for c in distinct}
                m["regions"].append(len(found))
        for label, m in per.items():
            table[experiment][label] = m
    for experiment, methods in table.items():
        print(f"{experiment}")
        print(f"  {'method':<20}{'confirmed':>16}{'total cost':>18}{'confirmed/cost':>20}{'cost to first':>22}"
              f"{'found in':>10}{'regions':>14}")
        for label, m in methods.items():
            found = [v for v in m["first"] if v is not None]
            cells = [ci(m["confirmed"]), ci(m["total cost"]), ci(m["confirmed / cost"]), ci(found)]
            fmt = ["{:.1f} ± {:.1f}", "{:.1f} ± {:.1f}", "{:.4f} ± {:.4f}", "{:.1f} ± {:.1f}"]
            text = [f.format(*c) for f, c in zip(fmt, cells)]
            reg = "{:.2f} ± {:.2f}".format(*ci(m["regions"])) if m.get("regions") else "-"
            found_in = f"{len(found)}/{len(m['first'])}"
            print(f"  {label:<20}{text[0]:>16}{text[1]:>18}{text[2]:>20}{text[3]:>22}"
                  f"{found_in:>10}{reg:>14}")
    print("mean ± 95 % CI over seeds (Student t); total cost includes confirmation runs; cost to first: over the runs"
          " that found one (found in k/n)")


if __name__ == "__main__":
    main(sys.argv[1])
