"""sortbot: an object-sorting robot that people talk to.

The package follows the path of data through the robot (the paper's Fig. 2):
``scene`` (semantic map, frames) -> ``language`` -> ``reasoning`` -> ``dialogue``,
with ``cli`` wiring them together.
"""

import os
from importlib import resources
from pathlib import Path

__version__ = "0.1.0"


def data_dir() -> Path:
    """Folder of the runtime data the package ships (``sortbot/data``).

    Case bases, lexicons, phrasebooks, perception colours and models, and the example scenes
    live inside the package and are found through :mod:`importlib.resources`, so an installed
    ``sortbot`` works from any folder. ``SORTBOT_DATA`` names another folder of the same layout.
    """
    env = os.environ.get("SORTBOT_DATA")
    if env:
        return Path(env)
    # The package is installed as files (a wheel or an editable checkout), never zipped, so the
    # resource folder is a real directory that the readers open with ordinary paths.
    return Path(str(resources.files(__name__) / "data"))


def cache_dir() -> Path:
    """Our per-user cache folder: ``SORTBOT_CACHE``, else ``$XDG_CACHE_HOME/sortbot``
    (``~/.cache/sortbot``)."""
    env = os.environ.get("SORTBOT_CACHE")
    if env:
        return Path(env)
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "sortbot"
