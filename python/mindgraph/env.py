"""An architecture's world as a Gymnasium environment (GridEnv) and a vector of them stepped
in C++ (GridVectorEnv). docs/python.md, "The grid world as an environment" and "Any
architecture as an environment".

They subclass gymnasium.Env / gymnasium.vector.VectorEnv when gymnasium can be imported, else
mindgraph._compat's equivalents (same attributes and semantics): np_random, np_random_seed,
unwrapped, spec (None), metadata (render_modes, render_fps; autoreset_mode for the vector env),
render_mode, close(), the with-statement.

obs: the architecture's feature vector, float32 by default (each feature rounded to nearest),
float64 with dtype=np.float64 (the bits the features memory holds: for bit-exact work); the
observation space is a Box with the features' true bounds (computed from the world by the C++
core). reward: R1 (M1 files) or R2 = R1 + liking (M2 files), a float. terminated: a need at its
minimum (death); truncated: the protocol's step limit (run.max_steps). info: energy, position
(x, y), station (index, -1 outside), step.
Actions: 0 Stop, 1 Up (y + 1), 2 Down, 3 Left, 4 Right; anything action_space.contains() refuses
raises: TypeError for a non-integer (2.7, 2.0, "2", None), ValueError outside 0..4.
"""
import numpy as np

from . import _mindgraph, spaces
from ._compat import AutoresetMode, Env, HAVE_GYMNASIUM, VectorEnv, check_seed, np_random

ACTIONS = ("Stop", "Up", "Down", "Left", "Right")
RENDER_MODES = ["ansi", "rgb_array"]
RENDER_FPS = 4
CELL_PIXELS = 16  # rgb_array: one grid cell (and the wall around the grid) is 16 x 16 pixels

__all__ = ["ACTIONS", "AutoresetMode", "GridEnv", "GridVectorEnv", "HAVE_GYMNASIUM"]


def _architecture(architecture_or_path, overrides=None):
    if isinstance(architecture_or_path, _mindgraph.Architecture):
        if overrides:
            raise ValueError(
                "overrides apply when loading: pass a path, or mg.load(path, overrides)")
        return architecture_or_path
    return _mindgraph._load(str(architecture_or_path), overrides)


def _obs_dtype(dtype):
    d = np.dtype(dtype)
    if d not in (np.dtype(np.float32), np.dtype(np.float64)):
        raise ValueError(f"dtype must be np.float32 (the default) or np.float64, got {d}")
    return d


def _obs_space(model, dtype):
    # The bounds in the space's dtype: float32(x) is monotone in x, so every float32
    # observation lies within the float32-rounded bounds of the float64 features.
    low = np.asarray(model["low"], dtype=np.float64).astype(dtype)
    high = np.asarray(model["high"], dtype=np.float64).astype(dtype)
    return spaces.box(low, high, (model["features"],), dtype)


def _render_mode(cls, render_mode):
    if render_mode is not None and render_mode not in cls.metadata["render_modes"]:
        raise ValueError(f"render_mode {render_mode!r} is not supported: {cls.__name__} renders "
                         f"{cls.metadata['render_modes']} or None (no rendering)")
    return render_mode


def _check_action(action, space, names=ACTIONS):
    """The action as an int, or TypeError (not an integer) / ValueError (out of range), with
    the value and the valid range."""
    if space.contains(action):
        return int(action)
    n = int(space.n)
    listed = ": " + ", ".join(f"{i} {a}" for i, a in enumerate(names)) if names else ""
    valid = f"an integer in 0..{n - 1} (Discrete({n}){listed})"
    integral = isinstance(action, int) or (
        isinstance(action, (np.generic, np.ndarray)) and np.issubdtype(action.dtype, np.integer)
        and action.shape == ())
    if not integral:
        raise TypeError(f"action {action!r} ({type(action).__name__}) is not an integer: "
                        f"expected {valid}")
    raise ValueError(f"action {int(action)} is outside 0..{n - 1}: expected {valid}")


