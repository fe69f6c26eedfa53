"""trackgym.DroneEnv: the Gymnasium contract over the C++ simulator."""

import numpy as np
import pytest

import trackgym
from conftest import SMALL


def small(**more):
    return {**SMALL, **more}


def run_until_done(env, policy, limit=1000):
    for _ in range(limit):
        obs, reward, terminated, truncated, info = env.step(policy())
        if terminated or truncated:
            return obs, reward, terminated, truncated, info
    raise AssertionError("the episode did not end")


def test_reset_and_step_return_what_the_spaces_describe(basic_preset):
    env = trackgym.DroneEnv(basic_preset, overrides=SMALL)
    obs, info = env.reset(seed=3)
    assert set(obs) == {"depth", "rgb", "vector"}
    assert obs["depth"].shape == (36, 48) and obs["depth"].dtype == np.float32
    assert obs["rgb"].shape == (36, 48, 3) and obs["rgb"].dtype == np.uint8
    assert obs["vector"].shape == (11,) and obs["vector"].dtype == np.float32  # the presets read the range rate
    assert env.observation_space.contains(obs)
    assert info["step"] == 0 and info["termination"] == "none" and info["distance"] > 0
    obs, reward, terminated, truncated, info = env.step(4)
    assert env.observation_space.contains(obs)
    assert isinstance(reward, float) and isinstance(terminated, bool) and isinstance(truncated, bool)
    assert info["step"] == 1
    assert env.action_space.n == 6 and len(trackgym.ACTION_NAMES) == 6


def test_the_same_seed_gives_the_same_episode_and_another_seed_another(basic_preset):
    a = trackgym.DroneEnv(basic_preset, overrides=SMALL)
    b = trackgym.DroneEnv(basic_preset, overrides=SMALL)
    oa, _ = a.reset(seed=11)
    ob, _ = b.reset(seed=11)
    for key in oa:
        np.testing.assert_array_equal(oa[key], ob[key])
    for t in range(10):
        ra, rb = a.step(t % 6), b.step(t % 6)
        for key in ra[0]:
            np.testing.assert_array_equal(ra[0][key], rb[0][key])
        assert ra[1:4] == rb[1:4]
        if ra[2] or ra[3]:
            break
    oc, _ = a.reset(seed=12)
    assert not np.array_equal(oc["depth"], oa["depth"]) or not np.array_equal(oc["vector"], oa["vector"])


def test_an_interception_terminates(basic_preset):
    env = trackgym.DroneEnv(basic_preset, overrides=SMALL)
    endings = []
    for seed in range(10):
        env.reset(seed=seed)
        _, reward, terminated, truncated, info = run_until_done(env, env.scripted_action)
        endings.append(info["termination"])
        if info["termination"] == "intercepted":
            assert terminated and not truncated
            assert reward > 0
            return
    pytest.fail(f"the scripted pursuit intercepted in none of 10 episodes: {endings}")


def test_a_crash_terminates_and_a_time_limit_truncates(basic_preset):
    env = trackgym.DroneEnv(basic_preset, overrides=SMALL)
    env.reset(seed=5)
    _, _, terminated, truncated, info = run_until_done(env, lambda: 1)  # down, into the ground
    assert info["termination"] == "collision"
    assert terminated and not truncated

    short = trackgym.DroneEnv({"env": {"max_steps": 5}}, overrides=SMALL)
    short.reset(seed=5)
    steps = 0
    while True:
        _, _, terminated, truncated, info = short.step(2)  # yaw in place
        steps += 1
        if terminated or truncated:
            break
    assert steps == 5 and truncated and not terminated and info["termination"] == "time_limit"
    with pytest.raises(RuntimeError, match="reset"):
        short.step(2)


def test_a_bad_action_is_a_value_error_naming_the_valid_range(basic_preset):
    env = trackgym.DroneEnv(basic_preset, overrides=SMALL)
    env.reset(seed=1)
    for bad in (6, -1, "up", 1.5):
        with pytest.raises(ValueError, match=r"\[0, 6\)"):
            env.step(bad)
    env.step(np.int64(4))  # numpy ints are ints


def test_a_bad_config_key_is_an_error_naming_the_key_and_the_file(tmp_path):
    preset = tmp_path / "bad.yaml"
    preset.write_text("env:\n  max_stepz: 10\n")
    with pytest.raises(trackgym.ConfigError, match="max_stepz") as raised:
        trackgym.DroneEnv(str(preset))
    assert str(preset) in str(raised.value)
    assert isinstance(raised.value, ValueError)
    with pytest.raises(trackgym.ConfigError, match="env.max_steps"):
        trackgym.DroneEnv(overrides={"env.max_steps": -3})


def test_render_is_the_side_by_side_view_of_the_last_observation(basic_preset):
    env = trackgym.DroneEnv(basic_preset, overrides=SMALL, render_mode="rgb_array")
    env.reset(seed=2)
    image = env.render(scale=2)
    assert image.dtype == np.uint8 and image.shape == (36 * 2 + 28, 48 * 2 * 2, 3)
    assert image.max() > 0
    env.step(4)
    assert not np.array_equal(env.render(scale=2), image)
