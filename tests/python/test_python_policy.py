"""The python-policy plugin: a torch policy called from Python through an
SB3-style predict and its copy converted by tools/convert_policy.py for the
native mlp plugin choose the same action at every step."""

import json
import os
import subprocess
import sys

import torch

import mfal
from support import CONVERTER, ScratchTest, mfal as mfal_cli

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "envs"))
import torch_policy  # noqa: E402

# Searched points of the cart-pole: x0, x_dot0, theta0, theta_dot0, masspole, length, force_mag.
POINTS = [[0.0, 0.0, 0.0, 0.0, 0.1, 0.5, 10.0], [0.5, 0.01, 0.1, 0.03, 0.12, 0.45, 9.0],
          [-1.2, -0.02, -0.15, 0.0, 0.08, 0.55, 4.0]]


def system(controller, config):
    return mfal.System({"system": {"levels": ["cartpole"], "controller": {"id": controller, "config": config},
                                   "specification": "spec-cartpole"}})


class PythonPolicyTest(ScratchTest):
    def setUp(self):
        super().setUp()
        self.weights = self.path("actor.pt")
        torch.save(torch_policy.make_actor(2).state_dict(), self.weights)
        self.policy = self.path("actor.policy.json")
        subprocess.run([sys.executable, CONVERTER, self.weights, "--layers", "net", "--activation", "tanh",
                        "--head", "discrete", "--out", self.policy], check=True)

    def simulate(self, controller, config, params, name):
        args = ["simulate", "--simulator", "cartpole", "--controller", controller, "--controller-config",
                json.dumps(config), "--seed", "0", "--out", self.path(name)]
        for k, v in params.items():
            args += ["--param", "%s=%r" % (k, v)]
        mfal_cli(*args)
        with open(self.path(name)) as f:
            return json.load(f)

    def test_the_python_policy_and_its_converted_copy_act_the_same(self):
        python_config = {"policy": "torch_policy:TorchPolicy", "create": True, "kwargs": {"state_dict": self.weights},
                         "method": "predict", "call_kwargs": {"deterministic": True},
                         "python_path": [os.path.join(HERE, "envs")]}
        # In this process (torch is imported once): the plugin runs in the interpreter that runs the test.
        python, native = system("python-policy", python_config), system("policy-cartpole", {"policy": self.policy})
        seen, lengths = set(), set()
        for x in POINTS:
            with self.subTest(x=x):
                a = python.evaluate(x, seed=0, trace=True)
                b = native.evaluate(x, seed=0, trace=True)
                self.assertEqual(a["trace"]["actions"].tolist(), b["trace"]["actions"].tolist())
                self.assertEqual(a["trace"]["observations"].tolist(), b["trace"]["observations"].tolist())
                self.assertEqual(a["robustness"], b["robustness"])
                seen.update(row[0] for row in a["trace"]["actions"])
                lengths.add(a["steps"])
        self.assertEqual(seen, {0.0, 1.0})  # both actions were taken
        self.assertGreater(len(lengths), 1)

    def test_a_plain_callable_and_a_bad_return(self):
        ok = self.simulate("python-policy", {"policy": "flaky_env:push_right",
                                             "python_path": [os.path.join(HERE, "envs")]}, {}, "right.json")
        self.assertTrue(all((a[0] if isinstance(a, list) else a) == 1.0 for a in ok["actions"]))
        bad = mfal_cli("simulate", "--simulator", "cartpole", "--controller", "python-policy", "--controller-config",
                       json.dumps({"policy": "math:sqrt"}), check=False)
        self.assertEqual(bad.returncode, 1)
        self.assertIn("act: internal error: Python raised an exception", bad.stderr)
        self.assertIn("TypeError", bad.stderr)
        missing = mfal_cli("simulate", "--simulator", "cartpole", "--controller", "python-policy",
                           "--controller-config", json.dumps({"policy": "no_such_module:f"}), check=False)
        self.assertNotEqual(missing.returncode, 0)
        self.assertIn("ModuleNotFoundError: No module named 'no_such_module'", missing.stderr)
        typo = mfal_cli("simulate", "--simulator", "cartpole", "--controller", "python-policy",
                        "--controller-config", json.dumps({"policy": "flaky_env:push_right", "methd": "predict"}),
                        check=False)
        self.assertEqual(typo.returncode, 2, typo.stderr)
        self.assertIn("python-policy.plugin.json): config /methd: unknown property; did you mean 'method'?", typo.stderr)
