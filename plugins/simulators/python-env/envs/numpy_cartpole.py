"""CartPole-v1 in numpy with the Gymnasium API, for the python-env plugin.

The same physics as Gymnasium's CartPoleEnv (explicit Euler, the operation
order of tests/data/gym/DYNAMICS.md section 1) and as mfal's native
`cartpole` plugin, written against the Gymnasium API only (no gymnasium
import): reset(seed=..., options=...) -> (obs, info), step(action) ->
(obs, reward, terminated, truncated, info). Observations are float32, as
Gymnasium returns them.

Campaign parameters reach it as mfal's python-env config says: the initial
state through reset options (x0, x_dot0, theta0, theta_dot0), masspole,
length and force_mag as attributes (the derived masses are recomputed at
every reset, so setting an attribute takes effect). info["momentum"] is
(masspole + masscart) * x_dot as observed.

noise: {"x": sigma, ...} adds Gaussian sensor noise to the observation the
policy sees, drawn from numpy's generator seeded by the reset seed (the
cheap, noisy level of a two-level campaign; not the native plugin's draws).
"""

import math

import numpy as np

NAMES = ("x", "x_dot", "theta", "theta_dot")


class CartPoleEnv:
    gravity = 9.8
    masscart = 1.0
    tau = 0.02
    theta_threshold_radians = 12 * 2 * math.pi / 360
    x_threshold = 2.4

    def __init__(self, noise=None):
        self.masspole = 0.1
        self.length = 0.5
        self.force_mag = 10.0
        self.noise = np.array([float((noise or {}).get(n, 0.0)) for n in NAMES])
        self.state = None
        self.rng = np.random.default_rng(0)

    @property
    def unwrapped(self):
        return self

    def reset(self, seed=None, options=None):
        options = options or {}
        self.rng = np.random.default_rng(seed)
        self.total_mass = self.masspole + self.masscart
        self.polemass_length = self.masspole * self.length
        self.state = [float(options.get(n + "0", 0.0)) for n in NAMES]
        return self._observe(), self._info()

    def step(self, action):
        x, x_dot, theta, theta_dot = self.state
        force = self.force_mag if action == 1 else -self.force_mag
        costheta = math.cos(theta)
        sintheta = math.sin(theta)
        temp = (force + (self.polemass_length * (theta_dot * theta_dot)) * sintheta) / self.total_mass
        thetaacc = (self.gravity * sintheta - costheta * temp) / (
            self.length * (4.0 / 3.0 - (self.masspole * (costheta * costheta)) / self.total_mass))
        xacc = temp - ((self.polemass_length * thetaacc) * costheta) / self.total_mass
        self.state = [x + self.tau * x_dot, x_dot + self.tau * xacc,
                      theta + self.tau * theta_dot, theta_dot + self.tau * thetaacc]
        x, _, theta, _ = self.state
        terminated = bool(x < -self.x_threshold or x > self.x_threshold
                          or theta < -self.theta_threshold_radians or theta > self.theta_threshold_radians)
        return self._observe(), 1.0, terminated, False, self._info()

    def _observe(self):
        obs = np.array(self.state, dtype=np.float32)
        if self.noise.any():
            obs = obs.astype(np.float64) + self.noise * self.rng.standard_normal(4)
        self.observed = obs
        return obs

    def _info(self):
        return {"momentum": self.total_mass * float(self.observed[1])}

    def close(self):
        pass
