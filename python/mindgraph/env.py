"""The grid world as a Gymnasium-style environment (GridEnv) and a vector of them stepped
in C++ (GridVectorEnv). docs/python.md.

obs: the architecture's feature vector, float64 (the bits the features memory holds);
reward: the architecture's reward, R1 (M1 files) or R2 = R1 + liking (M2 files);
terminated: a need at its minimum (death); truncated: the protocol's step limit
(run.max_steps); info: energy, position (x, y), station (index, -1 outside), step.
Actions: 0 Stop, 1 Up, 2 Down, 3 Left, 4 Right.
"""
import numpy as np

from . import _mindgraph, spaces

ACTIONS = ("Stop", "Up", "Down", "Left", "Right")


def _architecture(architecture_or_path, overrides=None):
    if isinstance(architecture_or_path, _mindgraph.Architecture):
        if overrides:
            raise ValueError("overrides apply when loading: pass a path, or mg.load(path, overrides)")
        return architecture_or_path
    return _mindgraph._load(str(architecture_or_path), overrides)


def _obs_space(model):
    n = model["features"]
    # Drives and MinDist are unbounded in principle (signed drive, custom grids).
    return spaces.box(-np.inf, np.inf, (n,), np.float64)


class GridEnv:
    """One grid world. reset(seed=None, options=None) -> (obs, info);
    step(action) -> (obs, reward, terminated, truncated, info).

    options: {"start": (x, y)} places the agent (needs at homeostasis), optionally with
    {"levels": [energy]}; without it, reset draws the start from the env's stream exactly as
    the run protocol does (grid::reset: energy, then x, then y)."""

    metadata = {"render_modes": []}

    def __init__(self, architecture_or_path, seed=None, overrides=None):
        self.architecture = _architecture(architecture_or_path, overrides)
        if seed is None:
            seed = self.architecture.run["seed"]
        self._core = _mindgraph._GridEnvCore(self.architecture, int(seed))
        self.model = self._core.model()
        self.observation_space = _obs_space(self.model)
        self.action_space = spaces.discrete(len(ACTIONS))
        self.feature_names = self.model["feature_names"]
        self.max_steps = self.model["max_steps"]
        self.reward_kind = self.model["reward"]

    def reset(self, seed=None, options=None):
        options = options or {}
        start = options.get("start")
        levels = options.get("levels")
        if levels is not None and start is None:
            raise ValueError("options 'levels' needs 'start' (x, y)")
        obs = self._core.reset(None if seed is None else int(seed),
                               None if start is None else (int(start[0]), int(start[1])),
                               None if levels is None else [float(v) for v in levels])
        return obs, self._core.info()

    def step(self, action):
        obs, reward, terminated, truncated = self._core.step(int(action))
        return obs, reward, terminated, truncated, self._core.info()

    def close(self):
        pass


class GridVectorEnv:
    """num_envs grid worlds stepped inside C++ per call; row i behaves as GridEnv seeded
    seed + i. reset(seed=None) -> (obs[N, F], info); step(actions[N]) -> (obs[N, F],
    reward[N], terminated[N], truncated[N], info) with info a dict of arrays (energy[N],
    position[N, 2], station[N], step[N]).

    Auto-reset is Gymnasium's next-step mode (AutoresetMode.NEXT_STEP, its default): when
    row i ends (terminated or truncated) at one step, the next step() resets row i instead
    of stepping it, ignores its action, and returns the new episode's first obs with reward
    0, terminated and truncated False. The arrays returned are new at each call."""

    metadata = {"autoreset_mode": "next_step"}

    def __init__(self, architecture_or_path, num_envs, seed=None, overrides=None):
        self.architecture = _architecture(architecture_or_path, overrides)
        if seed is None:
            seed = self.architecture.run["seed"]
        self.num_envs = int(num_envs)
        self._seed = int(seed)
        self._core = _mindgraph._GridVectorCore(self.architecture, self.num_envs, self._seed)
        self.model = self._core.model()
        self.single_observation_space = _obs_space(self.model)
        self.single_action_space = spaces.discrete(len(ACTIONS))
        n = self.model["features"]
        self.observation_space = spaces.box(-np.inf, np.inf, (self.num_envs, n), np.float64)
        self.action_space = spaces.multi_discrete([len(ACTIONS)] * self.num_envs)
        self.feature_names = self.model["feature_names"]
        self.max_steps = self.model["max_steps"]
        self.reward_kind = self.model["reward"]

    def reset(self, seed=None, options=None):
        if options:
            raise ValueError("GridVectorEnv.reset takes no options")
        obs = self._core.reset(None if seed is None else int(seed))
        return obs, self._core.info()

    def step(self, actions):
        obs, reward, terminated, truncated = self._core.step(np.asarray(actions, dtype=np.int64))
        return obs, reward, terminated, truncated, self._core.info()

    def close(self):
        pass
