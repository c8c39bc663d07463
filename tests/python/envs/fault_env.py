"""A one-dimensional env with the Gymnasium API that kills or hangs its
process when told to (parameter "mode": 0 behave, 1 segfault, 2 os._exit(3),
3 hang): for the test that such an env costs its evaluation only, in an
exec'ed worker."""

import ctypes
import os
import time

import numpy as np


class FaultEnv:
    def __init__(self):
        self.mode = 0.0
        self.position = 0.0

    def reset(self, seed=None, options=None):
        self.position = float((options or {}).get("start", 0.0))
        return np.array([self.position]), {}

    def step(self, action):
        mode = int(self.mode)
        if mode == 1:
            ctypes.string_at(0)  # reads address 0: SIGSEGV
        elif mode == 2:
            os._exit(3)
        elif mode == 3:
            while True:
                time.sleep(1)
        self.position += 0.1 if action == 1 else -0.1
        return np.array([self.position]), -abs(self.position), False, False, {}
