import math

import numpy as np
import pytest

from rockphoto_plugin.core import render as R
from rockphoto_plugin.core.camera_model import Camera


@pytest.fixture(scope="session")
def camera():
    return Camera("sim", 800, 600, 0.01, [8.0, 0.05, -0.03, 2e-3, 0, 0, 1e-4, 0, 0, 0])
