"""The self-filter removes the arm from the camera's view and nothing on the table; a basket
over the table's near edge is seen whole and used."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pybullet", reason="the simulator is the 'sim' extra: bash scripts/setup.sh")
pytest.importorskip("numba", reason="perception is the 'perception' extra: bash scripts/setup.sh")

from sortbot import data_dir
from sortbot.control.sim import SimRobot
from sortbot.planning.arm import xarm6
from sortbot.robot import Robot
from sortbot.robot.self_filter import SELF_MARGIN, arm_boxes, on_arm
from sortbot.scene import read_map
from sortbot.scene.frames import kinect_to_robot
from sortbot.sim import KinectCamera, World
from sortbot.sim.camera import gl_list, projection_matrix, view_matrix

PLATFORM = data_dir() / "scenes" / "platform.xml"


def test_the_boxes_come_from_the_arms_meshes() -> None:
    model = xarm6()
    boxes = arm_boxes(model)
    assert [b.link for b in boxes[: model.dof + 1]] == list(range(-1, model.dof))
    for b in boxes:
        assert all(h > lo for lo, h in zip(b.lo, b.hi, strict=True))
    # The upper arm (link 2) is the longest piece: ~0.3 m of the stock arm, scaled 1.4.
    upper = boxes[2]
    assert 0.4 < max(h - lo for lo, h in zip(upper.lo, upper.hi, strict=True)) < 0.7


def test_a_point_is_on_the_arm_only_within_the_margin() -> None:
    model = xarm6()
    q = model.home
    column = np.array([[0.0, 0.0, 0.2], [0.09 + SELF_MARGIN - 0.005, 0.0, 0.2]])
    away = np.array([[0.09 + SELF_MARGIN + 0.01, 0.0, 0.2], [0.45, 0.0, 0.7]])
    assert on_arm(column, model, q).all()
    assert not on_arm(away, model, q).any()


@pytest.mark.parametrize(
    "q", [None, (2.2, -0.5, -0.8, 0.0, 1.3, 0.0)], ids=["home", "turned aside"]
)
def test_the_arm_is_removed_and_the_objects_kept(q: tuple[float, ...] | None) -> None:
    camera = KinectCamera(noise=None)
    cfg = camera.config
    with World(read_map(PLATFORM)) as world, SimRobot(world) as arm:
        if q is not None:
            arm.place(np.asarray(q))
        render = camera.render(world)
        _, _, seg = world.camera_image(
            cfg.width,
            cfg.height,
            gl_list(view_matrix(camera.mount)),
            gl_list(projection_matrix(cfg)),
        )
        seen = render.frame.depth > 0
        arm_pixels = (np.where(seg >= 0, seg & ((1 << 24) - 1), -1) == arm.body) & seen
        m = camera.mount
        points = kinect_to_robot(
            np.nan_to_num(render.frame.points().reshape(-1, 3)), m.theta, m.d, m.l, m.h
        )
        hit = on_arm(points, arm.model, arm.read_joints().positions).reshape(seen.shape)
    assert arm_pixels.sum() > 5000  # the camera does see the arm
    assert (hit & arm_pixels).sum() == arm_pixels.sum()
    assert not (hit & (render.mask > 0)).any()  # no pixel of any object
    table = seen & ~arm_pixels & (render.mask == 0)
    assert (hit & table).sum() < 0.01 * table.sum()


@pytest.mark.slow
def test_a_basket_over_the_near_edge_is_seen_and_used(tmp_path: Path) -> None:
    # The left basket's centre 5 cm inside the near edge (x = 0.10 m): a third of it hangs over.
    # A fixed crop at x >= 0.12 m cut it in half; the self-filter leaves it whole.
    text = PLATFORM.read_text(encoding="utf-8")
    left = 'name="basket" color="brown" shape="box"    x="0.420" y="0.400"'
    assert left in text
    scene = tmp_path / "overhang.xml"
    scene.write_text(text.replace(left, left.replace('x="0.420"', 'x="0.150"')), encoding="utf-8")
    with Robot.simulated(scene, "en", learn=False) as robot:
        look = robot.last_look
        baskets = [o for o in look.perceived if o.name == "basket"]
        assert len(baskets) == 2 and len(look.to_world) == 7
        near = min(baskets, key=lambda o: o.x)
        assert look.to_world[near.id] == 6 and near.size == pytest.approx(0.30, abs=0.02)
        robot.turn("put the big red apple into the left basket")
        done = robot.turn("yes")
        assert done.ok, done.acts
        assert robot.world.container_of(1) == 6
