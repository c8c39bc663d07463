"""Ask/tell from Python: the same evaluations as `mfal run`, the same
journals (either one resumes the other's run), and a plain box with no
simulator plugins."""

import json
import math
import os
import time
import unittest

import numpy as np

import mfal
from support import SOURCE_DIR, ScratchTest, interrupted, mfal as mfal_cli, read_journal


def forrester(x, level):
    """Forrester et al. (2008) and its cheap level (emukit's forrester_low), written here independently."""
    high = (6.0 * x - 2.0) ** 2 * math.sin(12.0 * x - 4.0)
    return 0.5 * high + 10.0 * (x - 0.5) + 5.0 if level == 0 else high


def campaign_doc(method="mfbo", acquisition="entropy-search"):
    with open(os.path.join(SOURCE_DIR, "campaigns", "test", "forrester.json")) as f:
        doc = json.load(f)
    doc["methods"] = [{"name": method, "acquisition": acquisition}]
    doc["seeds"] = [5]
    doc["budget"] = {"iterations": 4}
    return doc


def drive(engine, stop_after=None):
    """Evaluates the Forrester function for every request; returns how many were told."""
    told = 0
    while stop_after is None or told < stop_after:
        request = engine.ask()
        if request is None:
            break
        engine.tell(request, forrester(float(request.x[0]), request.level))
        told += 1
    return told


KEYS = ("index", "phase", "iteration", "level", "x", "seed", "cost", "confirms")


def decisions(evaluations):
    """What the engine decided and what it was told, without timings and steps."""
    return [{k: e.get(k) for k in KEYS} for e in evaluations]


class AskTellTest(ScratchTest):
    def cli_run(self, doc, name="cli"):
        campaign = self.write_json(name + ".json", doc)
        mfal_cli("run", campaign, "--out", self.path(name), "--quiet")
        return read_journal(mfal.Engine(campaign, out=self.path(name), resume=True).journal)

    def assert_same_run(self, got, expected):
        self.assertEqual(decisions(got), decisions(expected))
        for g, e in zip(got, expected):
            self.assertAlmostEqual(g["robustness"], e["robustness"], delta=1e-12 * max(1.0, abs(e["robustness"])))

    def test_mfbo_asks_what_mfal_run_evaluates(self):
        doc = campaign_doc()
        _, expected = self.cli_run(doc)
        engine = mfal.Engine(doc, out=self.path("py"))
        drive(engine)
        self.assert_same_run(engine.evaluations, expected)
        phases = {e["phase"] for e in expected}
        self.assertEqual(phases, {"initial", "search", "confirm"} & phases)
        self.assertIn("search", phases)
        self.assertEqual({e["level"] for e in expected}, {0, 1})
        # The journal Python wrote is the CLI's, line for line (timings aside).
        header, written = read_journal(engine.journal)
        cli_header, _ = read_journal(self.path("cli", "runs", "mf-bo", "seed-5", "journal.jsonl"))
        self.assertEqual(header, cli_header)
        self.assert_same_run(written, expected)

    def test_bo_with_ei_too(self):
        doc = campaign_doc("bo", "ei")
        _, expected = self.cli_run(doc)
        engine = mfal.Engine(doc)
        drive(engine)
        self.assert_same_run(engine.evaluations, expected)
        self.assertEqual({e["level"] for e in expected}, {1})

    def test_a_request_carries_numpy_x_level_seed_phase(self):
        engine = mfal.Engine(campaign_doc())
        request = engine.ask()
        self.assertIsInstance(request.x, np.ndarray)
        self.assertEqual(request.x.shape, (1,))
        self.assertEqual((request.phase, request.level, request.iteration), ("initial", 0, 0))
        again = engine.ask()  # asking again before tell: the same request
        self.assertEqual((again.seed, float(again.x[0])), (request.seed, float(request.x[0])))

    def test_python_resumes_a_python_journal(self):
        doc = campaign_doc()
        _, expected = self.cli_run(doc)
        first = mfal.Engine(doc, out=self.path("py"))
        self.assertEqual(drive(first, stop_after=7), 7)  # past the initial design, into the search
        first.close()
        with self.assertRaisesRegex(mfal.InputError, "a journal exists already"):
            mfal.Engine(doc, out=self.path("py"))
        second = mfal.Engine(doc, out=self.path("py"), resume=True)
        self.assertEqual(len(second.evaluations), 7)
        drive(second)
        self.assert_same_run(second.evaluations, expected)
        self.assert_same_run(read_journal(second.journal)[1], expected)

    def test_the_cli_resumes_a_python_journal(self):
        doc = campaign_doc()
        _, expected = self.cli_run(doc)
        campaign = self.write_json("campaign.json", doc)
        engine = mfal.Engine(campaign, out=self.path("mixed"))
        drive(engine, stop_after=8)
        engine.close()
        mfal_cli("run", campaign, "--out", self.path("mixed"), "--resume", "--quiet")
        _, resumed = read_journal(engine.journal)
        self.assert_same_run(resumed, expected)

    def test_a_measured_cost_is_measured_at_the_start_and_recorded(self):
        doc = campaign_doc()
        doc["system"]["levels"][0] = {"simulator": "forrester-low", "cost": "measured"}
        engine = mfal.Engine(doc, out=self.path("measured"))
        self.assertNotEqual(engine.costs[0], 1.0)  # the manifest declares 1
        self.assertEqual(engine.costs[1], 5.0)     # the top level keeps its declared cost: the unit
        drive(engine, stop_after=3)
        engine.close()
        header, evaluations = read_journal(engine.journal)
        self.assertEqual(header["measured_costs"], [engine.costs[0], None])
        told = [e for e in evaluations if e.get("type") == "evaluation"]
        self.assertEqual(len(told), 3)
        for e in told:
            self.assertEqual(e["cost"], engine.costs[e["level"]])

    def test_another_campaigns_journal_is_refused(self):
        doc = campaign_doc()
        drive(mfal.Engine(doc, out=self.path("py")), stop_after=2)
        doc["model"]["refit_every"] = 3
        with self.assertRaisesRegex(mfal.InputError, "belongs to another campaign"):
            mfal.Engine(doc, out=self.path("py"), resume=True)

    def test_evaluate_runs_the_campaigns_own_system(self):
        doc = campaign_doc()
        _, expected = self.cli_run(doc)
        engine = mfal.Engine(doc)
        while (request := engine.ask()) is not None:
            result = engine.evaluate(request)
            self.assertAlmostEqual(result["robustness"], forrester(float(request.x[0]), request.level), delta=1e-12)
        self.assert_same_run(engine.evaluations, expected)


