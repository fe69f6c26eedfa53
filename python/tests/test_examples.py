"""examples/ run as a user runs them, and say what they promise."""

import os
import subprocess
import sys

from conftest import SMALL, SOURCE_DIR

SMALL_FLAGS = [flag for key, value in SMALL.items() for flag in ("--set", f"{key}={value}")]


def run_example(name, *args):
    result = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "examples", name), *args, *SMALL_FLAGS],
                            cwd=SOURCE_DIR, capture_output=True, text=True, timeout=240)
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_random_rollout_reports_how_episodes_ended():
    out = run_example("random_rollout.py", "--episodes", "3")
    assert "random policy, 3 episodes: mean return" in out


def test_scripted_rollout_intercepts_and_writes_frames(tmp_path):
    out = run_example("scripted_rollout.py", "--episodes", "5", "--frames", str(tmp_path))
    assert "scripted pursuit, 5 episodes: success" in out
    assert "success 0%" not in out, out
    frames = sorted(os.listdir(tmp_path))
    assert frames and frames[0] == "frame_000.png"
    with open(tmp_path / frames[0], "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
