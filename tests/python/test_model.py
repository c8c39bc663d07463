"""mfal.Model against a dense numpy Gaussian process written here from the
AR1 formulas (Kennedy & O'Hagan 2000) with the model's own hyperparameters,
at output scales 1e-6 … 1e6; posterior samples against the joint posterior
by Monte Carlo."""

import time
import unittest

import numpy as np

import mfal
from support import interrupted


def rbf(a, b, variance, lengthscales):
    d = (a[:, None, :] - b[None, :, :]) / lengthscales
    return variance * np.exp(-0.5 * np.sum(d * d, axis=2))


def ar1_cov(a, la, b, lb, hyper):
    """cov(f_i(a), f_j(b)) = sum_{l <= min(i, j)} rho(l, i) rho(l, j) k_l(a, b)."""
    def rho(l, i):
        return np.prod([hyper[m]["eta"] for m in range(l + 1, i + 1)]) if i > l else 1.0

    out = np.zeros((len(a), len(b)))
    for p in range(len(a)):
        for q in range(len(b)):
            i, j = la[p], lb[q]
            for l in range(min(i, j) + 1):
                k = rbf(a[p:p + 1], b[q:q + 1], hyper[l]["variance"], hyper[l]["lengthscales"])[0, 0]
                out[p, q] += rho(l, i) * rho(l, j) * k
    return out


def reference_posterior(model, x, y, lx, xs, ls):
    hyper = model.hyperparameters
    mean0, std = model.normalisation
    K = ar1_cov(x, lx, x, lx, hyper)
    K += np.diag([hyper[l]["noise"] for l in lx]) + model.jitter * std * std * np.eye(len(x))
    Ks = ar1_cov(xs, ls, x, lx, hyper)
    Kss = ar1_cov(xs, ls, xs, ls, hyper)
    mean = mean0 + Ks @ np.linalg.solve(K, y - mean0)
    cov = Kss - Ks @ np.linalg.solve(K, Ks.T)
    return mean, cov


def forrester(x):
    return (6 * x - 2) ** 2 * np.sin(12 * x - 4)


class SingleLevelTest(unittest.TestCase):
    def setUp(self):
        rng = np.random.default_rng(3)
        self.x = rng.uniform(0, 1, size=(9, 2))
        self.base = np.sin(3 * self.x[:, 0]) + self.x[:, 1] ** 2
        self.xs = rng.uniform(0, 1, size=(5, 2))

    def test_predictions_match_a_dense_gp_at_every_scale(self):
        unit = mfal.Model()
        unit.fit(self.x, self.base, seed=1)
        unit_mean, unit_var = unit.predict(self.xs)
        for scale in (1e-6, 1.0, 1e6):
            with self.subTest(scale=scale):
                y = scale * self.base
                model = mfal.Model()
                model.fit(self.x, y, seed=1)
                mean, var = model.predict(self.xs)
                mean_j, cov = model.predict(self.xs, full_cov=True)
                ref_mean, ref_cov = reference_posterior(model, self.x, y, [0] * 9, self.xs, [0] * 5)
                prior = model.hyperparameters[0]["variance"]
                np.testing.assert_allclose(mean, ref_mean, rtol=0, atol=1e-9 * scale)
                np.testing.assert_allclose(var, np.diag(ref_cov), rtol=0, atol=1e-9 * prior)
                np.testing.assert_allclose(cov, ref_cov, rtol=0, atol=1e-9 * prior)
                np.testing.assert_allclose(mean_j, mean, rtol=0, atol=1e-12 * scale)
                # Normalisation makes the fit scale-free: the same posterior in units of `scale`.
                np.testing.assert_allclose(mean / scale, unit_mean, rtol=1e-7, atol=1e-9)
                np.testing.assert_allclose(var / scale ** 2, unit_var, rtol=1e-6, atol=1e-12)
                self.assertTrue(np.all(var > 0))

    def test_the_fit_explains_the_data(self):
        model = mfal.Model()
        fit = model.fit(self.x, self.base, seed=1)
        mean, var = model.predict(self.x)
        np.testing.assert_allclose(mean, self.base, atol=1e-2)
        self.assertLess(np.max(var), 1e-3)
        self.assertAlmostEqual(fit["log_marginal_likelihood"], model.log_marginal_likelihood, places=12)

    def test_samples_follow_the_joint_posterior(self):
        model = mfal.Model()
        model.fit(self.x, self.base, seed=1)
        mean, cov = model.predict(self.xs, full_cov=True)
        n = 40000
        draws = model.sample(self.xs, n, seed=7)
        self.assertEqual(draws.shape, (n, 5))
        se = np.sqrt(np.diag(cov) / n)
        self.assertTrue(np.all(np.abs(draws.mean(axis=0) - mean) < 4.5 * se), (draws.mean(axis=0) - mean) / se)
        emp = np.cov(draws.T)
        # The standard error of a covariance entry is about sqrt((s_ii s_jj + s_ij^2) / n).
        tol = 4.5 * np.sqrt((np.outer(np.diag(cov), np.diag(cov)) + cov ** 2) / n)
        self.assertTrue(np.all(np.abs(emp - cov) < tol))
        np.testing.assert_array_equal(model.sample(self.xs, 3, seed=7), draws[:3])
        self.assertFalse(np.array_equal(model.sample(self.xs, 3, seed=8), draws[:3]))

    def test_bad_input_is_an_input_error(self):
        model = mfal.Model()
        with self.assertRaisesRegex(mfal.InputError, "no data yet"):
            model.predict(self.xs)
        with self.assertRaisesRegex(mfal.InputError, "one value per point"):
            model.fit(self.x, self.base[:3])
        model.fit(self.x, self.base)
        with self.assertRaisesRegex(mfal.InputError, "points have 3 values, the model 2"):
            model.predict(np.zeros((2, 3)))
        with self.assertRaisesRegex(mfal.InputError, "not a level"):
            model.predict(self.xs, level=1)
        with self.assertRaisesRegex(mfal.InputError, "kernel"):
            mfal.Model(kernel="cubic")


