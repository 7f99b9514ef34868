"""The semantic map (eq. 13), its XML form (contracts §1), and coordinate frames (eq. 12)."""

from sortbot.scene.errors import SceneError
from sortbot.scene.frames import kinect_to_robot, robot_from_kinect
from sortbot.scene.model import SceneObject, SemanticMap
from sortbot.scene.xml_io import format_map, parse_map, read_map, write_map, write_text_atomic

__all__ = [
    "SceneError",
    "SceneObject",
    "SemanticMap",
    "format_map",
    "kinect_to_robot",
    "parse_map",
    "read_map",
    "robot_from_kinect",
    "write_map",
    "write_text_atomic",
]
