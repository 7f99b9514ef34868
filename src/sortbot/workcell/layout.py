"""Where things stand in the robot frame (REP 103, contracts §1): the table, the arm's base and
the camera mount. The simulator builds these, planning plans around them, perception and the
robot's checks read them; none of them keeps a copy."""

from __future__ import annotations

import math
from dataclasses import dataclass

from sortbot.sensor.frame import Mount


@dataclass(frozen=True)
class Table:
    """The table top: centre (x, y), depth along x, width along y, height of the top (m)."""

    centre: tuple[float, float] = (0.60, 0.0)
    depth: float = 1.0
    width: float = 1.5
    top: float = 0.625  # pybullet_data's table.urdf
    thickness: float = 0.05  # of the top, as planning models it

    @property
    def size(self) -> tuple[float, float]:
        """(depth, width): its extent along x and y."""
        return (self.depth, self.width)

    @property
    def x_range(self) -> tuple[float, float]:
        return (self.centre[0] - self.depth / 2, self.centre[0] + self.depth / 2)

    @property
    def y_range(self) -> tuple[float, float]:
        return (self.centre[1] - self.width / 2, self.centre[1] + self.width / 2)

    def holds(self, x: float, y: float, margin: float = 0.0) -> bool:
        """Whether (x, y) is over the table top, at least ``margin`` inside its edges.

        >>> Table().holds(0.5, 0.0), Table().holds(0.05, 0.0), Table().holds(0.12, 0.0, 0.05)
        (True, False, False)
        """
        (x0, x1), (y0, y1) = self.x_range, self.y_range
        return x0 + margin <= x <= x1 - margin and y0 + margin <= y <= y1 - margin


@dataclass(frozen=True)
class ArmBase:
    """The arm's base: the robot-frame origin on the floor, under a column of ``column`` m."""

    xy: tuple[float, float] = (0.0, 0.0)
    column: float = 0.40  # m from the floor to the xarm6's own base


#: The Kinect at the far side of the table looking back at the robot, tilted 56° down (eq. 12).
KINECT_MOUNT = Mount(theta=math.radians(56.0), d=1.05, l=0.0, h=1.55)


@dataclass(frozen=True)
class Workcell:
    """The table, the arm's base and the camera mount (eq. 12) of one workcell."""

    table: Table = Table()
    arm: ArmBase = ArmBase()
    camera: Mount = KINECT_MOUNT


#: The paper's platform as the simulator builds it.
WORKCELL = Workcell()
TABLE = WORKCELL.table
