"""viznav: VizNav's worlds, reward terms and trained policies from Python.

An env made here is vnhost's env, not a copy of it: the same plugin ``.so`` files (the
shipped ones and any on ``VN_PLUGIN_PATH`` or a config's ``plugin_path``), params checked by
the same code with the same one-line errors (raised as :class:`viznav.Error`, a
``ValueError``), the same reward (Eq. 12) and, for a config, the same episode seeds and
worlds. Its API is Gymnasium's::

    import viznav
    env = viznav.make_from_config("configs/quickstart.yaml")
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

docs/python.md has the whole API.
"""
import json
import os

import numpy as np

# The shipped plugins lie beside the module: build/python/viznav -> build/lib/viznav/plugins
# in the build tree, <prefix>/lib/python3*/dist-packages/viznav -> <prefix>/lib/viznav/plugins
# installed. They are searched after the folders a user names on VN_PLUGIN_PATH.
_here = os.path.dirname(os.path.abspath(__file__))
for _shipped in (os.path.join(_here, "..", "..", "lib", "viznav", "plugins"),
                 os.path.join(_here, "..", "..", "..", "viznav", "plugins")):
    if os.path.isdir(_shipped):
        _path = [p for p in os.environ.get("VN_PLUGIN_PATH", "").split(":") if p]
        os.environ["VN_PLUGIN_PATH"] = ":".join(_path + [os.path.normpath(_shipped)])
        break

from . import _viznav  # noqa: E402  (after VN_PLUGIN_PATH is set)
from . import spaces  # noqa: E402
from ._viznav import Error  # noqa: E402

try:
    import gymnasium as _gym
    _EnvBase = _gym.Env
except ImportError:
    _gym = None
    _EnvBase = object

__all__ = ["Error", "Env", "make", "make_from_config", "load_policy", "make_agent", "resolved_config", "Rewards", "VectorEnv", "spaces"]


class Env(_EnvBase):
    """A VizNav env with its reward terms and step limit (Gymnasium's Env API).

    ``reset(seed=None, options=None)`` starts an episode: ``seed`` is the env's reset seed
    itself (vnhost hands every episode one), and later resets without a seed draw theirs
    from a generator seeded by it. ``options``: ``{"world": W}`` flies the world generated
    from seed W (envs with a world per episode: neighborhood, city); ``{"vnhost_episode":
    ("train" | "eval", i)}`` starts episode i (from 0) of the config's run exactly as vnhost
    does, its seed and its world.

    ``step(action)`` returns ``(obs, reward, terminated, truncated, info)``; ``info`` holds the
    env's signals by name, each reward term as ``r_<name>`` (the episodes.csv columns) and
    the step count. Truncation comes at the config's ``run.max_steps``. Actions outside the
    bounds are clipped to them; a wrong shape, a non-number or a NaN raises :class:`Error`.
    """

    metadata = {"render_modes": ["rgb_array"]}

    def __init__(self, session, render_mode=None):
        if render_mode not in (None, "rgb_array"):
            raise Error(f"render_mode must be None or 'rgb_array', not {render_mode!r}")
        self._session = session
        self._spec = session.spec
        self._rng = None
        self.render_mode = render_mode
        self.observation_space = spaces.observation_space(self._spec)
        self.action_space = spaces.action_space(self._spec)

    # What the env publishes and the config composes.
    @property
    def env_name(self):
        return self._session.env_name

    @property
    def feature_names(self):
        return list(self._spec["feature_names"])

    @property
    def action_names(self):
        return list(self._spec["action_names"])

    @property
    def signal_names(self):
        return list(self._spec["signal_names"])

    @property
    def reward_names(self):
        return list(self._session.reward_names)

    @property
    def max_episode_steps(self):
        return self._session.max_steps

    def vnhost_episode(self, mode, index):
        """vnhost's episode ``index`` (from 0) of this config's run, training (``"train"``) or
        evaluation (``"eval"``): ``(reset seed, world seed or None)``."""
        return self._session.vnhost_episode(mode, int(index))

    def reset(self, *, seed=None, options=None):
        return self._session.reset(*self._reset_args(seed, options))

    def _reset_args(self, seed, options):
        """What ``reset(seed=..., options=...)`` starts: (the episode's seed, its world or None)."""
        options = dict(options or {})
        unknown = set(options) - {"world", "vnhost_episode"}
        if unknown:
            raise Error(f"reset options are 'world' and 'vnhost_episode', not {sorted(unknown)}")
        world = options.get("world")
        if "vnhost_episode" in options:
            if seed is not None or world is not None:
                raise Error("options['vnhost_episode'] gives the episode's seed and world: leave seed and 'world' out")
            mode, index = options["vnhost_episode"]
            return self._session.vnhost_episode(mode, int(index))
        if seed is not None:
            seed = _seed(seed, "seed")
            self._rng = np.random.default_rng(seed)
        else:
            seed = self._next_seed()
        return seed, None if world is None else _seed(world, "options['world']")

    def _next_seed(self):
        """The seed of a reset without one: drawn from the generator the last seed started."""
        if self._rng is None:
            self._rng = np.random.default_rng()
        return int(self._rng.integers(0, 2**63))

    def step(self, action):
        return self._session.step(action)

    def render(self):
        """The camera's RGB frame of the last step (H×W×3 uint8), or None without a camera."""
        return self._session.render()

    def close(self):
        self._session.close()

    @property
    def unwrapped(self):
        return self

    def __repr__(self):
        return f"<viznav.Env {self.env_name}: obs {self.observation_space}, action {self.action_space}>"