def _memory_name(value, what):
    if value is None:
        return None
    if not isinstance(value, str):
        raise TypeError(f"{what} must be a memory's name (str) or None, got {value!r}")
    return value


def _cores(arch, reward, observation, world):
    """(use the grid core?, reward memory, observation memory): the grid core for M1/M2
    files read with their own reward and features; any other architecture, or other
    memories, run the architecture's mind (mind_env_core.hpp)."""
    reward = _memory_name(reward, "reward")
    observation = _memory_name(observation, "observation")
    if world is not None:  # the names are checked by the mind's core, over that world
        return False, reward, observation
    return _mindgraph._grid_core_fits(arch, reward, observation)


def _setup(env, model, render_mode, kind):
    """What GridEnv and GridVectorEnv read off the core's model."""
    env.model = model
    if not env._fast:  # the names the mind's core resolved (defaults filled in)
        env.reward_memory, env.observation_memory = model["reward_memory"], model["observation"]
    env.world_kind = model["world"]
    env.action_names = ACTIONS if env.world_kind == "grid" else None
    env._cells = _cells(model) if env.world_kind == "grid" else None
    if render_mode is not None and env._cells is None:
        raise ValueError(f"render_mode {render_mode!r}: {kind} renders the grid only; this "
                         "architecture's world is not the grid (render_mode=None)")
    env.feature_names = model["feature_names"]
    env.max_steps = model["max_steps"]
    env.reward_kind = model["reward"] if env._fast else "memory:" + env.reward_memory
    env.needs = list(model["needs"])
    env.places = list(model["places"])


def _reset_options(options, allowed):
    if not options:
        return {}, None, None
    options = dict(options)
    unknown = sorted(set(options) - set(allowed))
    if unknown:
        raise ValueError(f"unknown reset option(s) {unknown}: the options are {sorted(allowed)}")
    start, levels = options.get("start"), options.get("levels")
    if levels is not None and start is None:
        raise ValueError("options 'levels' needs 'start' (x, y)")
    if start is not None:
        if len(start) != 2:
            raise ValueError(f"options 'start' must be a cell (x, y), got {start!r}")
        start = (int(start[0]), int(start[1]))
    if levels is not None:
        levels = [float(v) for v in levels]
    return options, start, levels


def _station_colors(n):
    palette = [(66, 133, 244), (219, 68, 55), (244, 180, 0), (15, 157, 88), (171, 71, 188),
               (0, 172, 193), (255, 112, 67), (158, 157, 36)]
    return [palette[i % len(palette)] for i in range(n)]


def _cells(model):
    """The grid as station indices per cell, [y][x] (-1 empty; the first station wins, as
    grid::station_at)."""
    cells = np.full((model["height"], model["width"]), -1, dtype=np.int64)
    for j in reversed(range(len(model["stations"]))):
        s = model["stations"][j]
        cells[max(s["y0"], 0):s["y0"] + s["height"], max(s["x0"], 0):s["x0"] + s["width"]] = j
    return cells


def render_ansi(model, cells, info):
    """The grid as text, y = height - 1 on top (Up is y + 1): '#' walls around it, '.' empty
    cells, the station's letter on its cells, '@' the agent; then the step, the energy and
    the station the agent is in."""
    x, y = (int(v) for v in info["position"])
    names = [s["name"] for s in model["stations"]]
    wall = "#" * (model["width"] + 2)
    rows = [wall]
    for yy in reversed(range(model["height"])):
        line = []
        for xx in range(model["width"]):
            j = cells[yy, xx]
            line.append("@" if (xx, yy) == (x, y) else (names[j][:1] or "?") if j >= 0 else ".")
        rows.append("#" + "".join(line) + "#")
    rows.append(wall)
    station = int(info["station"])
    rows.append(f"step {int(info['step'])}  energy {float(info['energy']):g}  at ({x}, {y})  "
                f"station {names[station] if station >= 0 else '-'}")
    return "\n".join(rows) + "\n"


