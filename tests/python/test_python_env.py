"""The python-env plugin: a numpy cart-pole behind the Gymnasium API matches
the native cart-pole plugin step for step (from the mfal binary, whose
plugin starts the interpreter, and inside this Python process, where the
plugin uses the running one), and a Python exception in step fails that
evaluation with the traceback while the interpreter, the instance and the
campaign carry on; an env that segfaults, exits or hangs costs its evaluation
only (exec'ed workers, ForkSafetyTest)."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time

import mfal
import numpy as np
from support import PLUGIN_DIR, SOURCE_DIR, ScratchTest, env_with_plugins, interrupted, mfal as mfal_cli, read_journal

HERE = os.path.dirname(os.path.abspath(__file__))
PARAMS = [
    {},
    {"x0": 0.3, "theta0": 0.12, "theta_dot0": -0.04, "masspole": 0.14, "length": 0.42, "force_mag": 7.5},
    {"x0": -1.7, "x_dot0": 0.05, "theta0": -0.2, "masspole": 0.05, "length": 0.6, "force_mag": 0.5},
]
NUMERIC = ("observations", "actions", "rewards", "signal_values")


def simulate(simulator, params, out):
    args = ["simulate", "--simulator", simulator, "--controller", "policy-cartpole", "--seed", "3", "--out", out]
    for k, v in params.items():
        args += ["--param", "%s=%r" % (k, v)]
    mfal_cli(*args)
    with open(out) as f:
        return json.load(f)


def flaky_manifest(folder):
    doc = {"id": "flaky", "kind": "simulator", "plugin": "python-env",
           "library": os.path.join(PLUGIN_DIR, "python-env", "libmfal_python-env.so"),
           "abi": {"major": 1, "minor": 0}, "description": "test env that raises in step", "fidelity": 0, "cost": 1,
           "fork_safe": False,
           "config": {"env": "flaky_env:FlakyEnv", "python_path": [os.path.join(HERE, "envs")],
                      "params": [{"name": "start", "lower": 0.0, "upper": 1.0, "set": "option"},
                                 {"name": "fail", "lower": 0.0, "upper": 1.0}],
                      "observations": ["position"], "action": {"discrete": 2},
                      "signals": ["position", "reward"], "max_steps": 6}}
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "flaky.plugin.json"), "w") as f:
        json.dump(doc, f)


class CartPoleBridgeTest(ScratchTest):
    def assert_same_trace(self, python, native):
        self.assertEqual(python["terminated_at"], native["terminated_at"])
        self.assertEqual(python["truncated"], native["truncated"])
        self.assertEqual(python["signals"], native["signals"])
        self.assertEqual(python["obs_names"], native["obs_names"])
        for key in NUMERIC:
            a, b = python[key], native[key]
            self.assertEqual(len(a), len(b), key)
            for i, (ra, rb) in enumerate(zip(a, b)):
                ra, rb = (ra if isinstance(ra, list) else [ra]), (rb if isinstance(rb, list) else [rb])
                for va, vb in zip(ra, rb):
                    self.assertLessEqual(abs(va - vb), 1e-9, "%s[%d]" % (key, i))

    def test_matches_the_native_cartpole_from_the_cli(self):
        lengths = set()
        for i, params in enumerate(PARAMS):
            with self.subTest(params=params):
                python = simulate("python-cartpole", params, self.path("py%d.json" % i))
                native = simulate("cartpole", params, self.path("native%d.json" % i))
                self.assert_same_trace(python, native)
                lengths.add(len(native["actions"]))
        self.assertGreater(len(lengths), 1)  # the settings lead to different episodes

    def test_matches_the_native_cartpole_inside_python(self):
        def campaign(level):
            return {"system": {"levels": [level], "controller": "policy-cartpole", "specification": "spec-cartpole"},
                    "method": {"name": "random"}, "initial": {"points": [3]}, "budget": {"iterations": 3}}

        native = mfal.Engine(campaign("cartpole"))
        python = mfal.Engine(campaign("python-cartpole"))
        count = 0
        while (request := native.ask()) is not None:
            same = python.ask()
            self.assertEqual(list(same.x), list(request.x))
            a, b = python.evaluate(same), native.evaluate(request)
            self.assertLessEqual(abs(a["robustness"] - b["robustness"]), 1e-9)
            self.assertEqual(a["steps"], b["steps"])
            for pa, pb in zip(a["predicates"], b["predicates"]):
                self.assertLessEqual(abs(pa - pb), 1e-9)
            count += 1
        self.assertEqual(count, 6)
        self.assertIsNone(python.ask())


class PythonExceptionTest(ScratchTest):
    def setUp(self):
        super().setUp()
        flaky_manifest(self.path("plugins"))
        os.environ["MFAL_PLUGIN_PATH"] = self.path("plugins")
        self.addCleanup(os.environ.pop, "MFAL_PLUGIN_PATH", None)

    def test_the_cli_reports_the_traceback(self):
        env = env_with_plugins(self.path("plugins"))
        args = ["simulate", "--simulator", "flaky", "--actions", self.write_json("a.json", [1] * 6)]
        ok = mfal_cli(*args, "--param", "start=0.2", env=env)
        self.assertEqual(len(json.loads(ok.stdout)["actions"]), 6)
        bad = mfal_cli(*args, "--param", "start=0.2", "--param", "fail=1", env=env, check=False)
        self.assertEqual(bad.returncode, 1)
        self.assertIn("Traceback (most recent call last)", bad.stderr)
        self.assertIn("flaky_env.FlakyError: the env broke at position 0.30", bad.stderr)
        self.assertIn("flaky_env.py", bad.stderr)

    def flaky_campaign(self):
        policy = {"policy": "flaky_env:push_right", "python_path": [os.path.join(HERE, "envs")]}
        return {"name": "flaky", "system": {"levels": ["flaky"],
                                            "controller": {"id": "python-policy", "config": policy},
                                            "specification": {"formula": "always (position <= 0.5)"}},
                "method": {"name": "random"}, "initial": {"points": [4]}, "budget": {"iterations": 8}, "seeds": [2]}

    def test_an_evaluation_fails_and_the_next_one_runs(self):
        system = mfal.System(self.flaky_campaign())
        fine = system.evaluate([0.2, 0.0], seed=1)
        self.assertIsNone(fine["failure"])
        self.assertEqual(fine["steps"], 6)
        self.assertAlmostEqual(fine["robustness"], 0.5 - 0.8, delta=1e-12)  # 0.2 + 6 pushes of 0.1
        for _ in range(2):
            failed = system.evaluate([0.2, 1.0], seed=1)
            self.assertEqual(failed["failure"]["reason"], "plugin-error")
            message = failed["failure"]["message"]
            self.assertIn("step: internal error: Python raised an exception", message)
            self.assertIn("Traceback (most recent call last)", message)
            self.assertIn("FlakyError: the env broke at position 0.30", message)
            # A failed evaluation has no trace to give (it is recorded only for one that did not fail).
            traced = system.evaluate([0.2, 1.0], seed=1, trace=True)
            self.assertEqual(traced["failure"]["reason"], "plugin-error")
            self.assertNotIn("trace", traced)
            again = system.evaluate([0.2, 0.0], seed=1)  # the instance and the interpreter carry on
            self.assertEqual(again, {**fine, "wall_time": again["wall_time"]})

    def test_mfal_run_goes_on_past_python_exceptions(self):
        campaign = self.write_json("flaky.json", self.flaky_campaign())
        p = mfal_cli("run", campaign, "--out", self.path("out"), "--quiet",
                     env=env_with_plugins(self.path("plugins")))
        self.assertIn("campaign flaky", p.stdout)
        _, evaluations = read_journal(self.path("out", "runs", "random", "seed-2", "journal.jsonl"))
        self.assertEqual(len(evaluations), 12)
        failed = [e for e in evaluations if e["status"] == "failed"]
        ok = [e for e in evaluations if e["status"] == "ok"]
        self.assertTrue(failed and ok)
        self.assertEqual(len(failed), sum(e["x"][1] > 0.5 for e in evaluations))  # exactly the fail > 0.5 points
        for e in failed:
            self.assertIn("FlakyError: the env broke at position", e["failure"]["message"])
            self.assertIn("Traceback", e["failure"]["message"])
        for e in ok:
            self.assertAlmostEqual(e["robustness"], 0.5 - (e["x"][0] + 0.6), delta=1e-12)


class ForkSafetyTest(ScratchTest):
    """The Python bridges never run in a forked worker: no evaluation worker
    is a fork (every one is an mfal-worker process started by posix_spawn,
    a fresh interpreter per worker); isolation "process" and timeouts work
    for them, and an env that segfaults, exits or hangs costs its evaluation
    only. Their manifests' "fork_safe": false no longer matters: one written
    without the key runs as well (the bridge's own check, which fails an
    evaluation in a process other than its interpreter's, never fires)."""

    def campaign(self, level, evaluation=None):
        doc = {"name": "fork", "system": {"levels": [level], "controller": "policy-cartpole",
                                          "specification": "spec-cartpole"},
               "method": {"name": "random"}, "initial": {"points": [2]}, "budget": {"iterations": 1}}
        if evaluation is not None:
            doc["evaluation"] = evaluation
        return self.write_json("%s.json" % level, doc)

    def unmarked_manifest(self):
        with open(os.path.join(SOURCE_DIR, "plugins", "simulators", "python-env", "python-cartpole.plugin.json")) as f:
            doc = json.load(f)
        del doc["fork_safe"]
        doc["id"] = "python-cartpole-unmarked"
        doc["library"] = os.path.join(PLUGIN_DIR, "python-env", "libmfal_python-env.so")
        doc["config_schema"] = os.path.join(PLUGIN_DIR, "python-env", doc["config_schema"])  # where the copy is not
        doc["config"]["python_path"] = [os.path.join(SOURCE_DIR, "plugins", "simulators", "python-env", "envs")]
        os.makedirs(self.path("plugins"), exist_ok=True)
        self.write_json(os.path.join("plugins", "unmarked.plugin.json"), doc)
        return env_with_plugins(self.path("plugins"))

    def evaluations(self, campaign, env=None):
        mfal_cli("run", campaign, "--out", self.path("out"), "--quiet", env=env)
        _, evaluations = read_journal(self.path("out", "runs", "random", "seed-0", "journal.jsonl"))
        shutil.rmtree(self.path("out"))
        return evaluations

    def test_marked_bridge_runs_in_spawned_workers(self):
        evaluations = self.evaluations(self.campaign("python-cartpole"))
        self.assertEqual(len(evaluations), 3)
        self.assertTrue(all(e["status"] == "ok" for e in evaluations))
        in_process = self.evaluations(self.campaign("python-cartpole", {"isolation": "in-process"}))
        strip = lambda es: [{k: v for k, v in e.items() if k not in ("wall_time", "crc")} for e in es]  # crc covers the time
        self.assertEqual(strip(evaluations), strip(in_process))
        for evaluation in ({"isolation": "process"}, {"timeout": 10}, {"isolation": "exec"}):
            p = mfal_cli("validate", self.campaign("python-cartpole", evaluation), check=False)
            self.assertEqual(p.returncode, 0, p.stderr)

    def fault_manifest(self):
        doc = {"id": "fault", "kind": "simulator", "plugin": "python-env",
               "library": os.path.join(PLUGIN_DIR, "python-env", "libmfal_python-env.so"),
               "abi": {"major": 1, "minor": 0}, "description": "test env that crashes, exits or hangs in step",
               "fidelity": 0, "cost": 1, "fork_safe": False,
               "config": {"env": "fault_env:FaultEnv", "python_path": [os.path.join(HERE, "envs")],
                          "params": [{"name": "start", "lower": 0.0, "upper": 0.2, "set": "option"},
                                     {"name": "mode", "lower": 0.0, "upper": 4.0}],
                          "observations": ["position"], "action": {"discrete": 2},
                          "signals": ["position", "reward"], "max_steps": 3}}
        os.makedirs(self.path("plugins"), exist_ok=True)
        self.write_json(os.path.join("plugins", "fault.plugin.json"), doc)
        return env_with_plugins(self.path("plugins"))

    def test_a_python_env_that_crashes_exits_or_hangs_costs_its_evaluation(self):
        env = self.fault_manifest()
        policy = {"policy": "flaky_env:push_right", "python_path": [os.path.join(HERE, "envs")]}
        doc = {"name": "fault", "system": {"levels": ["fault"],
                                           "controller": {"id": "python-policy", "config": policy},
                                           "specification": {"formula": "always (position <= 0.5)"}},
               "method": {"name": "random"}, "initial": {"points": [4]}, "budget": {"iterations": 12},
               "seeds": [1], "evaluation": {"timeout": 1}}
        mfal_cli("run", self.write_json("fault.json", doc), "--out", self.path("out"), "--quiet", env=env)
        _, evaluations = read_journal(self.path("out", "runs", "random", "seed-1", "journal.jsonl"))
        self.assertEqual(len(evaluations), 16)  # the run went on to the end
        expected = {0: None, 1: ("crash", "signal 11"), 2: ("crash", "exited with status 3"),
                    3: ("timeout", "evaluation timeout of 1")}
        seen = set()
        for e in evaluations:
            start, mode = e["x"][0], int(e["x"][1])  # the manifest's order
            seen.add(mode)
            if expected[mode] is None:
                self.assertEqual(e["status"], "ok", e)
                self.assertAlmostEqual(e["robustness"], 0.5 - (start + 0.3), delta=1e-12)  # 3 pushes of 0.1
            else:
                self.assertEqual(e["status"], "failed", e)
                self.assertEqual(e["failure"]["reason"], expected[mode][0])
                self.assertIn(expected[mode][1], e["failure"]["message"])
        self.assertEqual(seen, {0, 1, 2, 3})

    def test_unmarked_manifest_runs_in_spawned_workers_too(self):
        env = self.unmarked_manifest()
        spawned = self.evaluations(self.campaign("python-cartpole-unmarked"), env)
        self.assertEqual(len(spawned), 3)
        self.assertTrue(all(e["status"] == "ok" for e in spawned), spawned)  # a forked worker fails each one
        in_process = self.evaluations(self.campaign("python-cartpole-unmarked", {"isolation": "in-process"}), env)
        strip = lambda es: [{k: v for k, v in e.items() if k not in ("wall_time", "crc")} for e in es]  # crc covers the time
        self.assertEqual(strip(spawned), strip(in_process))


class CampaignPromisesTest(ScratchTest):
    """The Python API keeps the campaign's promises: its "plugins" folders,
    its evaluation.isolation and timeout (a crash or a hang is a failed
    result, not the end of this Python), traces as numpy arrays, and a run
    in which nothing succeeded raises."""

    def campaign(self, mode=None):
        """x = [start, mode], or [start] with mode fixed."""
        ForkSafetyTest.fault_manifest(self)  # into self.path("plugins"), named by the campaign only
        policy = {"policy": "flaky_env:push_right", "python_path": [os.path.join(HERE, "envs")]}
        doc = {"name": "fault", "plugins": [self.path("plugins")],
               "system": {"levels": ["fault"], "controller": {"id": "python-policy", "config": policy},
                          "specification": {"formula": "always (position <= 0.5)"}},
               "method": {"name": "random"}, "initial": {"points": [4]}, "budget": {"iterations": 1},
               "seeds": [1], "evaluation": {"timeout": 1}}
        if mode is not None:
            doc["space"] = {"fixed": {"mode": mode}}
        return doc

    def test_system_and_engine_evaluate_with_isolation_and_timeout(self):
        self.assertNotIn("MFAL_PLUGIN_PATH", os.environ)
        system = mfal.System(self.campaign())
        crashed = system.evaluate([0.1, 1.5], seed=1)
        self.assertEqual(crashed["failure"]["reason"], "crash")
        self.assertIn("signal 11", crashed["failure"]["message"])
        self.assertIn("in step of plugin 'fault'", crashed["failure"]["message"])
        hung = system.evaluate([0.1, 3.5], seed=1)
        self.assertEqual(hung["failure"]["reason"], "timeout")
        ok = system.evaluate([0.1, 0.5], seed=1, trace=True)
        self.assertIsNone(ok["failure"])
        trace = ok["trace"]
        self.assertIsInstance(trace["observations"], np.ndarray)
        self.assertEqual(trace["observations"].shape, (4, 1))  # the initial observation and 3 steps
        np.testing.assert_allclose(trace["observations"][:, 0], [0.1, 0.2, 0.3, 0.4], atol=1e-12)
        self.assertEqual(trace["signal_values"].shape, (4, 2))
        self.assertAlmostEqual(ok["robustness"], 0.5 - 0.4, delta=1e-12)

        engine = mfal.Engine(self.campaign(mode=1.5))  # every point segfaults
        result = engine.evaluate(engine.ask())
        self.assertEqual(result["failure"]["reason"], "crash")

    def test_run_raises_when_no_evaluation_of_a_level_succeeded(self):
        with self.assertRaisesRegex(mfal.RunError, r"every evaluation of level 0 \(fault\) failed \(5 of 5"):
            mfal.run(self.campaign(mode=1.5), out=self.path("out"))
        self.assertIn("failed evaluations:\n    level 0 (fault): 5 of 5 (crash 5); first: ",
                      mfal.summary_text(self.path("out")))
        summary = mfal.run(self.campaign(mode=0.5), out=self.path("fine"))
        self.assertEqual(summary["failures"][0]["failed"], 0)
        self.assertEqual(summary["failures"][0]["evaluations"], 5)


class InlineLevelTest(ScratchTest):
    """An inline level over a bridge manifest is another level of that
    simulator: its config is merged into the manifest's (a kwargs object
    keeps the manifest's other entries: validate and run warn, naming what
    stays), and it takes the manifest's fidelity unless it gives its own."""

    def campaign(self, levels):
        return self.write_json("c.json", {
            "system": {"levels": levels, "controller": "policy-cartpole", "specification": "spec-cartpole"},
            "method": {"name": "random"}, "initial": {"points": [2, 2]}, "budget": {"iterations": 1}, "seeds": [0]})

    def test_a_kwargs_override_that_keeps_manifest_entries_warns(self):
        file = self.campaign([{"simulator": "python-cartpole-noise", "config": {"kwargs": {"noise": {"x": 0.1}}}},
                              "python-cartpole"])
        warning = ("mfal: warning: %s: /system/levels/0/config/kwargs/noise: merged into /kwargs/noise of "
                   "'python-cartpole-noise' (%s) as an RFC 7386 merge patch, which keeps the manifest's 'x_dot': "
                   "write \"x_dot\": null here to drop it\n"
                   % (file, os.path.join(PLUGIN_DIR, "python-env", "python-cartpole-noise.plugin.json")))
        validated = mfal_cli("validate", file)
        self.assertIn(warning, validated.stderr)
        run = mfal_cli("run", file, "--out", self.path("out"))
        self.assertIn(warning, run.stderr)
        # Dropping the kept entry, or replacing nothing the manifest has, is silent.
        file = self.campaign([{"simulator": "python-cartpole-noise",
                               "config": {"kwargs": {"noise": {"x": 0.1, "x_dot": None}}}}, "python-cartpole"])
        self.assertEqual(mfal_cli("validate", file).stderr, "")

    def test_an_override_of_the_top_manifest_gives_its_own_fidelity(self):
        level = {"simulator": "python-cartpole", "config": {"kwargs": {"noise": {"x": 0.4}}}, "cost": 1}
        file = self.campaign([level, "python-cartpole"])
        refused = mfal_cli("validate", file, check=False)
        self.assertEqual(refused.returncode, 2, refused.stderr)
        self.assertIn("%s: /system/levels/1: levels must be listed lowest fidelity first, but level 1 "
                      "('python-cartpole') has fidelity 1 after level 0's 1; a level that overrides its manifest's "
                      "\"config\" still takes the manifest's fidelity: give the level its own \"fidelity\"" % file,
                      refused.stderr)
        level["fidelity"] = 0
        file = self.campaign([level, "python-cartpole"])
        self.assertEqual(mfal_cli("validate", file).stdout, file + ": valid\n")


class SpacesTest(ScratchTest):
    """An env whose Gymnasium spaces contradict its manifest is refused when
    it is created, naming the manifest, the space and the config's key;
    one whose spaces agree runs."""

    def campaign(self, kwargs, action):
        folder = self.path("plugins")
        os.makedirs(folder, exist_ok=True)
        manifest = {"id": "spaces", "kind": "simulator", "plugin": "python-env",
                    "library": os.path.join(PLUGIN_DIR, "python-env", "libmfal_python-env.so"),
                    "config_schema": os.path.join(PLUGIN_DIR, "python-env", "python-env.config.schema.json"),
                    "abi": {"major": 1, "minor": 0}, "description": "test env with spaces", "fidelity": 0,
                    "cost": 1, "fork_safe": False,
                    "config": {"env": "spaces_env:SpacesEnv", "python_path": [os.path.join(HERE, "envs")],
                               "kwargs": kwargs, "params": [{"name": "start", "lower": 0.0, "upper": 1.0,
                                                             "set": "option"}],
                               "observations": ["position"], "action": action,
                               "signals": ["position"], "max_steps": 5}}
        self.manifest = self.write_json(os.path.join("plugins", "spaces.plugin.json"), manifest)
        policy = {"policy": "flaky_env:push_right", "python_path": [os.path.join(HERE, "envs")]}
        return self.write_json("c.json", {
            "system": {"levels": ["spaces"], "controller": {"id": "python-policy", "config": policy},
                       "specification": {"formula": "always (position <= 5)"}},
            "method": {"name": "random"}, "initial": {"points": [2]}, "budget": {"iterations": 1}, "seeds": [0]})

    def refused(self, kwargs, action, mismatch):
        file = self.campaign(kwargs, action)
        p = mfal_cli("validate", file, check=False, env=env_with_plugins(self.path("plugins")))
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn("%s: /system/levels/0: plugin 'spaces' (%s): create: invalid argument: " % (file, self.manifest),
                      p.stderr)
        self.assertIn(mismatch, p.stderr)

    def test_spaces_that_contradict_the_manifest_are_refused(self):
        self.refused({"obs_size": 3}, {"discrete": 2},
                     "the env's observation_space Box(-10.0, 10.0, (3,)) holds 3 values, the config names 1 "
                     "(/observations)")
        self.refused({"actions": 3}, {"discrete": 2},
                     "the env's action_space Discrete(3) has 3 actions, the config 2 (/action/discrete)")
        self.refused({"action_size": 1}, {"discrete": 2},
                     "the env's action_space Box(-1.0, 1.0, (1,)) is continuous, the config's is discrete "
                     "(/action/discrete)")
        self.refused({"action_size": 2}, {"lower": [-1.0], "upper": [1.0]},
                     "the env's action_space Box(-1.0, 1.0, (2,)) holds 2 values, the config's bounds 1 "
                     "(/action/lower, /action/upper)")
        self.refused({"action_size": 1}, {"lower": [-2.0], "upper": [1.0]},
                     "config: /action: [-2.000000, 1.000000] for action 0 leaves the env's action_space "
                     "Box(-1.0, 1.0, (1,)) ([-1.000000, 1.000000]): a controller would send actions it refuses")

    def test_spaces_that_agree_run(self):
        for kwargs, action in (({}, {"discrete": 2}), ({"action_size": 1}, {"lower": [-0.5], "upper": [1.0]})):
            with self.subTest(action=action):
                file = self.campaign(kwargs, action)
                env = env_with_plugins(self.path("plugins"))
                self.assertEqual(mfal_cli("validate", file, env=env).stdout, file + ": valid\n")
                mfal_cli("run", file, "--out", self.path("out-%d" % len(action)), "--quiet", env=env)


class InterruptTest(ScratchTest):
    """Ctrl-C stops mfal.run within a second while a slow Python env is in
    the middle of an evaluation (in its worker process): KeyboardInterrupt
    says how to go on, the journal holds whole lines, and resume=True ends
    with the journal and summary of a run never stopped."""

    SCRIPT = ("import json, sys\nimport mfal\ntry:\n    mfal.run(json.loads(sys.argv[1]), out=sys.argv[2])\n"
              "except KeyboardInterrupt as e:\n    print(e)\n    sys.exit(130)\n")

    def campaign(self, max_steps=3):
        folder = self.path("plugins")
        os.makedirs(folder, exist_ok=True)
        manifest = {"id": "slow", "kind": "simulator", "plugin": "python-env",
                    "library": os.path.join(PLUGIN_DIR, "python-env", "libmfal_python-env.so"),
                    "config_schema": os.path.join(PLUGIN_DIR, "python-env", "python-env.config.schema.json"),
                    "abi": {"major": 1, "minor": 0}, "description": "test env: 0.1 s per step", "fidelity": 0,
                    "cost": 1, "fork_safe": False,
                    "config": {"env": "slow_env:SlowEnv", "python_path": [os.path.join(HERE, "envs")],
                               "params": [{"name": "start", "lower": 0.0, "upper": 1.0, "set": "option"}],
                               "observations": ["position"], "action": {"discrete": 2},
                               "signals": ["position"], "max_steps": max_steps}}
        self.write_json(os.path.join("plugins", "slow.plugin.json"), manifest)
        policy = {"policy": "flaky_env:push_right", "python_path": [os.path.join(HERE, "envs")]}
        return {"name": "slow", "plugins": [folder],
                "system": {"levels": ["slow"], "controller": {"id": "python-policy", "config": policy},
                           "specification": {"formula": "always (position <= 1)"}},
                "method": {"name": "random"}, "initial": {"points": [3]}, "budget": {"iterations": 5},
                "seeds": [0]}

    @staticmethod
    def evaluations(out):
        lines = read_journal(os.path.join(out, "runs", "random", "seed-0", "journal.jsonl"))[1]
        for line in lines:
            for key in ("wall_time", "fit_time", "acq_time", "crc"):  # the line's checksum covers the times
                line.pop(key, None)
        return [line for line in lines if line["type"] == "evaluation"]

    @staticmethod
    def runs_without_times(summary):
        return [{k: v for k, v in run.items() if k != "time"} for run in summary["runs"]]

    def test_ctrl_c_stops_the_run_within_a_second_and_resume_completes_it(self):
        doc = self.campaign()
        whole = mfal.run(doc, out=self.path("whole"))
        reference = self.evaluations(self.path("whole"))
        self.assertEqual(len(reference), 8)

        out = self.path("stopped")
        journal = os.path.join(out, "runs", "random", "seed-0", "journal.jsonl")
        p = subprocess.Popen([sys.executable, "-c", self.SCRIPT, json.dumps(doc), out],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            deadline = time.monotonic() + 60
            while time.monotonic() < deadline and p.poll() is None:
                if os.path.exists(journal) and len(self.evaluations(out)) >= 2:
                    break
                time.sleep(0.01)
            self.assertGreaterEqual(len(self.evaluations(out)), 2)
            time.sleep(0.1)  # the third evaluation is in its 0.3 s
            sent = time.monotonic()
            p.send_signal(signal.SIGINT)
            stdout, stderr = p.communicate(timeout=30)
            elapsed = time.monotonic() - sent
        finally:
            if p.poll() is None:
                p.kill()
                p.communicate()
        self.assertLess(elapsed, 1.0)
        self.assertEqual(p.returncode, 130, stderr)
        self.assertIn("mfal.run stopped: the journals in %s hold every evaluation that finished; "
                      "mfal.run(..., resume=True) continues the runs" % out, stdout)
        self.assertFalse(os.path.exists(os.path.join(out, "summary.json")))
        partial = self.evaluations(out)  # every line whole: each one parses
        self.assertLess(len(partial), len(reference))
        self.assertEqual(partial, reference[:len(partial)])

        resumed = mfal.run(doc, out=out, resume=True)
        self.assertEqual(self.evaluations(out), reference)
        self.assertEqual(self.runs_without_times(resumed), self.runs_without_times(whole))

    def test_ctrl_c_stops_an_evaluation_from_python_and_it_runs_again(self):
        doc = self.campaign(max_steps=30)  # 3 s an episode
        engine = mfal.Engine(doc)
        request = engine.ask()
        error, latency, _ = interrupted(lambda: engine.evaluate(request), after=1.0)  # in a worker process
        self.assertLess(latency, 1.0)
        self.assertIn("mfal.Engine.evaluate stopped: the request is not told", str(error))
        self.assertEqual(engine.evaluations, [])
        result = engine.evaluate(request)  # in a new worker: the whole episode
        self.assertIsNone(result["failure"])
        self.assertEqual(result["steps"], 30)
        self.assertEqual(len(engine.evaluations), 1)

        doc["evaluation"] = {"isolation": "in-process"}
        system = mfal.System(doc)
        error, latency, _ = interrupted(lambda: system.evaluate(request.x, seed=request.seed), after=1.0)
        self.assertLess(latency, 1.0)
        self.assertIn("mfal.System.evaluate stopped", str(error))
