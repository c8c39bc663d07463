#!/usr/bin/env python3
# Engine time per proposal for docs/scale-out.md: CPU seconds of whole runs
# (no simulator delay, so evaluations cost microseconds) at two budgets,
# differenced; CPU time, so a loaded machine does not inflate it.
#   tools/measure_engine_time.py BUILD_DIR/bin/mfal
import json, os, resource, subprocess, sys, tempfile
mfal = sys.argv[1]
def run(method, acq, iters, q):
    d = tempfile.mkdtemp(prefix='wt16tp')
    doc = {"name": "tp", "system": {"levels": ["forrester-low", "forrester-high"], "specification": {"formula": "always (y >= 0)"}},
           "method": {"name": method, "acquisition": acq, "batch": q}, "initial": {"points": [4, 2] if method == "mfbo" else [2, 2]},
           "budget": {"iterations": iters}, "seeds": [1], "confirm": "never"}
    open(d + '/c.json', 'w').write(json.dumps(doc))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([mfal, 'run', d + '/c.json', '--out', d + '/o', '-q'], check=True, stdout=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    walls = []
    for line in open(f'{d}/o/runs/{"mf-bo" if method == "mfbo" else "bo"}/seed-1/journal.jsonl'):
        j = json.loads(line)
        if j.get('type') == 'evaluation' and j['phase'] == 'search': walls.append(j['fit_time'] + j['acq_time'])
    return cpu, walls
for method, acq, budgets, qs in [("bo", "ei", (20, 120), (1, 32)), ("mfbo", "entropy-search", (5, 30), (1, 8))]:
    for q in qs:
        c1, _ = run(method, acq, budgets[0], q)
        c2, w = run(method, acq, budgets[1], q)
        per = (c2 - c1) / (budgets[1] - budgets[0])
        print(f"{method}/{acq} q={q}: CPU {per*1000:.1f} ms per proposal between iterations {budgets[0]} and {budgets[1]}; wall fit+acq at the last 5: {sum(w[-5:])/5*1000:.1f} ms; load {os.getloadavg()[0]:.1f}", flush=True)
