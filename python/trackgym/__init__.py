"""TrackGym from Python: the drone-interception environment of the C++ simulator.

    import trackgym
    env = trackgym.DroneEnv("configs/basic.yaml", overrides={"env.max_steps": 100})
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(4)   # forward

The API is Gymnasium's (reset/step/render, observation_space/action_space,
terminated = the episode ended in the MDP: interception, collision, geofence;
truncated = cut from outside: time limit, return cut-off). With gymnasium
installed, the spaces are gymnasium.spaces and `trackgym.gym.DroneEnv` is a
gymnasium.Env registered as "TrackGym/Intercept-v0".

Observations are dicts of numpy arrays: "depth" (H, W) float32 metres,
"rgb" (H, W, 3) uint8, "vector" (10,) float32 (body velocity, distance to the
target, distances to the six geofence planes; (11,) with
env.observation.range_rate, on in the presets, the distance's change over the
last step last). Actions: 0 up, 1 down,
2 yaw right, 3 yaw left, 4 forward, 5 backward (ACTION_NAMES).
"""

import os

import numpy as np

from . import _trackgym
from ._trackgym import ACTION_NAMES, TERMINATIONS, ConfigError

try:  # real Gymnasium spaces when Gymnasium is there
    from gymnasium import spaces as _spaces
except ImportError:  # pragma: no cover - depends on the machine
    from . import spaces as _spaces

__all__ = ["DroneEnv", "VectorEnv", "Policy", "ConfigError", "ACTION_NAMES", "TERMINATIONS", "config_overrides"]


def _yaml_value(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_yaml_value(v) for v in value) + "]"
    return str(value)


def config_overrides(config=None, overrides=None):
    """The (preset path, ["key=value", ...]) the C++ side takes.

    `config` is a preset file (its `base:` chain is followed), a dict of the
    run config's sections applied to the defaults ({"env": {"max_steps": 50}}),
    or None for the defaults; `overrides` a dict of dotted keys
    ({"env.scene.kind": "complex"}) applied last.
    """
    path, flat = "", []

    def flatten(prefix, value):
        if isinstance(value, dict):
            for key, inner in value.items():
                flatten(f"{prefix}.{key}" if prefix else str(key), inner)
        else:
            flat.append(f"{prefix}={_yaml_value(value)}")

    if isinstance(config, (str, os.PathLike)):
        path = os.fspath(config)
    elif isinstance(config, dict):
        flatten("", config)
    elif config is not None:
        raise TypeError(f"config must be a preset path, a dict or None, not {type(config).__name__}")
    for key, value in (overrides or {}).items():
        flat.append(f"{key}={_yaml_value(value)}")
    return path, flat


def _observation_space(summary):
    h, w = summary["height"], summary["width"]
    return _spaces.Dict({
        "depth": _spaces.Box(0.0, summary["max_depth"], (h, w), np.float32),
        "rgb": _spaces.Box(0, 255, (h, w, 3), np.uint8),
        "vector": _spaces.Box(-np.inf, np.inf, (summary["vector_size"],), np.float32),
    })


class DroneEnv:
    """One environment: an agent quadrotor with a forward RGB-D camera, a target drone, a scene.

    The same seed and the same actions give bit-identical episodes. reset()
    without a seed continues from the last seed + 1 (the first from the OS's
    entropy). Not thread-safe; stepping releases the GIL.
    """

    metadata = {"render_modes": ["rgb_array"]}

    def __init__(self, config=None, overrides=None, render_mode=None):
        path, flat = config_overrides(config, overrides)
        self._env = _trackgym.DroneEnv(path, flat)
        summary = self._env.summary
        self.observation_space = _observation_space(summary)
        self.action_space = _spaces.Discrete(summary["num_actions"])
        self.max_steps = summary["max_steps"]
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', not {render_mode!r}")
        self.render_mode = render_mode
        self._next_seed = None

    def reset(self, seed=None, options=None):
        """(observation, info). options: {"curriculum_level": L} sets the level from this episode on."""
        if options and "curriculum_level" in options:
            self._env.curriculum_level = int(options["curriculum_level"])
        if seed is None:
            seed = self._next_seed if self._next_seed is not None else int.from_bytes(os.urandom(7), "little")
        self._next_seed = int(seed) + 1
        return self._env.reset(int(seed))

    def step(self, action):
        """(observation, reward, terminated, truncated, info); a bad action is a ValueError."""
        return self._env.step(action)

    def render(self, scale=4):
        """The last observation as a person sees it: RGB | depth side by side, with a caption (RGB array)."""
        return self._env.render(scale)

    def record(self, directory, frames=False):
        """From the next reset() on, write each episode as directory/episode_N/episode.avi (MJPG, the
        render() view with captions) and, with frames, every step as a PNG. record(None) stops."""
        self._env.record(os.fspath(directory) if directory else "", bool(frames))

    def scripted_action(self):
        """What the scripted pursuit would do now: turn to the target, match its altitude, fly at it."""
        return self._env.scripted_action()

    @property
    def curriculum_level(self):
        return self._env.curriculum_level

    def close(self):
        self._env = None