def _seed(value, what):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)) or not 0 <= value < 2**64:
        raise Error(f"{what} must be an integer in [0, 2**64), not {value!r}")
    return int(value)


def _yaml(document):
    # JSON is YAML: the config's own reader checks it, with its own messages.
    try:
        return json.dumps(document, allow_nan=False)
    except (TypeError, ValueError) as e:
        raise Error(f"a param or reward term is not a plain number, string, bool, list or dict: {e}") from None


def make(env_name, *, rewards=None, max_episode_steps=None, plugin_path=None, render_mode=None, **params):
    """An env from any env plugin on the search path, its params as a config's ``env.params``.

    ``rewards``: a list of reward terms, each as in a config's ``rewards:`` list, e.g.
    ``[{"plugin": "collision", "params": {"rho": -100}}, {"plugin": "distance", "weight": 2}]``;
    without it the reward is the env's own ``reward`` signal (the ``env_reward`` term), and an
    env that publishes none asks for the list. ``max_episode_steps``: truncation (vnhost's
    ``run.max_steps``). ``plugin_path``: folders searched first, as a config's."""
    if not isinstance(env_name, str):
        raise Error(f"the env is named by a string (an env plugin's name or a .so path), not {env_name!r}")
    document = {"env": {"plugin": env_name, "params": params},
                "rewards": rewards if rewards is not None else [{"plugin": "env_reward"}]}
    if max_episode_steps is not None:
        document["run"] = {"max_steps": max_episode_steps}
    if plugin_path is not None:
        document["plugin_path"] = [os.fspath(p) for p in plugin_path]
    try:
        session = _viznav.Session.from_text(_yaml(document), f"viznav.make({env_name!r})", [])
    except Error as e:
        if rewards is None and "needs the signal 'reward'" in str(e):
            raise Error(f"env '{env_name}' publishes no reward of its own: give its reward terms, "
                        f"viznav.make({env_name!r}, rewards=[{{'plugin': 'collision'}}, ...]), "
                        "or make it from a config with viznav.make_from_config") from None
        raise
    return Env(session, render_mode)


def make_from_config(path, set=(), render_mode=None):
    """The env of an experiment config (or of a run folder, from its config.yaml), with the
    config's reward terms composed as vnhost composes them (Eq. 12) and its run.max_steps.
    ``set``: ``--set`` assignments, e.g. ``["env.params.images=false"]``."""
    if isinstance(set, str):
        set = [set]
    return Env(_viznav.Session.from_file(os.fspath(path), list(set)), render_mode)


def resolved_config(path, set=()):
    """An experiment config (or a run folder's) as vnhost resolves it, every default filled
    in, as a dict: what a Python trainer reads its hyperparameters from."""
    if isinstance(set, str):
        set = [set]
    return _viznav.resolved_config(os.fspath(path), list(set))