def render_rgb(model, cells, info):
    """The same as an image: (height + 2) * 16 rows, (width + 2) * 16 columns, 3 uint8
    channels; dark grey walls, light grey floor, one colour per station, the agent a black
    square inside its cell."""
    h, w, c = model["height"], model["width"], CELL_PIXELS
    colors = np.array([(235, 235, 235)] + _station_colors(len(model["stations"])), dtype=np.uint8)
    grid = np.empty((h + 2, w + 2, 3), dtype=np.uint8)
    grid[:] = (64, 64, 64)
    grid[1:-1, 1:-1] = colors[cells[::-1] + 1]  # row 0 of the image is y = height - 1
    img = np.repeat(np.repeat(grid, c, axis=0), c, axis=1)
    x, y = (int(v) for v in info["position"])
    r0, c0 = (h - y) * c, (x + 1) * c
    img[r0 + 3:r0 + c - 3, c0 + 3:c0 + c - 3] = (0, 0, 0)
    return img


class GridEnv(Env):
    """One world of an architecture: a gymnasium.Env.

    GridEnv(architecture_or_path, seed=None, overrides=None, *, render_mode=None,
            dtype=np.float32, reward=None, observation=None, world=None)

    M1/M2 files (with their own reward and features) are computed by the grid core; any
    other architecture with a world (two drives, mood, a World-interface world, world= an
    mg.GymWorld), or reward=/observation= naming other memories, runs the architecture's
    own mind, its selection and learning off (docs/python.md, "Any architecture as an
    environment"). reward: a double/int memory (default: run.bindings.reward);
    observation: a vector/double/int memory (default: the learner's features); an unknown
    name is a ValueError listing the memories there are.
    reset(*, seed=None, options=None) -> (obs, info);
    step(action) -> (obs, reward, terminated, truncated, info); render(); close().

    seed seeds the env's stream at construction (run.seed of the file when None);
    reset(seed=s) restarts it from s, reset() goes on with it. The world's randomness (the
    start, slips) is drawn from that stream, the CLI's generator, so that a run is the CLI's
    bit for bit; np_random (a numpy Generator) is seeded from the same seeds as
    gymnasium.utils.seeding.np_random does, for code that expects one.

    options: {"start": (x, y)} places the agent (needs at homeostasis), optionally with
    {"levels": [energy]} (within the need's [min, max]); without it, reset draws the start
    from the stream exactly as the run protocol does (grid::reset: energy, then x, then y)."""

    metadata = {"render_modes": RENDER_MODES, "render_fps": RENDER_FPS}

    def __init__(self, architecture_or_path, seed=None, overrides=None, *, render_mode=None,
                 dtype=np.float32, reward=None, observation=None, world=None):
        self.architecture = _architecture(architecture_or_path, overrides)
        self.render_mode = _render_mode(type(self), render_mode)
        self.dtype = _obs_dtype(dtype)
        seed = check_seed(self.architecture.run["seed"] if seed is None else seed)
        self._fast, self.reward_memory, self.observation_memory = _cores(
            self.architecture, reward, observation, world)
        f32 = self.dtype == np.float32
        if self._fast:
            self._core = _mindgraph._GridEnvCore(self.architecture, seed, f32)
        else:
            self._core = _mindgraph._MindEnvCore(self.architecture, seed, f32, world, reward,
                                                 observation)
        self._np_random, self._np_random_seed = np_random(seed)
        _setup(self, self._core.model(), render_mode, type(self).__name__)
        self.observation_space = _obs_space(self.model, self.dtype)
        self.action_space = spaces.discrete(self.model["actions"])
        self._n_actions = self.model["actions"]
        self._started = False

    def reset(self, *, seed=None, options=None):
        seed = check_seed(seed)
        super().reset(seed=seed)
        _, start, levels = _reset_options(options, ("start", "levels"))
        obs = self._core.reset(seed, start, levels)
        self._started = True
        return obs, self._core.info()

    def step(self, action):
        if type(action) is not int or not 0 <= action < self._n_actions:  # off the common path
            action = _check_action(action, self.action_space, self.action_names)
        obs, reward, terminated, truncated = self._core.step(action)
        return obs, reward, terminated, truncated, self._core.info()

    def render(self):
        """render_mode "ansi": the grid as text (str); "rgb_array": an image, an
        (H, W, 3) uint8 array; None: nothing (returns None)."""
        if self.render_mode is None:
            return None
        if not self._started:
            raise ValueError("call reset() before render()")
        info = self._core.info()
        if self.render_mode == "ansi":
            return render_ansi(self.model, self._cells, info)
        return render_rgb(self.model, self._cells, info)

    def close(self):
        pass


