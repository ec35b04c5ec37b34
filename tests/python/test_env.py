"""viznav's env: Gymnasium's API over the env plugins, and one clear error for bad input."""
import math
import os
import pathlib

import numpy as np
import pytest

import viznav

# The test fixtures' plugins (tests/fixtures), as CTest names them or in the default build tree.
FIXTURES = pathlib.Path(os.environ.get("VN_FIXTURE_DIR", pathlib.Path(__file__).parents[2] / "build/test_fixtures"))


def test_pendulum_steps_with_its_own_reward_which_is_the_textbook_cost():
    env = viznav.make("pendulum", max_episode_steps=50)
    assert env.observation_space.shape == (3,) and env.observation_space.dtype == np.float32
    assert env.action_space.shape == (1,)
    assert float(env.action_space.low[0]) == -2.0 and float(env.action_space.high[0]) == 2.0
    assert env.reward_names == ["env_reward"]
    obs, info = env.reset(seed=7)
    assert obs.dtype == np.float32 and obs.shape == (3,)
    assert info["seed"] == 7 and info["step"] == 0
    u = 1.5
    theta, theta_dot = info["theta"], info["theta_dot"]
    obs, reward, terminated, truncated, info = env.step(np.array([u], dtype=np.float32))
    # Gymnasium's Pendulum-v1 cost of the state before the step: θ² + 0.1 θ̇² + 0.001 u², θ in [-π, π).
    angle = (theta + math.pi) % (2 * math.pi) - math.pi
    assert reward == pytest.approx(-(angle**2 + 0.1 * theta_dot**2 + 0.001 * u**2), rel=1e-9)
    assert info["r_env_reward"] == reward and info["step"] == 1
    assert not terminated and not truncated
    assert np.allclose(obs, [math.cos(info["theta"]), math.sin(info["theta"]), info["theta_dot"]], atol=1e-6)


def test_the_same_seed_gives_the_same_episode_and_later_resets_follow_it():
    env = viznav.make("pendulum")
    first = [env.reset(seed=11)[0]] + [env.reset()[0] for _ in range(3)]
    again = [env.reset(seed=11)[0]] + [env.reset()[0] for _ in range(3)]
    assert all(np.array_equal(a, b) for a, b in zip(first, again))
    assert not np.array_equal(first[0], first[1])
    assert not np.array_equal(env.reset(seed=12)[0], first[0])


def test_an_episode_is_truncated_at_max_steps_and_then_wants_a_reset():
    env = viznav.make("pendulum", max_episode_steps=3)
    env.reset(seed=1)
    ends = [env.step([0.0])[2:4] for _ in range(3)]
    assert ends == [(False, False), (False, False), (False, True)]
    with pytest.raises(viznav.Error, match=r"after the episode ended .* call env.reset\(\) first"):
        env.step([0.0])
    env.reset()
    env.step([0.0])


def test_a_step_before_any_reset_is_refused():
    with pytest.raises(viznav.Error, match=r"before reset\(\)"):
        viznav.make("pendulum").step([0.0])


@pytest.mark.parametrize("action, message", [
    (np.zeros(3), r"the action must have shape \(1,\), not \(3,\)"),
    (np.zeros((1, 1)), r"must have shape \(1,\), not \(1, 1\)"),
    ("left", r"the action must be numbers, not dtype <U4"),
    (None, r"the action must be numbers, not dtype object"),
    (np.array([np.nan]), r"the action's torque \(entry 0\) is NaN"),
    (np.array([np.inf]), r"the action's torque \(entry 0\) is infinite"),
])
def test_a_bad_action_raises_one_clear_error_and_the_env_goes_on(action, message):
    env = viznav.make("pendulum")
    env.reset(seed=1)
    with pytest.raises(viznav.Error, match=message):
        env.step(action)
    env.step(np.array([0.5]))  # the episode is as it was


def test_an_action_outside_the_bounds_is_clipped_to_them():
    a, b = viznav.make("pendulum"), viznav.make("pendulum")
    a.reset(seed=2), b.reset(seed=2)
    assert a.step(np.array([9.0]))[1] == b.step(np.array([2.0]))[1]