def load_policy(run_folder, set=()):
    """A vnhost run's trained agent (TD3, DDPG, ...) from its folder's config.yaml and
    checkpoint.bin, as a callable ``policy(obs) -> action``: the deterministic actor,
    computed in C++. ``policy.begin_episode(seed)`` starts an episode for agents with a
    per-episode state, and for runs that stack frames (``run.frame_stack``) the stack: call
    it at every reset."""
    if isinstance(set, str):
        set = [set]
    return _viznav.Policy(os.fspath(run_folder), list(set), "agent", True)


def make_agent(config, role="agent", set=()):
    """The agent plugin a config names, as vnhost builds it, untrained: for scripted agents
    (``pilot``, ``depth_pilot``), e.g. ``make_agent("configs/quickstart.yaml",
    "exploration.guide")``, the guide whose actions the config's ε-steps take. Called as
    :func:`load_policy`'s policy is."""
    if isinstance(set, str):
        set = [set]
    return _viznav.Policy(os.fspath(config), list(set), role, False)


class Rewards:
    """Reward terms on their own, for a world that is not a VizNav env.

    ``Rewards(["collided", "remaining_distance", ...], [{"plugin": "collision"}, ...])``:
    the terms as in a config's ``rewards:`` list, bound to the signals named.
    ``compute(now, before) -> (reward, {name: term})``, with ``now`` and ``before`` the
    signals' values (a sequence, or a dict by name); ``reset()`` at each episode's start."""

    def __init__(self, signal_names, rewards, plugin_path=None):
        self.signal_names = list(signal_names)
        document = {"rewards": rewards}
        if plugin_path is not None:
            document["plugin_path"] = [os.fspath(p) for p in plugin_path]
        self._terms = _viznav.Rewards(_yaml(document), self.signal_names)

    @property
    def names(self):
        return list(self._terms.names)

    def reset(self):
        self._terms.reset()

    def _values(self, signals):
        if isinstance(signals, dict):
            missing = [n for n in self.signal_names if n not in signals]
            if missing:
                raise Error(f"the signals have no {missing}")
            return [float(signals[n]) for n in self.signal_names]
        return [float(x) for x in signals]

    def compute(self, now, before):
        return self._terms.compute(self._values(now), self._values(before))


