"""A one-dimensional env with the Gymnasium API whose step raises when told
to: for the test that a Python exception costs its evaluation only."""

import numpy as np


class FlakyError(Exception):
    pass


class FlakyEnv:
    def __init__(self):
        self.fail = 0.0
        self.position = 0.0

    def reset(self, seed=None, options=None):
        self.position = float((options or {}).get("start", 0.0))
        return np.array([self.position]), {}

    def step(self, action):
        if self.fail > 0.5 and self.position > 0.25:
            raise FlakyError("the env broke at position %.2f" % self.position)
        self.position += 0.1 if action == 1 else -0.1
        return np.array([self.position]), -abs(self.position), False, False, {}


def push_right(observation):
    """The policy of the test: always action 1."""
    return 1