class BoxEngineTest(ScratchTest):
    def test_a_plain_box_decides_as_the_campaign_does(self):
        doc = campaign_doc()
        options = {k: v for k, v in doc.items() if k != "system"}
        campaign_engine = mfal.Engine(doc)
        drive(campaign_engine)
        box = mfal.Engine.box([0.0], [1.0], costs=[1.0, 5.0], options=options)
        drive(box)
        self.assertEqual(decisions(box.evaluations), decisions(campaign_engine.evaluations))
        self.assertEqual(list(box.costs), [1.0, 5.0])

    def test_box_journal_resumes(self):
        options = {"method": {"name": "mfbo"}, "initial": {"points": [4, 2]}, "budget": {"iterations": 3},
                   "seeds": [1]}
        straight = mfal.Engine.box([0.0], [1.0], [1, 5], options)
        drive(straight)
        first = mfal.Engine.box([0.0], [1.0], [1, 5], options, out=self.path("box"))
        drive(first, stop_after=6)
        first.close()
        second = mfal.Engine.box([0.0], [1.0], [1, 5], options, out=self.path("box"), resume=True)
        drive(second)
        self.assertEqual(decisions(second.evaluations), decisions(straight.evaluations))

    def test_a_failed_evaluation_is_recorded_and_the_run_goes_on(self):
        options = {"method": {"name": "bo", "acquisition": "ei"}, "initial": {"points": [3]},
                   "budget": {"iterations": 3}, "seeds": [0]}
        engine = mfal.Engine.box([0.0], [1.0], [2.0], options, out=self.path("f"))
        statuses = []
        while (request := engine.ask()) is not None:
            if len(statuses) == 1:
                engine.tell_failure(request, "my simulator diverged", reason="non-finite")
            else:
                engine.tell(request, forrester(float(request.x[0]), 1))
            statuses.append(engine.evaluations[-1]["status"])
        self.assertEqual(statuses, ["ok", "failed"] + ["ok"] * 4)
        failed = engine.evaluations[1]
        self.assertEqual(failed["failure"], {"reason": "non-finite", "message": "my simulator diverged"})
        self.assertIsNone(failed["robustness"])
        self.assertEqual(engine.search_cost, 12.0)  # the failure's cost is charged
        engine.close()
        resumed = mfal.Engine.box([0.0], [1.0], [2.0], options, out=self.path("f"), resume=True)
        self.assertEqual(decisions(resumed.evaluations), decisions(engine.evaluations))
        self.assertIsNone(resumed.ask())
        fresh = mfal.Engine.box([0.0], [1.0], [2.0], options)
        with self.assertRaisesRegex(mfal.InputError, "reason 'oops'"):
            fresh.tell_failure(fresh.ask(), "x", "oops")

    def test_bad_box_input_is_an_input_error(self):
        with self.assertRaisesRegex(mfal.InputError, "lower < upper"):
            mfal.Engine.box([1.0], [0.0], [1.0])
        with self.assertRaisesRegex(mfal.InputError, "no positive cost"):
            mfal.Engine.box([0.0], [1.0], [0.0])
        with self.assertRaisesRegex(mfal.InputError, r"^campaign: /budget/iterations"):
            mfal.Engine.box([0.0], [1.0], [1.0], {"budget": {"iterations": -1}})
        engine = mfal.Engine.box([0.0], [1.0], [1.0])
        with self.assertRaisesRegex(mfal.InputError, "not a finite number"):
            engine.tell(engine.ask(), float("nan"))
        with self.assertRaisesRegex(mfal.InputError, "has no system"):
            engine.evaluate(engine.ask())