def _vector_seeds(seed, n):
    """Gymnasium's vector seeding: None (no row reseeded), an int s (row i gets s + i) or a
    sequence of n ints or Nones (row i gets seed[i]; None: its stream goes on)."""
    if seed is None:
        return []
    if isinstance(seed, (list, tuple, np.ndarray)):
        seeds = list(seed)
        if len(seeds) != n:
            raise ValueError(f"If seeds are passed as a list the length must match num_envs={n} "
                             f"but got length={len(seeds)}.")
        return [check_seed(s, f"seed[{i}]") for i, s in enumerate(seeds)]
    s = check_seed(seed)
    if s + n > 2**64:
        raise ValueError(f"seed {s} + row index exceeds 2**64 - 1 for {n} rows")
    return [s + i for i in range(n)]


class GridVectorEnv(VectorEnv):
    """num_envs grid worlds stepped inside C++ per call: a gymnasium.vector.VectorEnv.

    GridVectorEnv(architecture_or_path, num_envs, seed=None, overrides=None, *,
                  render_mode=None, dtype=np.float32, threads=None, reward=None,
                  observation=None)
    Row i behaves as GridEnv(..., seed=seed + i). threads: the rows are stepped in that many
    contiguous blocks at once, on a pool of threads made with the env (None: the hardware's
    threads, at most one per 256 rows; self.threads says how many); every thread count gives
    the same bytes. Architectures the grid core does not compute run one mind per row, on the
    calling thread (threads is then 1). reset(*, seed=None, options=None) ->
    (obs[N, F], info); step(actions[N]) -> (obs[N, F], reward[N], terminated[N],
    truncated[N], info). info: energy[N], position[N, 2], station[N], step[N], and for each
    key k a boolean mask info["_k"] (True for the rows that report it: every row after
    step(), the rows reset after reset()).

    reset seed: None (every row goes on with its stream), an int s (row i restarts from
    s + i), or a list of num_envs ints or Nones (row i from seed[i], None: goes on).
    reset options: "reset_mask" (a bool array of num_envs: reset only those rows, the others
    keep their episode; Gymnasium 1.x's SyncVectorEnv option), "start" (x, y) and "levels"
    [energy], as GridEnv's, for every row reset.

    Auto-reset is Gymnasium's next-step mode (metadata["autoreset_mode"] is
    AutoresetMode.NEXT_STEP): when row i ends (terminated or truncated) at one step, the next
    step() resets row i instead of stepping it, ignores its action, and returns the new
    episode's first obs with reward 0, terminated and truncated False. The arrays returned
    are new at each call."""

    metadata = {"render_modes": RENDER_MODES, "render_fps": RENDER_FPS,
                "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, architecture_or_path, num_envs, seed=None, overrides=None, *,
                 render_mode=None, dtype=np.float32, threads=None, reward=None,
                 observation=None):
        self.architecture = _architecture(architecture_or_path, overrides)
        self.render_mode = _render_mode(type(self), render_mode)
        self.dtype = _obs_dtype(dtype)
        self.num_envs = int(num_envs)
        if self.num_envs <= 0:
            raise ValueError(f"num_envs must be >= 1, got {num_envs}")
        seed = check_seed(self.architecture.run["seed"] if seed is None else seed)
        _vector_seeds(seed, self.num_envs)  # the rows' seeds fit the stream's 64 bits
        if threads is not None:
            if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)):
                raise TypeError(f"threads must be an integer >= 1 or None, got {threads!r}")
            if threads < 1:
                raise ValueError(f"threads must be >= 1 (or None: the default), got {threads}")
            threads = int(threads)
        self._fast, self.reward_memory, self.observation_memory = _cores(
            self.architecture, reward, observation, None)
        f32 = self.dtype == np.float32
        if self._fast:
            self._core = _mindgraph._GridVectorCore(self.architecture, self.num_envs, seed, f32,
                                                    threads)
        else:  # one mind per row, stepped on the calling thread (their codelets may be Python)
            self._core = _mindgraph._MindVectorCore(self.architecture, self.num_envs, seed, f32,
                                                    reward, observation)
        self.threads = self._core.threads
        self._np_random, self._np_random_seed = np_random(seed)
        _setup(self, self._core.model(), render_mode, type(self).__name__)
        self.single_observation_space = _obs_space(self.model, self.dtype)
        self.single_action_space = spaces.discrete(self.model["actions"])
        self.observation_space = spaces.batch_space(self.single_observation_space, self.num_envs)
        self.action_space = spaces.batch_space(self.single_action_space, self.num_envs)
        self._started = False

    def reset(self, *, seed=None, options=None):
        seeds = _vector_seeds(seed, self.num_envs)
        if isinstance(seed, (list, tuple, np.ndarray)):
            given = [s for s in seeds if s is not None]
            if given:
                ss = np.random.SeedSequence(given)
                self._np_random = np.random.Generator(np.random.PCG64(ss))
                self._np_random_seed = ss.entropy
        elif seed is not None:
            super().reset(seed=seeds[0])
        options, start, levels = _reset_options(options, ("reset_mask", "start", "levels"))
        mask = options.get("reset_mask")
        if mask is not None:
            if not isinstance(mask, np.ndarray):
                raise TypeError(f"`options['reset_mask']` must be a numpy array, got {type(mask)}")
            if mask.shape != (self.num_envs,):
                raise ValueError(f"`options['reset_mask']` must have shape `({self.num_envs},)`, "
                                 f"got {mask.shape}")
            if mask.dtype != np.bool_:
                raise TypeError(
                    f"`options['reset_mask']` must have `dtype=np.bool_`, got {mask.dtype}")
            if not np.any(mask):
                raise ValueError("`options['reset_mask']` must contain a boolean array with at "
                                 f"least one True value, got reset_mask={mask}")
            if not self._started:
                raise ValueError("the first reset() resets every row: no reset_mask")
        obs = self._core.reset(seeds, [] if mask is None else mask.tolist(), start, levels)
        self._started = True
        return obs, self._info(np.ones(self.num_envs, dtype=np.bool_) if mask is None else mask)

    def step(self, actions):
        a = np.asarray(actions)
        if a.dtype.kind not in "iu":
            raise TypeError(f"actions must be integers in 0..{self.model['actions'] - 1}, one per "
                            f"env (shape ({self.num_envs},)); got dtype {a.dtype}: {a!r}")
        if self._fast:  # the grid core fills info and its masks while it steps
            return self._core.step(a.astype(np.int64, copy=False))
        obs, reward, terminated, truncated = self._core.step(a.astype(np.int64, copy=False))
        return obs, reward, terminated, truncated, self._info(None)

    def _info(self, mask):
        info = self._core.info()
        for key in list(info):
            info["_" + key] = (np.ones(self.num_envs, dtype=np.bool_) if mask is None
                               else mask.copy())
        return info

    def render(self):
        """A tuple of num_envs frames (render_mode "ansi": str, "rgb_array": (H, W, 3)
        uint8 arrays), or None when render_mode is None."""
        if self.render_mode is None:
            return None
        if not self._started:
            raise ValueError("call reset() before render()")
        info = self._core.info()
        draw = render_ansi if self.render_mode == "ansi" else render_rgb
        return tuple(draw(self.model, self._cells,
                          {k: v[i] for k, v in info.items()}) for i in range(self.num_envs))
