"""Observation and action spaces: Gymnasium's Box, Discrete and MultiDiscrete when gymnasium
can be imported, else these equivalents with the same attributes and semantics (Gymnasium 1.x's
gymnasium/spaces: shape, dtype, low, high, n, start, nvec, np_random, seed(), sample(),
contains(), ==). box(), discrete(), multi_discrete() and batch_space() give whichever is in use,
and the names Space, Box, Discrete and MultiDiscrete are Gymnasium's classes when it is
importable (the plain ones stay as PlainSpace, PlainBox, PlainDiscrete, PlainMultiDiscrete)."""
from collections.abc import Sequence

import numpy as np

from ._compat import HAVE_GYMNASIUM, _gym, np_random as _np_random_of


class Space:
    """gymnasium.spaces.Space: shape, dtype and a lazily seeded np_random (a numpy Generator,
    seeded as gymnasium.utils.seeding.np_random does)."""

    def __init__(self, shape=None, dtype=None, seed=None):
        self._shape = None if shape is None else tuple(shape)
        self.dtype = None if dtype is None else np.dtype(dtype)
        self._np_random = None
        if seed is not None:
            if isinstance(seed, np.random.Generator):
                self._np_random = seed
            else:
                self.seed(seed)

    @property
    def shape(self):
        return self._shape

    @property
    def np_random(self):
        if self._np_random is None:
            self.seed()
        return self._np_random

    def seed(self, seed=None):
        self._np_random, np_random_seed = _np_random_of(seed)
        return np_random_seed

    def __contains__(self, x):
        return self.contains(x)


