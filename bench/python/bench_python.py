"""What the Python bridge costs (run by hand; not a test):

1. per step of a cart-pole episode under the shipped policy:
   native env + native policy; the Python env (python-env) + native policy;
   the Python env + the Python policy (python-env + python-policy); and the
   same Python env and policy in a pure-Python loop;
2. per iteration of ask/tell from Python against `mfal run` on the same
   campaign (the Forrester test campaign, BO with EI).

    PYTHONPATH=build/python python3 bench/python/bench_python.py [--repeats 5]

Prints median times with the ratios to the native / CLI baselines.
"""

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import mfal

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "plugins", "simulators", "python-env", "envs"))
sys.path.insert(0, os.path.join(ROOT, "examples", "python"))
import numpy_cartpole  # noqa: E402
import numpy_policy  # noqa: E402

# Long episodes (near the centre the policy balances the pole for all 400 steps).
POINTS = [[0.0, 0.0, 0.01 * k, 0.0, 0.1, 0.5, 10.0] for k in range(-2, 3)]


def policy_file():
    shipped = next(p for p in mfal.plugins() if p["id"] == "policy-cartpole")
    return os.path.join(os.path.dirname(shipped["manifest"]), shipped["config"]["policy"])


def system(level, controller):
    return mfal.System({"system": {"levels": [level], "controller": controller, "specification": "spec-cartpole"}})


def per_step(fn, repeats):
    """Median seconds per step of fn() -> steps."""
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        steps = fn()
        times.append((time.perf_counter() - t) / steps)
    return statistics.median(times)


def episodes(sys_):
    return lambda: sum(sys_.evaluate(x, seed=0)["steps"] for x in POINTS)


def pure_python(policy):
    def run():
        steps = 0
        for x in POINTS:
            env = numpy_cartpole.CartPoleEnv()
            env.masspole, env.length, env.force_mag = x[4], x[5], x[6]
            obs, _ = env.reset(seed=0, options=dict(zip(("x0", "x_dot0", "theta0", "theta_dot0"), x[:4])))
            for _ in range(400):
                obs, _, terminated, truncated, _ = env.step(policy(obs))
                steps += 1
                if terminated or truncated:
                    break
        return steps
    return run


def bench_steps(repeats):
    path = policy_file()
    py_policy = {"id": "python-policy", "config": {"policy": "numpy_policy:NumpyPolicy", "create": True,
                                                   "kwargs": {"path": path},
                                                   "python_path": [os.path.join(ROOT, "examples", "python")]}}
    rows = [("native env + native policy", per_step(episodes(system("cartpole", "policy-cartpole")), repeats)),
            ("python-env + native policy", per_step(episodes(system("python-cartpole", "policy-cartpole")), repeats)),
            ("python-env + python-policy", per_step(episodes(system("python-cartpole", py_policy)), repeats)),
            ("pure-Python loop (same env, policy)", per_step(pure_python(numpy_policy.NumpyPolicy(path)), repeats))]
    base = rows[0][1]
    print("per step of a cart-pole episode (median of %d):" % repeats)
    for name, t in rows:
        print("  %-38s %8.2f us   x%.1f native" % (name, t * 1e6, t / base))
    print("  bridge overhead per step (python-env + native policy - native): %.2f us" % ((rows[1][1] - base) * 1e6))
    print("  mfal over both bridges / pure-Python loop: x%.2f" % (rows[2][1] / rows[3][1]))


def forrester(x, level):
    high = (6.0 * x - 2.0) ** 2 * math.sin(12.0 * x - 4.0)
    return 0.5 * high + 10.0 * (x - 0.5) + 5.0 if level == 0 else high


def bench_ask_tell(repeats):
    with open(os.path.join(ROOT, "campaigns", "test", "forrester.json")) as f:
        doc = json.load(f)
    doc["methods"] = [{"name": "bo", "acquisition": "ei"}]
    doc["seeds"] = [0]
    doc["budget"] = {"iterations": 15}
    binary = os.environ.get("MFAL_BINARY", os.path.join(ROOT, "build", "bin", "mfal"))
    py, cli = [], []
    for r in range(repeats):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "c.json")
            with open(path, "w") as f:
                json.dump(doc, f)
            t = time.perf_counter()
            subprocess.run([binary, "run", path, "--out", os.path.join(d, "cli"), "--quiet"], check=True,
                           capture_output=True)
            cli.append(time.perf_counter() - t)
            t = time.perf_counter()
            engine = mfal.Engine(doc, out=os.path.join(d, "py"))
            n = 0
            while (request := engine.ask()) is not None:
                engine.tell(request, forrester(float(request.x[0]), request.level))
                n += 1
            engine.close()
            py.append(time.perf_counter() - t)
    a, b = statistics.median(py), statistics.median(cli)
    print("ask/tell, Forrester BO/EI, %d evaluations (median of %d):" % (n, repeats))
    print("  mfal run (CLI, process start + results + report) %8.1f ms   %6.2f ms per evaluation" % (b * 1e3, b * 1e3 / n))
    print("  Python ask/tell with journal                     %8.1f ms   %6.2f ms per evaluation   x%.2f CLI"
          % (a * 1e3, a * 1e3 / n, a / b))


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    bench_steps(args.repeats)
    bench_ask_tell(args.repeats)
