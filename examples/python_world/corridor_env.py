"""A Gymnasium-style corridor in pure Python (no gymnasium package needed): the Python twin
of examples/plugin_world's C++ corridor. `length` cells, one food patch, one need (energy)
that decays by `decay` per step and refills by `recharge` per step spent on the food, death
at 0. Actions: 0 stay, 1 left, 2 right. The observation is (position, energy), both scaled
to [0, 1]; info carries the need's level (info["energy"]) and the place (info["place"]).

It has the Gymnasium API that mg.GymWorld reads: reset(seed=...) -> (obs, info),
step(action) -> (obs, reward, terminated, truncated, info), action_space.n and
observation_space.shape. The small Discrete and Box classes stand in for gymnasium.spaces
(a real gymnasium env works the same)."""
import random


class Discrete:
    def __init__(self, n):
        self.n = n

    def __repr__(self):
        return f"Discrete({self.n})"


class Box:
    def __init__(self, low, high, shape):
        self.low, self.high, self.shape = low, high, tuple(shape)

    def __repr__(self):
        return f"Box({self.low}, {self.high}, {self.shape})"


class CorridorEnv:
    """The corridor; NEEDS and PLACES are what mg.GymWorld is told about it."""

    NEEDS = [{"name": "energy", "min": 0, "max": 20, "homeostasis": 12}]
    PLACES = ["food"]

    def __init__(self, length=10, food=None, max_energy=20.0, decay=1.0, recharge=3.0,
                 initial=(5, 20)):
        self.length, self.max, self.decay, self.recharge = length, max_energy, decay, recharge
        self.food = length - 1 if food is None else food
        self.initial = initial
        self.action_space = Discrete(3)
        self.observation_space = Box(0.0, 1.0, (2,))
        self._rng = random.Random(0)
        self.x, self.energy = 0, float(initial[1])

    def _obs(self):
        return [self.x / (self.length - 1), self.energy / self.max]

    def _info(self):
        return {"energy": self.energy, "place": "food" if self.x == self.food else None}

    def reset(self, seed=None, options=None):
        if seed is not None:
            self._rng = random.Random(seed)
        self.energy = float(self._rng.randint(*self.initial))
        self.x = self._rng.randint(0, self.length - 1)
        return self._obs(), self._info()

    def step(self, action):
        if action == 1:
            self.x = max(0, self.x - 1)
        elif action == 2:
            self.x = min(self.length - 1, self.x + 1)
        self.energy -= self.decay
        if self.x == self.food:
            self.energy = min(self.max, self.energy + self.recharge)
        terminated = self.energy <= 0
        # The env's own reward (the architecture computes its own from the need).
        return self._obs(), 0.0, terminated, False, self._info()
