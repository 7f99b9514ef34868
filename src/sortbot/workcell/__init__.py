"""The workcell: the geometry every part of the robot shares — the table, the arm's base, the
camera mount (:mod:`~sortbot.workcell.layout`) and the catalogue of object classes with their
shapes (:mod:`~sortbot.workcell.objects`, :mod:`~sortbot.workcell.meshes`). Pure geometry, no
simulator: the simulated world builds it, planning plans around it, perception and the robot
read it.
"""

from sortbot.workcell.errors import WorkcellError
from sortbot.workcell.layout import TABLE, WORKCELL, ArmBase, Table, Workcell
from sortbot.workcell.objects import OBJECT_CLASSES, Geometry, ObjectClass, color_word, object_class

__all__ = [
    "OBJECT_CLASSES",
    "TABLE",
    "WORKCELL",
    "ArmBase",
    "Geometry",
    "ObjectClass",
    "Table",
    "Workcell",
    "WorkcellError",
    "color_word",
    "object_class",
]
