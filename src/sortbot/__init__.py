"""sortbot: an object-sorting robot that people talk to.

The package follows the path of data through the robot (the paper's Fig. 2):
``scene`` (semantic map, frames) -> ``language`` -> ``reasoning`` -> ``dialogue``,
with ``cli`` wiring them together.
"""

import os
from pathlib import Path

__version__ = "0.1.0"


def data_dir() -> Path:
    """Folder of the project's data (case bases, lexicons, scenes, eval sets).

    ``SORTBOT_DATA`` overrides it; by default it is ``data/`` at the repository root.
    """
    env = os.environ.get("SORTBOT_DATA")
    if env:
        return Path(env)
    return Path(__file__).resolve().parents[2] / "data"
