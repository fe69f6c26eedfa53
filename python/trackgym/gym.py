"""TrackGym as a gymnasium.Env (needs gymnasium), registered as "TrackGym/Intercept-v0".

    import gymnasium, trackgym.gym
    env = gymnasium.make("TrackGym/Intercept-v0", config="configs/basic.yaml")
"""

import gymnasium

from . import DroneEnv as _DroneEnv


class DroneEnv(_DroneEnv, gymnasium.Env):
    """trackgym.DroneEnv with gymnasium.Env as a base class (spaces are gymnasium.spaces)."""

    def reset(self, seed=None, options=None):
        gymnasium.Env.reset(self, seed=seed)
        return _DroneEnv.reset(self, seed=seed, options=options)

    def render(self):
        return _DroneEnv.render(self)


if "TrackGym/Intercept-v0" not in gymnasium.registry:
    gymnasium.register(id="TrackGym/Intercept-v0", entry_point="trackgym.gym:DroneEnv")
