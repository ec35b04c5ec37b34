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
    # Envs with cameras made in worker threads, left for the interpreter to collect at exit,
    # and one env dropped in a thread other than its own.
    script = tmp_path / "left.py"
    script.write_text(
        "import threading, viznav\n"
        f"v = viznav.VectorEnv({str(source / 'configs/vision/neighborhood.yaml')!r}, 2)\n"
        "v.reset(seed=1)\n"
        "box = []\n"
        "t = threading.Thread(target=lambda: box.append(viznav.make_from_config("
        f"{str(source / 'configs/vision/neighborhood.yaml')!r})))\n"
        "t.start(); t.join()\n"
        "box.clear()\n"
        "print('done')\n")
    done = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and done.stdout.strip() == "done", done.stderr
