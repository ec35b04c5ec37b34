"""The observation and action spaces of a viznav env.

``gymnasium.spaces.Box`` and ``Dict`` when gymnasium imports, so that Gymnasium's and
Stable-Baselines3's checks accept the env; otherwise these small stand-ins with the same
attributes and methods (``shape``, ``dtype``, ``low``, ``high``, ``sample()``,
``contains()``, ``seed()``), so the module stands without it.
"""
import numpy as np

try:
    import gymnasium.spaces as _gym_spaces
except ImportError:  # gymnasium is not a Debian package: viznav stands without it
    _gym_spaces = None


class _Box:
    """Values of one dtype and shape within [low, high] (inclusive)."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.dtype = np.dtype(dtype)
        shape = tuple(shape) if shape is not None else np.shape(low)
        self.shape = shape
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), shape).copy()
        self.np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        if self.dtype.kind in "ui":
            return self.np_random.integers(self.low, self.high, endpoint=True, dtype=self.dtype)
        low = np.where(np.isfinite(self.low), self.low, -1e6)
        high = np.where(np.isfinite(self.high), self.high, 1e6)
        return self.np_random.uniform(low, high).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class _Dict:
    """A dict of named spaces, as the observation of an env with images."""

    def __init__(self, spaces, seed=None):
        self.spaces = dict(spaces)
        self.shape = None
        self.dtype = None
        self.seed(seed)

    def seed(self, seed=None):
        for i, space in enumerate(self.spaces.values()):
            space.seed(None if seed is None else seed + i)
        return [seed]

    def sample(self):
        return {k: s.sample() for k, s in self.spaces.items()}

    def contains(self, x):
        return (isinstance(x, dict) and x.keys() == self.spaces.keys()
                and all(s.contains(x[k]) for k, s in self.spaces.items()))

    __contains__ = contains

    def __getitem__(self, key):
        return self.spaces[key]

    def keys(self):
        return self.spaces.keys()

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k}: {s}" for k, s in self.spaces.items()) + ")"


Box = _gym_spaces.Box if _gym_spaces else _Box
Dict = _gym_spaces.Dict if _gym_spaces else _Dict


def observation_space(spec):
    """The space of an env's observation, from its spec: the features alone when it has no
    images, else a Dict of features, rgb (uint8 H×W×3) and depth (float32 H×W, metres)."""
    n = len(spec["feature_names"])
    features = Box(-np.inf, np.inf, shape=(n,), dtype=np.float32)
    if spec["rgb"] is None and spec["depth"] is None:
        return features
    parts = {"features": features}
    if spec["rgb"] is not None:
        parts["rgb"] = Box(0, 255, shape=tuple(spec["rgb"]), dtype=np.uint8)
    if spec["depth"] is not None:
        parts["depth"] = Box(0, spec["depth_max"], shape=tuple(spec["depth"]), dtype=np.float32)
    return Dict(parts)


def action_space(spec):
    """The space of an env's action: Eq. (7)'s bounds, float32."""
    return Box(spec["action_low"], spec["action_high"], dtype=np.float32)
