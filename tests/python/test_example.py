"""examples/python/falsify_cartpole.py runs the default campaign from
Python with a Python env and policy and prints mfal's summary; at the top
level its every evaluation is what the native cart-pole under the native
policy gives at the same point and seed."""

import glob
import os
import subprocess
import sys

import mfal
from support import SOURCE_DIR, ScratchTest, read_journal

EXAMPLE = os.path.join(SOURCE_DIR, "examples", "python", "falsify_cartpole.py")


class ExampleTest(ScratchTest):
    def test_quick_run_matches_the_native_system(self):
        out = self.path("results")
        p = subprocess.run([sys.executable, EXAMPLE, "--quick", "--out", out], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("campaign python-default: 1 run(s), levels: python-cartpole-noise (cost 1.000) "
                      "python-cartpole (cost 5.000)", p.stdout)
        self.assertIn("MF-BO scenario 1", p.stdout)
        self.assertTrue(os.path.isfile(os.path.join(out, "report.html")))
        native = mfal.System({"system": {"levels": ["cartpole"], "controller": "policy-cartpole",
                                         "specification": "spec-cartpole"}})
        (journal,) = glob.glob(os.path.join(out, "runs", "*", "seed-0", "journal.jsonl"))
        _, evaluations = read_journal(journal)
        top = [e for e in evaluations if e["level"] == 1]
        self.assertGreaterEqual(len(top), 3)
        self.assertEqual(len(evaluations), 6 + 3 + 3 + sum(e["phase"] == "confirm" for e in evaluations))
        for e in top:
            r = native.evaluate(e["x"], seed=e["seed"])
            self.assertLessEqual(abs(r["robustness"] - e["robustness"]), 1e-9)
            self.assertEqual(r["steps"], e["steps"])