class VectorEnv:
    """n environments stepped together in C++ threads, outside the GIL (EnvPool-style).

    reset(seed) starts env i with seed + i; env i's k-th later episode uses
    seed + i + k*n, so the results equal n DroneEnvs reset with those seeds.
    Auto-reset is Gymnasium's "next step": the step that ends an episode
    returns its last observation with terminated/truncated set; the next
    step() resets that env (its action ignored) and returns the new episode's
    first observation with reward 0. Results are batched numpy arrays with
    the env index first; info holds arrays too ("termination" as codes:
    trackgym.TERMINATIONS[code] names it).
    """

    def __init__(self, num_envs, config=None, overrides=None):
        path, flat = config_overrides(config, overrides)
        self._envs = _trackgym.VectorEnv(path, flat, int(num_envs))
        summary = self._envs.summary
        self.num_envs = self._envs.num_envs
        self.single_observation_space = _observation_space(summary)
        self.single_action_space = _spaces.Discrete(summary["num_actions"])
        self.max_steps = summary["max_steps"]
        self._next_seed = None

    def reset(self, seed=None, options=None):
        if seed is None:
            seed = self._next_seed if self._next_seed is not None else int.from_bytes(os.urandom(7), "little")
        self._next_seed = int(seed) + self.num_envs
        return self._envs.reset(int(seed))

    def step(self, actions):
        return self._envs.step(np.asarray(actions))

    def close(self):
        self._envs = None


class Policy:
    """A checkpoint of the C++ learner acting from Python, as an actor acts.

        policy = trackgym.Policy.load("runs/basic-s3/best")
        obs, _ = env.reset(seed=1)
        state = None                      # a new episode
        action, state = policy.act(obs, state)

    The observation goes through the actor's quantisation and frame history
    into the network; `state` (frame history + LSTM state) is explicit and
    act() leaves the one it is given unchanged, so states can be kept, copied
    or reset (None) per episode. Greedy unless epsilon > 0.
    """

    def __init__(self, native):
        self._policy = native

    @classmethod
    def load(cls, checkpoint, config=None, overrides=None, seed=0):
        """A run directory, its checkpoints/ or best/ (the newest complete checkpoint), or one checkpoint.

        The network's shape comes from the run's config.yaml (the nearest above
        the checkpoint) unless `config` names a preset file.
        """
        path, flat = config_overrides(config, overrides)
        if isinstance(config, dict):
            raise TypeError("Policy.load: config must be a preset path (the run's own config.yaml by default)")
        return cls(_trackgym.Policy(os.fspath(checkpoint), path, flat, int(seed)))

    def initial_state(self):
        return self._policy.initial_state()

    def act(self, obs, state=None, epsilon=0.0):
        """(action, next state) for one observation; state None starts an episode."""
        return self._policy.act(obs, self._policy.initial_state() if state is None else state, float(epsilon))

    @property
    def q_values(self):
        """The Q-values of the last act(), one per action."""
        return list(self._policy.last_q_values)

    @property
    def checkpoint(self):
        return self._policy.checkpoint

    @property
    def updates(self):
        return self._policy.updates

    @property
    def algorithm(self):
        return self._policy.algorithm

    @property
    def evaluation_level(self):
        """The curriculum level the run's checkpoints are judged at (training.evaluation.level), as in trackgym eval."""
        return self._policy.evaluation_level
