"""The simulated world (PyBullet), its Kinect-like camera, and random scenes.

PyBullet is the optional extra ``sim`` (``pip install 'sortbot[sim]'``); it is imported only
when a world is set up, so the rest of this package (meshes, noise model, random scenes,
camera geometry) works without it.
"""

from sortbot.sim.camera import DEFAULT_MOUNT, CameraConfig, KinectCamera, Render
from sortbot.sim.errors import SimError
from sortbot.sim.noise import KinectNoise
from sortbot.sim.objects import OBJECT_CLASSES, ObjectClass, object_class
from sortbot.sim.random_scene import random_scene
from sortbot.sim.world import TABLE_TOP, World, WorldConfig

__all__ = [
    "DEFAULT_MOUNT",
    "OBJECT_CLASSES",
    "TABLE_TOP",
    "CameraConfig",
    "KinectCamera",
    "KinectNoise",
    "ObjectClass",
    "Render",
    "SimError",
    "World",
    "WorldConfig",
    "object_class",
    "random_scene",
]
