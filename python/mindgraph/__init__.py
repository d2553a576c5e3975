"""mindgraph from Python (docs/python.md).

    import mindgraph as mg
    arch = mg.load("architectures/experiments/exp06.yaml", overrides={"world.distance": "manhattan"})
    mind = arch.build(seed=42); mind.step(10); mind["drive"]
    mg.Experiment(arch, seed=42).run(episodes=200, out="results/py", on_episode=print)
    env = mg.GridEnv(arch, seed=0); obs, info = env.reset()
    venv = mg.GridVectorEnv(arch, num_envs=1024, seed=0)          # rows on a thread pool
    env = mg.GridEnv("architectures/extensions/two_drives.yaml", reward="reward",
                     observation="features")                      # any architecture
    world = mg.GymWorld(env, needs=[{"name": "energy", "min": 0, "max": 20, "homeostasis": 12}])
    mg.Experiment(mg.load("architectures/generic/m1_vector.yaml"), seed=1, world=world).run(out="results/gym")
"""
from . import _mindgraph
from ._mindgraph import (Architecture, Experiment, GymWorld, InputError, Mind, __version__,
                         find_data_file)
from .codelet import Codelet, Manifest, register_codelet, codelet_types
from .env import GridEnv, GridVectorEnv
from . import spaces

__all__ = [
    "Architecture", "Codelet", "Experiment", "GridEnv", "GymWorld", "GridVectorEnv", "InputError",
    "Manifest", "Mind", "codelet_types", "find_data_file", "load", "register_codelet", "spaces", "__version__",
]


def load(path, overrides=None):
    """Loads an architecture file. `overrides` maps YAML paths to values, as the CLI's
    --set path=value ({"world.distance": "manhattan", "codelets.learner.params.alpha": 1e-3}),
    or is a list of "path=value" strings. Bad input raises InputError (a ValueError) whose
    text is the CLI's file:line:col report."""
    return _mindgraph._load(str(path), overrides)
