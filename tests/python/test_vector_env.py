"""viznav.VectorEnv: n envs in threads of their own, Gymnasium's vector API and auto-reset."""
import subprocess
import sys

import numpy as np
import pytest

import viznav


def pendulum(i):
    return viznav.make("pendulum", max_episode_steps=4)


def test_a_vector_of_two_steps_as_two_envs_stepped_alone_and_resets_itself():
    vector = viznav.VectorEnv(pendulum, 2)
    alone = [pendulum(0), pendulum(1)]
    obs, infos = vector.reset(seed=5)
    assert obs.shape == (2, 3) and list(infos["seed"]) == [5, 6]
    for i, env in enumerate(alone):
        assert np.array_equal(env.reset(seed=5 + i)[0], obs[i])
    actions = np.array([[0.5], [-1.0]], dtype=np.float32)
    for t in range(1, 6):
        obs, rewards, terminated, truncated, infos = vector.step(actions)
        expected = [env.step(actions[i]) for i, env in enumerate(alone)]
        assert list(rewards) == [e[1] for e in expected]
        assert list(truncated) == [t == 4] * 2 and not terminated.any()
        if t == 4:
            # The step that ends an episode returns the next one's first observation, and the
            # last one in final_observation.
            assert infos["_final_observation"].all()
            for i, e in enumerate(expected):
                assert np.array_equal(infos["final_observation"][i], e[0])
                alone[i].reset(seed=int(infos["seed"][i]))
        else:
            assert "final_observation" not in infos
            for i, e in enumerate(expected):
                assert np.array_equal(obs[i], e[0])
    vector.close()


def test_a_vector_of_neighbourhoods_from_a_config_renders_in_each_thread(source):
    vector = viznav.VectorEnv(source / "configs/vision/neighborhood.yaml", 2)
    obs, _ = vector.reset(seed=3)
    assert obs["rgb"].shape == (2, 64, 64, 3) and obs["depth"].shape == (2, 64, 64)
    assert obs["rgb"][0].std() > 5 and obs["rgb"][1].std() > 5
    alone = viznav.make_from_config(source / "configs/vision/neighborhood.yaml")
    first, _ = alone.reset(seed=4)
    assert np.array_equal(first["rgb"], obs["rgb"][1])
    vector.close()


def test_bad_use_is_named():
    with pytest.raises(viznav.Error, match=r"n >= 1"):
        viznav.VectorEnv(pendulum, 0)
    vector = viznav.VectorEnv(pendulum, 2)
    with pytest.raises(viznav.Error, match=r"before reset"):
        vector.step(np.zeros((2, 1)))
    vector.reset(seed=1)
    with pytest.raises(viznav.Error, match=r"one action per env, shape \(2, 1\), not \(3, 1\)"):
        vector.step(np.zeros((3, 1)))
    with pytest.raises(viznav.Error, match=r"NaN"):
        vector.step(np.array([[0.0], [np.nan]]))
    vector.close()


def test_a_factory_that_fails_or_makes_unlike_envs_is_named():
    def failing(i):
        if i == 1:
            raise RuntimeError("no env today")
        return pendulum(i)

    with pytest.raises(RuntimeError, match="no env today"):
        viznav.VectorEnv(failing, 2)
    with pytest.raises(viznav.Error, match=r"must be alike"):
        viznav.VectorEnv(lambda i: pendulum(i) if i == 0 else viznav.make("neighborhood", images=False,
                                                                            rewards=[{"plugin": "collision"}]), 2)
    with pytest.raises(viznav.Error, match=r"returns a viznav.Env, not int"):
        viznav.VectorEnv(lambda i: 3, 2)


def test_the_interpreter_exits_cleanly_with_envs_left_in_other_threads(source, tmp_path):
    # Envs with cameras made in worker threads, left for the interpreter to collect at exit
    # (an asynchronous vector's still resetting), and one env dropped in a thread other than its own.
    script = tmp_path / "left.py"
    script.write_text(
        "import threading, viznav\n"
        f"v = viznav.VectorEnv({str(source / 'configs/vision/neighborhood.yaml')!r}, 2)\n"
        "v.reset(seed=1)\n"
        f"a = viznav.VectorEnv({str(source / 'configs/vision/neighborhood.yaml')!r}, 2, batch_size=1)\n"
        "a.async_reset(seed=1)\n"  # left in flight
        "box = []\n"
        "t = threading.Thread(target=lambda: box.append(viznav.make_from_config("
        f"{str(source / 'configs/vision/neighborhood.yaml')!r})))\n"
        "t.start(); t.join()\n"
        "box.clear()\n"
        "print('done')\n")
    done = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and done.stdout.strip() == "done", done.stderr


