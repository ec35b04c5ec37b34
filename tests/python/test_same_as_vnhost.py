"""Same config, same seed, same actions, same numbers: an episode stepped from Python with a
vnhost run's trained policy equals the episode `vnhost eval` flies, to the last bit."""
import math

import numpy as np
import pytest

import viznav
from conftest import read_csv, read_json, vnhost

CASES = {
    # TD3 and DDPG on the pendulum, trained long enough to learn something (1,000 steps, 800 updates).
    "pendulum_td3": ("configs/pendulum.yaml", ["agent.plugin=td3", "run.episodes=5", "run.learn_start=200",
                                                "run.eval_episodes=1", "run.checkpoint_every=0"], 3),
    "pendulum_ddpg": ("configs/pendulum.yaml", ["agent.plugin=ddpg", "run.episodes=5", "run.learn_start=200",
                                                 "run.eval_episodes=1", "run.checkpoint_every=0"], 3),
    # TD3 on RGB + depth in the vision benchmark's held-out worlds: an untrained actor, which
    # flies somewhere (no learning: learn_start above the steps of one episode).
    "neighborhood": ("configs/vision/neighborhood.yaml", ["run.episodes=1", "run.learn_start=1000",
                                                          "run.eval_every=0", "run.eval_episodes=1",
                                                          "run.trajectories=0"], 3),
    # The same with three frames stacked (run.frame_stack): the policy keeps the stack, and
    # begin_episode restarts it, as the training loop does at every reset.
    "neighborhood_stacked": ("configs/vision/neighborhood.yaml", ["run.episodes=1", "run.learn_start=1000",
                                                                  "run.eval_every=0", "run.eval_episodes=1",
                                                                  "run.trajectories=0", "run.frame_stack=3"], 3),
}


@pytest.fixture(scope="module", params=sorted(CASES))
def trained(request, tmp_path_factory, source):
    config, sets, episodes = CASES[request.param]
    run = tmp_path_factory.mktemp(request.param) / "run"
    args = ["run", source / config, "--out", run]
    for s in sets:
        args += ["--set", s]
    vnhost(*args)
    vnhost("eval", run, "--checkpoint", run, "--episodes", episodes)
    return run, episodes


def test_an_episode_from_python_equals_vnhost_eval_to_the_last_bit(trained):
    run, episodes = trained
    policy = viznav.load_policy(run)
    assert policy.agent == ("ddpg" if "ddpg" in str(run) else "td3")
    env = viznav.make_from_config(run)
    rows = read_csv(run / "evaluation" / "eval.csv")
    returns = []
    for i in range(episodes):
        obs, info = env.reset(options={"vnhost_episode": ("eval", i)})
        policy.begin_episode(i)  # TD3's and DDPG's actors are deterministic: the seed is unused
        total, terms, steps = 0.0, {n: 0.0 for n in env.reward_names}, 0
        while True:
            obs, reward, terminated, truncated, info = env.step(policy(obs))
            total += reward
            for n in terms:
                terms[n] += info["r_" + n]
            steps += 1
            if terminated or truncated:
                break
        returns.append(total)
        row = rows[i]
        assert int(row["steps"]) == steps
        assert row["return"] == format(total, ".9g")  # eval.csv's precision: {:.9g}
        for n, value in terms.items():
            assert row["r_" + n] == format(value, ".9g"), n
        assert int(row["success"]) == int(info.get("reached", 0) != 0)
        assert int(row["collided"]) == int(info.get("collided", 0) != 0)
    # eval.json keeps the mean at full precision: the same sum, in the same order, bit for bit.
    mean = sum(returns) / len(returns)
    assert read_json(run / "evaluation" / "eval.json")["return_mean"] == mean
    assert math.isfinite(mean)


def test_a_policy_says_what_it_was_given_wrong(trained):
    run, _ = trained
    policy = viznav.load_policy(run)
    env = viznav.make_from_config(run)
    obs, _ = env.reset(seed=1)
    if isinstance(obs, dict):
        with pytest.raises(viznav.Error, match=r"obs\['rgb'\] must be uint8, not dtype float32"):
            policy(dict(obs, rgb=obs["rgb"].astype(np.float32)))
        with pytest.raises(viznav.Error, match=r"the observation has no 'depth'"):
            policy({k: v for k, v in obs.items() if k != "depth"})
        with pytest.raises(viznav.Error, match=r"must be a dict"):
            policy(obs["features"])
    else:
        with pytest.raises(viznav.Error, match=r"the observation must have shape \(3,\), not \(4,\)"):
            policy(np.zeros(4))
    action = policy(obs)
    assert action.dtype == np.float32 and env.action_space.contains(action)


def test_a_folder_without_a_run_is_named(tmp_path):
    with pytest.raises(viznav.Error, match=r"config.yaml"):
        viznav.load_policy(tmp_path)
