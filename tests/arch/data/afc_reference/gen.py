# Runs the patched zlscheck AFC model on the cases and writes the reference JSON.
import json, subprocess, sys
H = sys.argv[1]
cases = [
    {"engine": 1000.0, "throttle": [20, 50, 5, 45, 30, 10, 55, 20, 5, 40]},
    {"engine": 900.0, "throttle": [0, 60, 0, 60, 0, 60, 0, 60, 0, 60]},
    {"engine": 1100.0, "throttle": [80, 62, 75, 61.2, 81.2, 70, 65, 80, 62, 78]},
    {"engine": 1050.0, "throttle": [61.1, 0, 8, 41, 39, 9, 61, 30, 0, 50]},
]
stride = 5

def robustness(values, mu):
    """AFC27 and AFC29/33 evaluated directly on the 0.01 s samples (the pedal held over each)."""
    n = len(mu)
    u = [values[min(len(values) - 1, int((k * 0.01 + 1e-9) // 5))] for k in range(n)]
    win = lambda k, a, b: range(k + a, min(n - 1, k + b) + 1)
    r29 = min(0.007 - abs(mu[k]) for k in range(1100, 5001))
    r27 = float("inf")
    for k in range(1100, 5001):
        rise = min(8.8 - u[k], max(u[j] - 40 for j in win(k, 0, 5)))
        fall = min(u[k] - 40, max(8.8 - u[j] for j in win(k, 0, 5)))
        after = min(0.008 - abs(mu[j]) for j in win(k, 100, 500))
        r27 = min(r27, max(-max(rise, fall), after))
    return {"spec-arch-afc27": r27, "spec-arch-afc29": r29, "spec-arch-afc33": r29}
for c in cases:
    out = subprocess.run(["./driver", H, str(c["engine"]), "5"] + [str(v) for v in c["throttle"]],
                         capture_output=True, text=True, check=True).stdout.split("\n")
    rows = [list(map(float, l.split())) for l in out if l.strip()]
    assert len(rows) == 5501, len(rows)
    c["robustness"] = robustness(c["throttle"], [r[3] for r in rows])
    c["rows"] = [[float("%.10g" % v) for v in r[1:]] for i, r in enumerate(rows) if i % stride == 0]
doc = {
    "about": "AFC reference trajectories: zlscheck's Zelus model of AbstractFuelControl_M1 (github.com/ismailbennani/zlscheck, "
             "commit 60c17b53145d843b7987f35ef9eb0e44b79b9b1a, examples/arch20/models/afc, the OCaml the Zelus compiler generated), "
             "with the four corrections of patch.py, built with OCaml 4.13 and run by driver.ml (forward Euler at the step below) "
             "under a pedal constant over 5 s segments (held over each 0.01 s sample) and a constant engine speed; make_reference.sh "
             "repeats it. Rows every 0.05 s from 0 to 55 s: A/F, A/F reference, mu, controller mode.",
    "euler_step": float(H),
    "time_step": 0.01 * stride,
    "signals": ["AF", "AFref", "mu", "mode"],
    "cases": cases,
}
json.dump(doc, open("afc_reference.json", "w"), separators=(",", ":"))