def test_an_asynchronous_vector_returns_each_env_when_it_is_done_with_the_numbers_of_the_env_alone():
    # batch_size 1 of 2: recv() gives one env, whichever is done first; its numbers are those
    # of the same env stepped alone with the same actions, auto-reset included.
    vector = viznav.VectorEnv(pendulum, 2, batch_size=1)
    alone = [pendulum(0), pendulum(1)]
    vector.async_reset(seed=5)
    expected = [env.reset(seed=5 + i) for i, env in enumerate(alone)]
    seen, ended = [0, 0], [0, 0]
    while min(seen) < 6:  # which env comes first is the threads' to say
        obs, rewards, terminated, truncated, infos = vector.recv()
        assert obs.shape == (1, 3) and infos["env_id"].shape == (1,)
        i = int(infos["env_id"][0])
        e = expected[i]
        if seen[i] == 0:  # the first observation of async_reset, reward 0
            assert np.array_equal(obs[0], e[0]) and rewards[0] == 0 and not truncated[0]
        elif e[3]:  # the step that ended an episode: the next one's first observation
            assert truncated[0] and rewards[0] == e[1]
            assert np.array_equal(infos["final_observation"][0], e[0])
            first, _ = alone[i].reset(seed=int(infos["seed"][0]))
            assert np.array_equal(obs[0], first)
            ended[i] += 1
        else:
            assert rewards[0] == e[1] and np.array_equal(obs[0], e[0]) and not truncated[0]
        seen[i] += 1
        action = np.array([[0.5 if i == 0 else -1.0 + 0.1 * seen[i]]], dtype=np.float32)
        vector.send(action, [i])
        expected[i] = alone[i].step(action[0])
    assert min(ended) >= 1, (seen, ended)
    vector.close()


def test_an_asynchronous_vector_of_neighbourhoods_renders_each_env_in_its_thread(source):
    config = source / "configs/vision/neighborhood.yaml"
    vector = viznav.VectorEnv(config, 2, batch_size=1)
    vector.async_reset(seed=3)
    firsts = {}
    for _ in range(2):
        obs, _, _, _, infos = vector.recv()
        firsts[int(infos["env_id"][0])] = obs["rgb"][0]
    alone = viznav.make_from_config(config)
    for i in (0, 1):
        assert np.array_equal(firsts[i], alone.reset(seed=3 + i)[0]["rgb"])
    vector.send(np.zeros((2, 4), np.float32), [0, 1])
    done = {int(vector.recv()[4]["env_id"][0]) for _ in range(2)}
    assert done == {0, 1}
    vector.close()


def test_bad_asynchronous_use_is_named():
    with pytest.raises(viznav.Error, match=r"batch_size is from 1 to n \(2\), not 3"):
        viznav.VectorEnv(pendulum, 2, batch_size=3)
    together = viznav.VectorEnv(pendulum, 2)
    with pytest.raises(viznav.Error, match=r"batch_size < n"):
        together.async_reset(seed=1)
    together.close()
    vector = viznav.VectorEnv(pendulum, 2, batch_size=1)
    with pytest.raises(viznav.Error, match=r"before async_reset"):
        vector.send(np.zeros((1, 1)), [0])
    vector.async_reset(seed=1)
    with pytest.raises(viznav.Error, match=r"recv\(\) has not returned yet"):
        vector.send(np.zeros((1, 1)), [0])  # its first observation is still to receive
    with pytest.raises(viznav.Error, match=r"recv\(\) them first"):
        vector.step(np.zeros((2, 1)))
    i = int(vector.recv()[4]["env_id"][0])
    with pytest.raises(viznav.Error, match=r"names envs 0 to 1"):
        vector.send(np.zeros((1, 1)), [2])
    with pytest.raises(viznav.Error, match=r"takes one action per env, shape \(1, 1\), not \(2, 1\)"):
        vector.send(np.zeros((2, 1)), [i])
    with pytest.raises(viznav.Error, match=r"NaN"):
        vector.send(np.array([[np.nan]]), [i])
    vector.recv()  # the other env's first observation
    with pytest.raises(viznav.Error, match=r"returns batch_size = 1 envs and 0 are sent"):
        vector.recv()
    vector.send(np.zeros((1, 1)), [i])
    obs, _ = vector.reset(seed=2)  # drops what was sent, and resets every env
    assert obs.shape == (2, 3)
    vector.step(np.zeros((2, 1)))
    vector.close()
