"""The simulated world (PyBullet), its Kinect-like camera, and random scenes.

PyBullet is the optional extra ``sim`` (``pip install 'sortbot[sim]'``); it is imported only
when a world is set up, so the rest of this package (meshes, noise model, random scenes,
camera geometry) works without it. The geometry it builds (table, object classes) is the
workcell's (:mod:`sortbot.workcell`).
"""

from sortbot.sim.camera import DEFAULT_MOUNT, CameraConfig, KinectCamera, Render
from sortbot.sim.errors import SimError
from sortbot.sim.noise import KinectNoise
from sortbot.sim.random_scene import random_scene
from sortbot.sim.world import World, WorldConfig

__all__ = [
    "DEFAULT_MOUNT",
    "CameraConfig",
    "KinectCamera",
    "KinectNoise",
    "Render",
    "SimError",
    "World",
    "WorldConfig",
    "random_scene",
]