class VectorEnv:
    """``n`` envs stepped at once, each in a thread of its own, with Gymnasium's vector API
    and its auto-reset: the step that ends an episode returns the next episode's first
    observation, and the last one in ``infos["final_observation"][i]`` (with
    ``infos["final_info"][i]``; ``infos["_final_observation"]`` marks which envs ended).

    ``config_or_factory``: a config path (each env is ``make_from_config(path)``), or a
    function ``f(i) -> Env`` called in env i's own thread. ``reset(seed=s)`` seeds env i
    with ``s + i``; an ended episode's next one takes its seed as ``env.reset()`` would.
    Env 0 lives in the thread that makes the VectorEnv, which steps it while the others
    step theirs (in C++, the GIL released): use a VectorEnv from that thread (an
    asynchronous one, below, has a thread for every env).

    ``batch_size < n`` makes it asynchronous, as EnvPool's: ``async_reset()``, then
    ``recv()`` returns the first ``batch_size`` envs that are done (``infos["env_id"]``
    names them) and ``send(actions, env_id)`` hands them their next actions, while the other
    envs go on stepping. No env waits for a slower one: two envs on two cores give 1.78x one
    env's steps where ``step()``'s lockstep gives 1.65x. ``step()`` and ``reset()`` still
    step and reset every env at once."""

    def __init__(self, config_or_factory, n, *, batch_size=None):
        if not isinstance(n, (int, np.integer)) or isinstance(n, bool) or n < 1:
            raise Error(f"a VectorEnv holds n >= 1 envs, not {n!r}")
        if batch_size is None:
            batch_size = n
        if not isinstance(batch_size, (int, np.integer)) or isinstance(batch_size, bool) or not 1 <= batch_size <= n:
            raise Error(f"a VectorEnv's batch_size is from 1 to n ({n}), not {batch_size!r}")
        if callable(config_or_factory):
            factory = config_or_factory
        else:
            path = os.fspath(config_or_factory)
            factory = lambda i: make_from_config(path)  # noqa: E731

        def made(i):
            env = factory(i)
            if not isinstance(env, Env):
                raise Error(f"a VectorEnv's factory returns a viznav.Env, not {type(env).__name__}")
            return env

        self.num_envs = int(n)
        self.batch_size = int(batch_size)
        self._vector = _viznav.Vector(made, self.num_envs, self.batch_size)
        self.envs = list(self._vector.envs)
        self.single_observation_space = self.envs[0].observation_space
        self.single_action_space = self.envs[0].action_space
        self._next_seeds = None

    def reset(self, *, seed=None, options=None):
        seeds = [None] * self.num_envs if seed is None else [seed + i for i in range(self.num_envs)]
        out = self._vector.call(lambda i: self.envs[i].reset(seed=seeds[i], options=options))
        self._next_seeds = [env._next_seed() for env in self.envs]
        return _stack([o for o, _ in out]), _infos([i for _, i in out])

    def step(self, actions):
        if self._next_seeds is None:
            raise Error("step() before reset(): call reset() first")
        actions = self._actions(actions, self.num_envs, f"a VectorEnv of {self.num_envs} envs steps with")
        out = self._vector.step(actions, self._next_seeds)
        for i in np.flatnonzero(out[2] | out[3]):
            self._next_seeds[i] = self.envs[i]._next_seed()
        return out

    def async_reset(self, *, seed=None, options=None):
        """Every env starts an episode (env i with ``seed + i``), each in its thread; the first
        observations come from ``recv()``, reward 0. What was sent and not received is dropped."""
        starts = [env._reset_args(None if seed is None else seed + i, options) for i, env in enumerate(self.envs)]
        self._vector.start([s for s, _ in starts], [w for _, w in starts])
        self._next_seeds = [env._next_seed() for env in self.envs]

    def send(self, actions, env_id):
        """The envs ``env_id`` (as ``recv()`` named them) step with the rows of ``actions``."""
        if self._next_seeds is None:
            raise Error("send() before async_reset(): call async_reset() first")
        ids = np.asarray(env_id).reshape(-1)
        if ids.dtype.kind not in "iu" or (ids.size and not (0 <= ids.min() and ids.max() < self.num_envs)):
            raise Error(f"env_id names envs 0 to {self.num_envs - 1} by integers, not {env_id!r}")
        ids = [int(i) for i in ids]
        self._vector.send(self._actions(actions, len(ids), f"send() to {len(ids)} env(s) takes"), ids, [self._next_seeds[i] for i in ids])

    def recv(self):
        """``(obs, rewards, terminated, truncated, infos)`` of the first ``batch_size`` envs
        done, in the order they were done; ``infos["env_id"]`` names them."""
        out = self._vector.recv()
        ids = out[4]["env_id"]
        for k in np.flatnonzero(out[2] | out[3]):
            self._next_seeds[ids[k]] = self.envs[ids[k]]._next_seed()
        return out

    def _actions(self, actions, rows, what):
        actions = np.asarray(actions)
        if actions.shape != (rows,) + self.single_action_space.shape:
            raise Error(f"{what} one action per env, shape ({rows}, {self.single_action_space.shape[0]}), "
                        f"not {actions.shape}")
        return actions

    def close(self):
        self._vector.call(lambda i: self.envs[i].close())


def _stack(observations):
    if isinstance(observations[0], dict):
        return {k: np.stack([o[k] for o in observations]) for k in observations[0]}
    return np.stack(observations)


def _infos(infos):
    """Gymnasium's vector infos: each key an array over the envs, with a mask ``_key`` of the
    envs that have it."""
    n = len(infos)
    if all(info.keys() == infos[0].keys() for info in infos):  # a step where no episode ended
        out = {k: np.array([info[k] for info in infos]) for k in infos[0]}
        out.update({"_" + k: np.ones(n, bool) for k in infos[0]})
        return out
    keys = []
    for info in infos:
        keys += [k for k in info if k not in keys]
    out = {}
    for k in keys:
        have = np.array([k in info for info in infos])
        values = [info.get(k) for info in infos]
        numeric = have.all() and all(isinstance(v, (int, float, bool, np.number)) for v in values)
        out[k] = np.array(values) if numeric else np.array(values + [None], dtype=object)[:-1]
        out["_" + k] = have
    return out
