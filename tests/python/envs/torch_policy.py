"""A torch policy with a Stable-Baselines3-style predict, for the
python-policy plugin test: a small tanh MLP over the cart-pole observation,
its weights from a state dict file."""

import torch
from torch import nn


class Actor(nn.Module):
    def __init__(self):
        super().__init__()
        self.net = nn.Sequential(nn.Linear(4, 16), nn.Tanh(), nn.Linear(16, 16), nn.Tanh(), nn.Linear(16, 2))

    def forward(self, obs):
        return self.net(obs)


def make_actor(seed):
    """Weights that balance no pole but take both actions: a fair test of agreement."""
    torch.manual_seed(seed)
    actor = Actor()
    with torch.no_grad():
        for p in actor.parameters():
            p.mul_(3.0)
    return actor


class TorchPolicy:
    def __init__(self, state_dict):
        self.actor = Actor()
        self.actor.load_state_dict(torch.load(state_dict))
        self.actor.double()
        self.calls = 0

    def predict(self, observation, deterministic=True):
        assert deterministic
        self.calls += 1
        with torch.no_grad():
            logits = self.actor(torch.as_tensor(observation, dtype=torch.float64))
        return int(torch.argmax(logits)), None
