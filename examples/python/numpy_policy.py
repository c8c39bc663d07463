"""An mfal policy file (schemas/policy.schema.json) run in numpy: the Python
policy of the example, standing in for a Stable-Baselines3 or torch policy
(any callable that maps an observation to an action will do)."""

import json

import numpy as np

ACTIVATIONS = {"tanh": np.tanh, "relu": lambda z: np.maximum(z, 0.0), "linear": lambda z: z,
               "sigmoid": lambda z: 1.0 / (1.0 + np.exp(-z))}


class NumpyPolicy:
    def __init__(self, path):
        with open(path) as f:
            doc = json.load(f)
        obs = doc["observation"]
        self.mean = np.array(obs.get("mean", [0.0] * obs["dim"]))
        self.std = np.array(obs.get("std", [1.0] * obs["dim"]))
        self.clip = obs.get("clip", 0.0)
        self.layers = [(np.array(l["weights"]["data"]).reshape(l["weights"]["shape"]), np.array(l["bias"]),
                        ACTIVATIONS[l["activation"]]) for l in doc["layers"]]
        if doc["head"]["type"] != "discrete":
            raise ValueError("this example policy handles discrete heads only")

    def __call__(self, observation):
        z = (np.asarray(observation, dtype=np.float64) - self.mean) / self.std
        if self.clip > 0:
            z = np.clip(z, -self.clip, self.clip)
        for w, b, activation in self.layers:
            z = activation(w @ z + b)
        return int(np.argmax(z))