class InterruptTest(ScratchTest):
    """Ctrl-C during ask's proposal: 300 observations in 3-D and 8 restarts
    make a model fit of about a second (more on a loaded machine), which the
    KeyboardInterrupt breaks off; the journal resumes to the very request an
    uninterrupted engine makes."""

    OPTIONS = {"method": {"name": "bo", "acquisition": "lcb"}, "initial": {"points": [300]},
               "budget": {"iterations": 2}, "seeds": [1], "model": {"restarts": 8, "approximation": "exact"}}

    def engine(self, **kwargs):
        return mfal.Engine.box([0.0] * 3, [1.0] * 3, [1.0], self.OPTIONS, **kwargs)

    @staticmethod
    def tell_design(engine):
        for _ in range(300):
            request = engine.ask()
            engine.tell(request, float(np.sum(np.sin(5.0 * request.x) + request.x ** 2) - 0.3))

    def test_ctrl_c_breaks_off_the_proposal_and_the_journal_resumes_to_the_same_request(self):
        reference = self.engine()
        self.tell_design(reference)
        started = time.monotonic()
        expected = reference.ask()
        whole = time.monotonic() - started
        self.assertEqual(expected.phase, "search")

        stopped = self.engine(out=self.path("out"))
        self.tell_design(stopped)
        error, latency, ran = interrupted(stopped.ask, after=0.25 * whole)
        self.assertLess(latency, 1.0)
        self.assertLess(ran, 0.75 * whole)  # broken off, not waited for
        self.assertIn("mfal.Engine.ask stopped", str(error))
        self.assertIn("mfal.Engine(..., resume=True) continues it", str(error))
        self.assertEqual(len(stopped.evaluations), 300)
        stopped.close()
        _, lines = read_journal(stopped.journal)
        self.assertEqual(len(lines), 300)

        def same(request):  # bit for bit: the proposal is a pure function of the data and the seed
            return (request.phase, request.level, request.seed, list(request.x))

        self.assertEqual(same(stopped.ask()), same(expected))  # asked again, made anew
        resumed = self.engine(out=self.path("out"), resume=True)
        self.assertEqual(same(resumed.ask()), same(expected))


if __name__ == "__main__":
    unittest.main()
