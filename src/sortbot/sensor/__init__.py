"""RGB-D frames and point-cloud files: the point cloud collection node of Fig. 2."""

from sortbot.sensor.errors import SensorError
from sortbot.sensor.frame import KINECT_V1, Mount, RGBDFrame, load_npz, save_npz

__all__ = ["KINECT_V1", "Mount", "RGBDFrame", "SensorError", "load_npz", "save_npz"]