class TwoLevelTest(unittest.TestCase):
    def test_ar1_posterior_matches_the_dense_formula_at_every_scale(self):
        x_low = np.linspace(0, 1, 11)[:, None]
        x_high = np.array([[0.0], [0.4], [0.6], [1.0]])
        x = np.vstack([x_low, x_high])
        levels = [0] * 11 + [1] * 4
        high = forrester(x[:, 0])
        base = np.where(np.array(levels) == 0, 0.5 * high + 10 * (x[:, 0] - 0.5) + 5, high)
        xs = np.array([[0.1], [0.75], [0.9], [0.3]])
        ls = [1, 1, 0, 1]
        for scale in (1e-6, 1.0, 1e6):
            with self.subTest(scale=scale):
                y = scale * base
                model = mfal.Model(levels=2)
                model.fit(x, y, level=levels, seed=2)
                self.assertIsNone(model.hyperparameters[0]["eta"])
                mean, cov = model.predict(xs, level=ls, full_cov=True)
                ref_mean, ref_cov = reference_posterior(model, x, y, levels, xs, ls)
                prior = max(h["variance"] for h in model.hyperparameters)
                np.testing.assert_allclose(mean, ref_mean, rtol=0, atol=1e-8 * scale)
                np.testing.assert_allclose(cov, ref_cov, rtol=0, atol=1e-8 * prior * max(1.0, model.hyperparameters[1]["eta"] ** 2))
                _, var = model.predict(xs, level=ls)
                # The diagonal and the full covariance are computed apart; at
                # the noise floor (1e-11 of the variance) near the data they
                # part by rounding, ~1e-13 of the prior variance.
                np.testing.assert_allclose(var, np.diag(cov), rtol=1e-8, atol=1e-12 * prior)
        # The top level is the default.
        np.testing.assert_array_equal(model.predict(xs)[0], model.predict(xs, level=1)[0])


class InterruptTest(unittest.TestCase):
    """Ctrl-C during a fit of 500 points in 3-D with 8 restarts (about a
    second): KeyboardInterrupt breaks it off and the model is as before."""

    def test_ctrl_c_breaks_off_the_fit_and_the_model_keeps_its_earlier_data(self):
        rng = np.random.default_rng(3)
        x = rng.uniform(size=(500, 3))
        y = np.sum(np.sin(5.0 * x) + x ** 2, axis=1)
        reference, model = mfal.Model(), mfal.Model()
        for m in (reference, model):
            m.fit(x[:20], y[:20])
        before = model.predict(x)
        started = time.monotonic()
        reference.fit(x, y, restarts=8)
        whole = time.monotonic() - started

        error, latency, ran = interrupted(lambda: model.fit(x, y, restarts=8), after=0.25 * whole)
        self.assertLess(latency, 1.0)
        self.assertLess(ran, 0.75 * whole)  # broken off, not waited for
        self.assertIn("mfal.Model.fit stopped", str(error))
        for got, expected in zip(model.predict(x), before):
            np.testing.assert_array_equal(got, expected)
        model.fit(x, y, restarts=8)  # bit for bit the fit never stopped
        for got, expected in zip(model.hyperparameters, reference.hyperparameters):
            np.testing.assert_array_equal(got["lengthscales"], expected["lengthscales"])
            self.assertEqual((got["variance"], got["noise"]), (expected["variance"], expected["noise"]))


if __name__ == "__main__":
    unittest.main()
