import os

import pytest

SOURCE_DIR = os.environ.get("TRACKGYM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))

# A small camera (and the network input that must match it) so that tests step fast.
SMALL = {"env.camera.width": 48, "env.camera.height": 36, "model.width": 48, "model.height": 36}


@pytest.fixture
def basic_preset():
    return os.path.join(SOURCE_DIR, "configs", "basic.yaml")
