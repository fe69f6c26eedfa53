"""trackgym.Policy: a checkpoint written by the C++ learner acts from Python as it does in `trackgym eval`."""

import os
import re
import subprocess
import sys

import pytest

import trackgym
from conftest import SOURCE_DIR

TRACKGYM = os.environ.get("TRACKGYM_BIN", os.path.join(SOURCE_DIR, "build", "launcher", "trackgym"))
DOMAIN = 93  # tests/support/test_domains.h: kPythonPolicy


@pytest.fixture(scope="module")
def trained_run(tmp_path_factory):
    """A real run of the tiny cluster (replay server, learner, one actor over Fast DDS) for 25 s."""
    run = tmp_path_factory.mktemp("policy") / "run"
    result = subprocess.run(
        [TRACKGYM, "train", "--config", os.path.join(SOURCE_DIR, "tests", "data", "tiny_cluster.yaml"),
         "--run-dir", str(run), "--duration", "25s", "--actors", "1", "--seed", "7",
         "--set", f"transport.domain_id={DOMAIN}", "--set", "training.evaluation.episodes=0"],
        capture_output=True, text=True, timeout=240)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    return run


def test_a_checkpoint_acts_from_python_as_from_cpp(trained_run):
    seed, episodes = 500, 4
    cpp = subprocess.run([TRACKGYM, "eval", "--checkpoint", str(trained_run), "--episodes", str(episodes),
                          "--seed", str(seed)], capture_output=True, text=True, timeout=240)
    assert cpp.returncode == 0, cpp.stderr
    row = re.search(r"^\| \w+ \| [\d.]+ \| \S+ \| (-?[\d.]+) \|$", cpp.stdout, re.M)
    ended = re.search(r"^episodes ended by: (.*)$", cpp.stdout, re.M)
    assert row and ended, cpp.stdout
    cpp_endings = {k: int(v) for k, v in (item.rsplit(" ", 1) for item in ended.group(1).split(", ")) if int(v)}

    policy = trackgym.Policy.load(trained_run)
    assert policy.checkpoint.startswith(str(trained_run))
    assert policy.algorithm == "double_dueling"
    python = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "examples", "evaluate_checkpoint.py"),
                             str(trained_run), "--episodes", str(episodes), "--seed", str(seed)],
                            capture_output=True, text=True, timeout=240)
    assert python.returncode == 0, python.stderr
    mean_reward = re.search(r"mean reward (-?[\d.]+)$", python.stdout, re.M)
    python_ended = re.search(r"^episodes ended by: (.*)$", python.stdout, re.M)
    assert mean_reward and python_ended, python.stdout
    assert {k: int(v) for k, v in (item.rsplit(" ", 1) for item in python_ended.group(1).split(", "))} == cpp_endings
    assert mean_reward.group(1) == row.group(1), (python.stdout, cpp.stdout)


def test_act_leaves_the_state_it_is_given_unchanged(trained_run):
    policy = trackgym.Policy.load(trained_run)
    env = trackgym.DroneEnv(str(trained_run / "config.yaml"))
    obs, _ = env.reset(seed=3)
    _, state = policy.act(obs, None)
    obs, *_ = env.step(4)
    policy.act(obs, state)
    assert len(policy.q_values) == 6
    q_again = policy.q_values
    policy.act(obs, state)
    assert policy.q_values == q_again, "the same state and observation give the same Q-values"


def test_a_checkpoint_that_is_not_there_is_an_error_naming_it(tmp_path):
    with pytest.raises(RuntimeError, match="no learner checkpoint"):
        trackgym.Policy.load(tmp_path / "nothing")


def test_the_evaluation_example_writes_a_video(trained_run, tmp_path):
    result = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "examples", "evaluate_checkpoint.py"),
                             str(trained_run), "--episodes", "2", "--video", str(tmp_path)],
                            capture_output=True, text=True, timeout=240)
    assert result.returncode == 0, result.stderr
    assert "2 episodes: success" in result.stdout
    video = tmp_path / "episode_0" / "episode.avi"
    assert video.exists() and video.stat().st_size > 1000