class Box(Space):
    """Box(low, high, shape=None, dtype=np.float32, seed=None): the bounds are cast to dtype
    (pass them in dtype to keep them exact)."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        dtype = np.dtype(dtype)
        if shape is None:
            shape = np.broadcast(np.asarray(low), np.asarray(high)).shape
        shape = tuple(int(d) for d in shape)
        self.low = np.broadcast_to(np.asarray(low), shape).astype(dtype)
        self.high = np.broadcast_to(np.asarray(high), shape).astype(dtype)
        self.bounded_below = -np.inf < self.low
        self.bounded_above = np.inf > self.high
        super().__init__(shape, dtype, seed)

    def is_bounded(self, manner="both"):
        below, above = bool(np.all(self.bounded_below)), bool(np.all(self.bounded_above))
        if manner == "both":
            return below and above
        if manner == "below":
            return below
        if manner == "above":
            return above
        raise ValueError(f"manner is not in {{'below', 'above', 'both'}}, actual value: {manner}")

    def sample(self, mask=None, probability=None):
        """Gymnasium's draw: uniform on bounded coordinates, shifted exponential on half-bounded
        ones, normal on unbounded ones, then cast to dtype."""
        if mask is not None or probability is not None:
            raise ValueError("Box.sample cannot be provided a mask or probability")
        high = self.high if self.dtype.kind == "f" else self.high.astype("int64") + 1
        sample = np.empty(self.shape)
        unbounded = ~self.bounded_below & ~self.bounded_above
        upp_bounded = ~self.bounded_below & self.bounded_above
        low_bounded = self.bounded_below & ~self.bounded_above
        bounded = self.bounded_below & self.bounded_above
        sample[unbounded] = self.np_random.normal(size=unbounded[unbounded].shape)
        sample[low_bounded] = (self.np_random.exponential(size=low_bounded[low_bounded].shape)
                               + self.low[low_bounded])
        sample[upp_bounded] = (-self.np_random.exponential(size=upp_bounded[upp_bounded].shape)
                               + high[upp_bounded])
        sample[bounded] = self.np_random.uniform(low=self.low[bounded], high=high[bounded],
                                                 size=bounded[bounded].shape)
        if self.dtype.kind in ("i", "u", "b"):
            sample = np.floor(sample)
        return sample.astype(self.dtype)

    def contains(self, x):
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError, OverflowError):
                return False
        return bool(np.can_cast(x.dtype, self.dtype) and x.shape == self.shape
                    and np.all(x >= self.low) and np.all(x <= self.high))

    def __eq__(self, other):
        return (isinstance(other, PlainBox) and self.shape == other.shape
                and self.dtype == other.dtype and np.allclose(self.low, other.low)
                and np.allclose(self.high, other.high))

    def __repr__(self):
        lo = self.low.min() if np.all(self.low == self.low.min()) else "low"
        hi = self.high.max() if np.all(self.high == self.high.max()) else "high"
        return f"Box({lo}, {hi}, {self.shape}, {self.dtype})"


class Discrete(Space):
    """Discrete(n, seed=None, start=0, dtype=np.int64): {start, ..., start + n - 1}."""

    def __init__(self, n, seed=None, start=0, dtype=np.int64):
        if not np.issubdtype(type(n), np.integer):
            raise TypeError(f"Expects `n` to be an integer, actual dtype: {type(n)}")
        if n <= 0:
            raise ValueError(f"n (counts) have to be positive, actual value: {n}")
        if not np.issubdtype(type(start), np.integer):
            raise TypeError(f"Expects `start` to be an integer, actual type: {type(start)}")
        dtype = np.dtype(dtype)
        if not np.issubdtype(dtype, np.integer):
            raise TypeError(f"Invalid Discrete dtype ({dtype}), must be an integer dtype")
        self.n = dtype.type(n)
        self.start = dtype.type(start)
        super().__init__((), dtype, seed)

    def sample(self, mask=None, probability=None):
        """A numpy integer of dtype (np.int64 by default), uniform over the space, or over the
        actions mask (int8, 1 = allowed) allows, or drawn with `probability` (float64)."""
        if mask is not None and probability is not None:
            raise ValueError("Only one of `mask` or `probability` can be provided")
        if mask is not None:
            mask = np.asarray(mask)
            if mask.dtype != np.int8 or mask.shape != (int(self.n),):
                raise ValueError(f"the sample mask must be an int8 array of shape ({int(self.n)},)")
            valid = mask == 1
            if not np.all(np.logical_or(mask == 0, valid)):
                raise ValueError(
                    f"All values of the sample mask should be 0 or 1, actual values: {mask}")
            if np.any(valid):
                return self.start + self.dtype.type(self.np_random.choice(np.where(valid)[0]))
            return self.start
        if probability is not None:
            probability = np.asarray(probability)
            if probability.dtype != np.float64 or probability.shape != (int(self.n),):
                raise ValueError(
                    f"the sample probability must be a float64 array of shape ({int(self.n)},)")
            if not (np.all((probability >= 0) & (probability <= 1))
                    and np.isclose(np.sum(probability), 1)):
                raise ValueError(
                    f"the sample probability must be in [0, 1] and sum to 1: {probability}")
            return self.start + self.np_random.choice(np.arange(self.n, dtype=self.dtype),
                                                      p=probability)
        return self.start + self.np_random.integers(self.n, dtype=self.dtype.type)

    def contains(self, x):
        """Python ints, numpy integer scalars and 0-d integer arrays in range; not floats (2.0),
        strings or None (gymnasium.spaces.Discrete.contains)."""
        if isinstance(x, int):
            info = np.iinfo(self.dtype)
            if not info.min <= x <= info.max:
                return False
            as_np = self.dtype.type(x)
        elif isinstance(x, (np.generic, np.ndarray)) and (
                np.issubdtype(x.dtype, np.integer) and x.shape == ()):
            as_np = x
        else:
            return False
        inside = int(self.start) <= int(as_np) < int(self.start) + int(self.n)
        return bool(inside and np.can_cast(as_np.dtype, self.dtype))

    def __eq__(self, other):
        return (isinstance(other, PlainDiscrete) and self.n == other.n and self.start == other.start
                and self.dtype == other.dtype)

    def __repr__(self):
        info = [str(self.n)]
        if self.start != 0:
            info.append(f"start={self.start}")
        if self.dtype != np.int64:
            info.append(f"dtype={self.dtype}")
        return f"Discrete({', '.join(info)})"


class MultiDiscrete(Space):
    """MultiDiscrete(nvec, dtype=np.int64, seed=None, start=None)."""

    def __init__(self, nvec, dtype=np.int64, seed=None, start=None):
        dtype = np.dtype(dtype)
        self.nvec = np.array(nvec, dtype=dtype, copy=True)
        self.start = (np.array(start, dtype=dtype, copy=True) if start is not None
                      else np.zeros(self.nvec.shape, dtype=dtype))
        if self.start.shape != self.nvec.shape:
            raise ValueError("start and nvec (counts) should have the same shape")
        if not np.all(self.nvec > 0):
            raise ValueError("nvec (counts) have to be positive")
        super().__init__(self.nvec.shape, dtype, seed)

    def sample(self, mask=None, probability=None):
        if mask is not None or probability is not None:
            raise ValueError("this MultiDiscrete.sample takes no mask or probability "
                             "(install gymnasium for masked sampling)")
        return ((self.np_random.random(self.nvec.shape) * self.nvec).astype(self.dtype)
                + self.start)

    def contains(self, x):
        if isinstance(x, Sequence):
            x = np.array(x)
        return bool(isinstance(x, np.ndarray) and x.shape == self.shape
                    and np.can_cast(x.dtype, self.dtype) and np.all(self.start <= x)
                    and np.all(x <= self.start + (self.nvec - 1)))

    def __eq__(self, other):
        return (isinstance(other, PlainMultiDiscrete) and self.dtype == other.dtype
                and self.shape == other.shape and np.all(self.nvec == other.nvec)
                and np.all(self.start == other.start))

    def __repr__(self):
        if np.any(self.start != 0):
            return f"MultiDiscrete({self.nvec}, start={self.start})"
        return f"MultiDiscrete({self.nvec})"


PlainSpace, PlainBox, PlainDiscrete, PlainMultiDiscrete = Space, Box, Discrete, MultiDiscrete
if HAVE_GYMNASIUM:  # pragma: no cover
    Space, Box, Discrete, MultiDiscrete = (_gym.spaces.Space, _gym.spaces.Box,
                                           _gym.spaces.Discrete, _gym.spaces.MultiDiscrete)


def box(low, high, shape=None, dtype=np.float32, seed=None):
    if HAVE_GYMNASIUM:  # pragma: no cover
        return _gym.spaces.Box(low=low, high=high, shape=shape, dtype=dtype, seed=seed)
    return PlainBox(low, high, shape, dtype, seed)


def discrete(n, seed=None):
    if HAVE_GYMNASIUM:  # pragma: no cover
        return _gym.spaces.Discrete(n, seed=seed)
    return PlainDiscrete(n, seed=seed)


def multi_discrete(nvec, seed=None):
    if HAVE_GYMNASIUM:  # pragma: no cover
        return _gym.spaces.MultiDiscrete(nvec, seed=seed)
    return PlainMultiDiscrete(nvec, seed=seed)


def batch_space(space, n):
    """gymnasium.vector.utils.batch_space for the env's spaces: a Box of n rows (bounds
    tiled), or a MultiDiscrete of n Discrete's; the batch's generator is a copy of the
    space's, as Gymnasium's."""
    if HAVE_GYMNASIUM:  # pragma: no cover
        import gymnasium.vector.utils
        return gymnasium.vector.utils.batch_space(space, n)
    import copy
    if isinstance(space, PlainBox):
        repeats = tuple([n] + [1] * space.low.ndim)
        return PlainBox(np.tile(space.low, repeats), np.tile(space.high, repeats),
                        dtype=space.dtype, seed=copy.deepcopy(space.np_random))
    if isinstance(space, PlainDiscrete):
        return PlainMultiDiscrete(np.full((n,), space.n, dtype=space.dtype), dtype=space.dtype,
                             seed=copy.deepcopy(space.np_random),
                             start=np.full((n,), space.start, dtype=space.dtype))
    raise TypeError(f"batch_space: {type(space).__name__} is not a space of the grid envs")
