"""Gymnasium's base classes when gymnasium can be imported, else plain equivalents with the
same attributes and semantics (Gymnasium 1.x: gymnasium/core.py, gymnasium/vector/vector_env.py,
gymnasium/utils/seeding.py), so that mg.GridEnv and mg.GridVectorEnv behave the same with and
without it. Debian 12 has no gymnasium package: the tests run the plain path."""
import operator
from enum import Enum

import numpy as np

try:  # pragma: no cover - gymnasium is not a Debian 12 package
    import gymnasium as _gym
    import gymnasium.utils.seeding  # noqa: F401  (np_random)
    import gymnasium.vector  # noqa: F401  (gymnasium.vector.VectorEnv, AutoresetMode)
    HAVE_GYMNASIUM = True
except ImportError:
    _gym = None
    HAVE_GYMNASIUM = False

SEED_LIMIT = 2**64  # the C++ stream takes a 64-bit seed


def check_seed(seed, what="seed"):
    """seed as a Python int in 0 <= seed < 2**64 (numpy integers accepted), or None.
    TypeError for a non-integer, ValueError for a negative or too large one."""
    if seed is None:
        return None
    if isinstance(seed, (bool, np.bool_)):
        raise TypeError(f"{what} must be an integer, got {seed!r}")
    try:
        value = operator.index(seed)
    except TypeError:
        raise TypeError(
            f"{what} must be an integer, got {seed!r} ({type(seed).__name__})") from None
    if not 0 <= value < SEED_LIMIT:
        raise ValueError(f"{what} must be in 0 <= seed < 2**64, got {value}")
    return value


def np_random(seed=None):
    """gymnasium.utils.seeding.np_random: (Generator(PCG64(SeedSequence(seed))), its entropy);
    seed None draws a random seed."""
    if HAVE_GYMNASIUM:  # pragma: no cover
        return _gym.utils.seeding.np_random(seed)
    if seed is not None and not (isinstance(seed, int) and 0 <= seed):
        if not isinstance(seed, int):
            raise TypeError(f"Seed must be a python integer, actual type: {type(seed)}")
        raise ValueError(f"Seed must be greater or equal to zero, actual value: {seed}")
    seed_seq = np.random.SeedSequence(seed)
    return np.random.Generator(np.random.PCG64(seed_seq)), seed_seq.entropy


if HAVE_GYMNASIUM:  # pragma: no cover
    Env = _gym.Env
    VectorEnv = _gym.vector.VectorEnv
    AutoresetMode = _gym.vector.AutoresetMode
else:

    class AutoresetMode(str, Enum):
        """gymnasium.vector.AutoresetMode's members and values; a str, so that
        metadata["autoreset_mode"] == "NextStep" as well."""
        NEXT_STEP = "NextStep"
        SAME_STEP = "SameStep"
        DISABLED = "Disabled"

    class _NpRandom:
        """np_random and np_random_seed as gymnasium.Env and gymnasium.vector.VectorEnv have
        them: drawn from a random seed on first use when reset(seed=...) gave none; setting
        np_random makes the seed -1 (unknown)."""
        _np_random = None
        _np_random_seed = None

        @property
        def np_random(self):
            if self._np_random is None:
                self._np_random, self._np_random_seed = np_random()
            return self._np_random

        @np_random.setter
        def np_random(self, value):
            self._np_random = value
            self._np_random_seed = -1

        @property
        def np_random_seed(self):
            if self._np_random_seed is None:
                self._np_random, self._np_random_seed = np_random()
            return self._np_random_seed

    class Env(_NpRandom):
        """gymnasium.Env's attributes and methods (step and reset are the subclass's)."""
        metadata = {"render_modes": []}
        render_mode = None
        spec = None
        action_space = None
        observation_space = None

        def step(self, action):
            raise NotImplementedError

        def reset(self, *, seed=None, options=None):
            if seed is not None:
                self._np_random, self._np_random_seed = np_random(seed)

        def render(self):
            raise NotImplementedError

        def close(self):
            pass

        @property
        def unwrapped(self):
            return self

        def __str__(self):
            if self.spec is None:
                return f"<{type(self).__name__} instance>"
            return f"<{type(self).__name__}<{self.spec.id}>>"

        def __enter__(self):
            return self

        def __exit__(self, *args):
            self.close()
            return False

        def has_wrapper_attr(self, name):
            return hasattr(self, name)

        def get_wrapper_attr(self, name):
            return getattr(self, name)

        def set_wrapper_attr(self, name, value, *, force=True):
            if force or hasattr(self, name):
                setattr(self, name, value)
                return True
            return False

    class VectorEnv(_NpRandom):
        """gymnasium.vector.VectorEnv's attributes and methods (step and reset are the
        subclass's)."""
        metadata = {}
        spec = None
        render_mode = None
        closed = False
        observation_space = None
        action_space = None
        single_observation_space = None
        single_action_space = None
        num_envs = None

        def reset(self, *, seed=None, options=None):
            if seed is not None:
                self._np_random, self._np_random_seed = np_random(seed)

        def step(self, actions):
            raise NotImplementedError

        def render(self):
            raise NotImplementedError

        def close(self, **kwargs):
            if self.closed:
                return
            self.close_extras(**kwargs)
            self.closed = True

        def close_extras(self, **kwargs):
            pass

        @property
        def unwrapped(self):
            return self

        def __repr__(self):
            if self.spec is None:
                return f"{self.__class__.__name__}(num_envs={self.num_envs})"
            return f"{self.__class__.__name__}({self.spec.id}, num_envs={self.num_envs})"
