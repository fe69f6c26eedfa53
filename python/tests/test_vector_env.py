"""trackgym.VectorEnv: n C++ envs in threads equal n single envs with its seeds."""

import numpy as np
import pytest

import trackgym
from conftest import SMALL

SHORT = {**SMALL, "env.max_steps": 8}


def test_a_vector_env_equals_single_envs_across_auto_resets():
    n, seed = 3, 70
    vec = trackgym.VectorEnv(n, overrides=SHORT)
    singles = [trackgym.DroneEnv(overrides=SHORT) for _ in range(n)]
    obs, info = vec.reset(seed=seed)
    assert obs["depth"].shape == (n, 36, 48) and obs["rgb"].shape == (n, 36, 48, 3)
    episode = [0] * n
    ended = [False] * n
    for i, env in enumerate(singles):
        first, _ = env.reset(seed=seed + i)
        np.testing.assert_array_equal(obs["depth"][i], first["depth"])
    resets = 0
    for t in range(20):
        actions = np.array([(t + i) % 6 for i in range(n)])
        obs, reward, terminated, truncated, info = vec.step(actions)
        assert reward.shape == (n,) and terminated.dtype == np.bool_
        for i, env in enumerate(singles):
            if ended[i]:
                episode[i] += 1
                first, _ = env.reset(seed=seed + i + episode[i] * n)
                np.testing.assert_array_equal(obs["rgb"][i], first["rgb"])
                assert reward[i] == 0 and not terminated[i] and not truncated[i] and info["step"][i] == 0
                ended[i] = False
                resets += 1
                continue
            o, r, te, tr, inf = env.step(int(actions[i]))
            np.testing.assert_array_equal(obs["depth"][i], o["depth"])
            np.testing.assert_array_equal(obs["vector"][i], o["vector"])
            assert reward[i] == r and terminated[i] == te and truncated[i] == tr
            assert trackgym.TERMINATIONS[info["termination"][i]] == inf["termination"]
            ended[i] = te or tr
    assert resets >= n


def test_bad_actions_are_value_errors():
    vec = trackgym.VectorEnv(2, overrides=SHORT)
    vec.reset(seed=1)
    with pytest.raises(ValueError, match="env 1"):
        vec.step([0, 6])
    with pytest.raises(ValueError, match="2 ints"):
        vec.step([0, 1, 2])
    with pytest.raises(ValueError, match="ints"):
        vec.step([0.0, 1.5])