def test_errors_are_value_errors_naming_what_and_where():
    assert issubclass(viznav.Error, ValueError)
    with pytest.raises(viznav.Error, match=r"no env plugin named 'pendulm'.*did you mean 'pendulum'"):
        viznav.make("pendulm")
    with pytest.raises(viznav.Error, match=r"unknown parameter 'lenght' at env.params.lenght for env 'pendulum'"):
        viznav.make("pendulum", lenght=1.0)
    with pytest.raises(viznav.Error, match=r"env.params.max_torque"):
        viznav.make("pendulum", max_torque="strong")
    with pytest.raises(viznav.Error, match=r"env 'neighborhood' publishes no reward of its own: give its reward terms"):
        viznav.make("neighborhood", images=False)
    with pytest.raises(viznav.Error, match=r"reward term 'collision' needs the signal 'collided'"):
        viznav.make("pendulum", rewards=[{"plugin": "collision"}])
    with pytest.raises(viznav.Error, match=r"not a plain number"):
        viznav.make("pendulum", max_torque=object())
    with pytest.raises(viznav.Error, match=r"reset options are 'world' and 'vnhost_episode'"):
        viznav.make("pendulum").reset(options={"wrold": 3})
    with pytest.raises(viznav.Error, match=r"seed must be an integer"):
        viznav.make("pendulum").reset(seed=-1)
    with pytest.raises(viznav.Error, match=r"env 'pendulum' has one world"):
        viznav.make("pendulum").reset(seed=1, options={"world": 3})


def test_a_config_that_does_not_exist_or_does_not_parse_is_named(tmp_path):
    with pytest.raises(viznav.Error, match=r"nowhere.yaml"):
        viznav.make_from_config(tmp_path / "nowhere.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("env: {plugin: pendulum\n")
    with pytest.raises(viznav.Error, match=r"bad.yaml:"):
        viznav.make_from_config(bad)


def test_the_neighbourhood_from_its_config_shows_rgb_depth_and_features(source):
    env = viznav.make_from_config(source / "configs/vision/neighborhood.yaml")
    space = env.observation_space
    assert space["rgb"].shape == (64, 64, 3) and space["rgb"].dtype == np.uint8
    assert space["depth"].shape == (64, 64) and space["depth"].dtype == np.float32
    obs, info = env.reset(options={"world": 100001}, seed=5)
    assert obs["rgb"].shape == (64, 64, 3) and obs["rgb"].dtype == np.uint8
    assert obs["depth"].dtype == np.float32 and 0 <= obs["depth"].min() and obs["depth"].max() <= 100
    assert obs["features"].shape == (len(env.feature_names),) and info["world"] == 100001
    assert obs["rgb"].std() > 5  # a picture, not a blank frame
    assert np.array_equal(env.render(), obs["rgb"])
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    # Eq. (12): the reward is the weighted sum of the terms, summed in the config's order.
    weights = [1, 1, 1, 0, 1]  # configs/learnable/common.yaml: collision, distance, orientation, time_step 0, progress
    total = 0.0
    for w, name in zip(weights, env.reward_names):
        total += w * info["r_" + name]
    assert reward == total
    for name in env.signal_names:
        assert name in info


def test_a_closed_env_says_so():
    env = viznav.make("pendulum")
    env.close()
    with pytest.raises(viznav.Error, match=r"closed"):
        env.reset(seed=1)


def test_the_quickstarts_guide_from_python_reaches_the_destination(source):
    # The blind pilot under the quickstart's 12 m ceiling arrives in every world-1 flight
    # (docs/results.md, the scripted pilot): its features reach it from Python intact.
    config = source / "configs/quickstart.yaml"
    guide = viznav.make_agent(config, "exploration.guide")
    assert guide.agent == "pilot"
    env = viznav.make_from_config(config)
    for i in range(3):
        obs, _ = env.reset(options={"vnhost_episode": ("eval", i)})
        guide.begin_episode(i)
        terminated = truncated = False
        while not (terminated or truncated):
            obs, _, terminated, truncated, info = env.step(guide(obs))
        assert info["reached"] == 1 and info["collided"] == 0
    with pytest.raises(viznav.Error, match=r"role is 'agent' or 'exploration.guide'"):
        viznav.make_agent(config, "critic")


def test_an_out_of_tree_env_plugin_by_its_path_or_its_folder():
    # tests/fixtures/counter_env.cpp: the feature and the reward signal are the step count.
    for env in (viznav.make(str(FIXTURES / "env_counter.so"), terminate_at=3),
                viznav.make("counter", plugin_path=[FIXTURES], terminate_at=3)):
        obs, _ = env.reset(seed=1)
        steps = [env.step([0.0]) for _ in range(3)]
        assert [s[1] for s in steps] == [1.0, 2.0, 3.0]
        assert [bool(s[2]) for s in steps] == [False, False, True]
        assert steps[-1][0][0] == 3.0


def test_a_plugin_whose_global_object_throws_is_refused_and_python_goes_on():
    # The interpreter may have threads (NumPy's BLAS pool): the loader's probe is spawned, not
    # forked, so it runs there too, and the exception never reaches dlopen in this process.
    with pytest.raises(viznav.Error, match=r"agent_throws_when_loaded.so: the plugin's global objects throw"):
        viznav.make(str(FIXTURES / "throwing" / "agent_throws_when_loaded.so"))
    assert viznav.make("pendulum").reset(seed=1)[0].shape == (3,)
