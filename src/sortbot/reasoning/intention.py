"""The intention: a reused case solution filled with the map's coordinates (contracts §2)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Literal

from sortbot.reasoning.errors import ReasoningError

if TYPE_CHECKING:
    from sortbot.reasoning.cases import Step
    from sortbot.reasoning.interaction import Assessment

Op = Literal["move", "open", "close", "home"]


@dataclass(frozen=True)
class Action:
    """One step of a solution: a move of the end-effector, the gripper, or going home."""

    op: Op
    xyz: tuple[float, float, float]

    def to_json(self) -> dict[str, Any]:
        return {"op": self.op, "xyz": [round(v, 4) for v in self.xyz]}


#: ``sort``: put ``objects`` into container ``to``. ``return`` (undo, issue 9 §2): take
#: ``objects`` out of container ``to`` (where the last sort put them) back to ``back_to``,
#: each object's place before that sort.
IntentionAct = Literal["sort", "return"]
Xyz = tuple[float, float, float]


@dataclass(frozen=True)
class Intention:
    """What the robot will do: sort ``objects`` (map ids) into container ``to``, or return them
    from it to where they were (``act == "return"``, ``back_to`` one place per object)."""

    act: IntentionAct
    objects: tuple[int, ...]
    to: int
    solution: tuple[Action, ...]
    back_to: tuple[Xyz, ...] = ()

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "act": self.act,
            "objects": list(self.objects),
            "to": self.to,
            "solution": [a.to_json() for a in self.solution],
        }
        if self.act == "return":
            out["back_to"] = [[round(v, 4) for v in xyz] for xyz in self.back_to]
        return out


def return_solution(
    steps: tuple[tuple[str, str, float], ...],
    objects: tuple[tuple[int, Xyz], ...],
    origins: tuple[Xyz, ...],
    container: int,
    home: Xyz,
) -> Intention:
    """Undo a sort: each object picked where it is now and placed back at its origin, with
    the same pick-and-place template (its "destination" is the object's old place).

    >>> tpl = (("move", "object", 0.1), ("move", "destination", 0.1), ("home", "home", 0.0))
    >>> it = return_solution(tpl, ((4, (0.4, 0.4, 0.7)),), ((0.3, 0.1, 0.66),), 6, (0, 0, 0.8))
    >>> it.act, it.to, [a.xyz for a in it.solution]
    ('return', 6, [(0.4, 0.4, 0.8), (0.3, 0.1, 0.76), (0, 0, 0.8)])
    """
    actions: list[Action] = []
    for (_, now), back in zip(objects, origins, strict=True):
        for op, at, dz in steps:
            base = {"object": now, "destination": back, "home": home}[at]
            actions.append(Action(op=op, xyz=(base[0], base[1], round(base[2] + dz, 6))))  # type: ignore[arg-type]
    return Intention(
        act="return",
        objects=tuple(i for i, _ in objects),
        to=container,
        solution=tuple(actions),
        back_to=origins,
    )


def one_per_container(chain: Sequence[Intention]) -> tuple[Intention, ...]:
    """Several sorts said at once that all go into one container ("put the yellow block and
    the green ball in the bin") are one intention with every object, the solutions one after
    the other (contracts §2: ``intention`` is what the robot does); any other chain (an undo,
    two containers, an object twice) stays as it is.

    >>> a = Intention("sort", (4,), 12, (Action("home", (0, 0, 1)),))
    >>> b = Intention("sort", (7,), 12, (Action("open", (1, 0, 1)),))
    >>> [(i.objects, i.to, len(i.solution)) for i in one_per_container((a, b))]
    [((4, 7), 12, 2)]
    >>> len(one_per_container((a, Intention("sort", (7,), 9, ()))))
    2
    """
    objects = tuple(o for i in chain for o in i.objects)
    same = len({i.to for i in chain}) == 1 and all(i.act == "sort" for i in chain)
    if len(chain) < 2 or not same or len(set(objects)) != len(objects):
        return tuple(chain)
    solution = tuple(a for i in chain for a in i.solution)
    return (Intention(act="sort", objects=objects, to=chain[0].to, solution=solution),)


def reuse_solution(
    steps: tuple[tuple[str, str, float], ...],
    objects: tuple[tuple[int, tuple[float, float, float]], ...],
    destination: tuple[int, tuple[float, float, float]],
    home: tuple[float, float, float],
) -> Intention:
    """Case reuse (Section IV-F): the solution template filled with the map's coordinates.

    ``steps`` are ``(op, at, dz)`` with ``at`` in object/destination/home; the template is
    repeated for each object, so two apples give two pick-and-place sequences.

    >>> tpl = (("move", "object", 0.1), ("close", "object", 0.0), ("home", "home", 0.0))
    >>> it = reuse_solution(tpl, ((4, (0.3, 0.1, 0.6)),), (7, (0.4, -0.4, 0.65)), (0, 0, 0.789))
    >>> [(a.op, a.xyz) for a in it.solution]
    [('move', (0.3, 0.1, 0.7)), ('close', (0.3, 0.1, 0.6)), ('home', (0, 0, 0.789))]
    """
    actions: list[Action] = []
    dest_id, dest_xyz = destination
    for _, obj_xyz in objects:
        for op, at, dz in steps:
            base = {"object": obj_xyz, "destination": dest_xyz, "home": home}[at]
            xyz = (base[0], base[1], round(base[2] + dz, 6))
            actions.append(Action(op=op, xyz=xyz))  # type: ignore[arg-type]
    return Intention(
        act="sort", objects=tuple(i for i, _ in objects), to=dest_id, solution=tuple(actions)
    )


def intention_for(
    assessment: Assessment, steps: Sequence[Step], home: tuple[float, float, float]
) -> Intention:
    """Case reuse for a complete sorting assessment: a case's solution ``steps`` (its answers
    left out) filled in for the assessment's objects and destination."""
    if assessment.destination is None:
        raise ReasoningError("a complete assessment names its destination")
    template = tuple((s.op, s.at, s.dz) for s in steps if s.op != "answer")
    return reuse_solution(
        template,
        tuple((t.id, t.xyz) for t in assessment.objects),
        (assessment.destination.id, assessment.destination.xyz),
        home,
    )
