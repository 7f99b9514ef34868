"""The arm a robot drives in its simulated world: the simulated arm, or the paper's CAN joint
modules (CiA 402) with the world following their encoders."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from dataclasses import dataclass, replace
from typing import Literal

from sortbot.control.outcome import WorldArm
from sortbot.sim.world import World

ArmKind = Literal["sim", "can"]
ARM_KINDS: tuple[ArmKind, ...] = ("sim", "can")

VIRTUAL_CHANNEL = "sortbot-arm"  # the in-process virtual bus of the simulated joint modules


@dataclass(frozen=True)
class CanBus:
    """Which CAN bus ``arm="can"`` uses. ``virtual``: python-can's in-process bus with
    simulated joint modules; ``socketcan``, ``pcan``, ``slcan``: a real bus."""

    interface: str = "virtual"
    channel: str | None = None  # default: VIRTUAL_CHANNEL on the virtual bus, else can0

    @property
    def virtual(self) -> bool:
        return self.interface == "virtual"

    @property
    def resolved_channel(self) -> str:
        return self.channel or (VIRTUAL_CHANNEL if self.virtual else "can0")


@contextlib.contextmanager
def open_arm(kind: ArmKind, world: World, *, bus: CanBus | None = None) -> Iterator[WorldArm]:
    """The arm ``kind`` names, set up in ``world`` (already set up); shut down on leaving."""
    from sortbot.control.sim import SimRobot

    if kind == "sim":
        with SimRobot(world) as simulated:
            yield simulated
        return
    with _can_arm(world, bus or CanBus()) as arm:
        yield arm


@contextlib.contextmanager
def _can_arm(world: World, bus: CanBus) -> Iterator[WorldArm]:
    from sortbot.control.can import BusConfig, CanArm, sim_joints_for
    from sortbot.control.can.bus import open_bus
    from sortbot.control.can.config import config_for_arm
    from sortbot.control.can.deps import require_can
    from sortbot.control.twin import TwinRobot
    from sortbot.planning.arm import xarm6

    model = xarm6()
    config = config_for_arm(
        model.joint_names,
        tuple(float(v) for v in model.lower),
        tuple(float(v) for v in model.upper),
        tuple(float(v) for v in model.max_velocity),
        BusConfig(bus.interface, bus.resolved_channel),
    )
    # The simulated modules share this process (and its two busy threads): a second of silence
    # is a lost module, not half a second.
    config = replace(config, heartbeat_timeout=1.0)
    with contextlib.ExitStack() as stack:
        can_bus = None
        if bus.virtual:  # nothing else answers on an in-process bus: our simulated joint modules
            home = dict(zip(model.joint_names, (float(v) for v in model.home), strict=True))
            stack.enter_context(sim_joints_for(config, home))
        else:  # opened here, so that a missing adapter is told in the command's own terms
            can_bus = open_bus(
                require_can()[0], config.bus, "--can-interface virtual (the default)"
            )
            stack.callback(can_bus.shutdown)
        yield stack.enter_context(TwinRobot(world, CanArm(config, can_bus), model))
