"""The nodes by name: the seven boxes of the paper's Fig. 2 and the simulated world.

A node's module is imported when the node is asked for, not before: a node process pays for
its own dependencies only (the world's simulator is not loaded by the speech node)."""

from __future__ import annotations

import importlib
from collections.abc import Iterator, Mapping

from sortbot.nodes.node import Node

#: Node name -> the module under ``sortbot.nodes.graph`` and the class in it.
_WHERE = {
    "world": ("world", "WorldNode"),
    "cloud_collection": ("perception", "CloudCollectionNode"),
    "object_recognition": ("perception", "ObjectRecognitionNode"),
    "speech_recognition": ("speech", "SpeechRecognitionNode"),
    "speech_synthesis": ("speech", "SpeechSynthesisNode"),
    "interactive_reasoning": ("reasoning", "ReasoningNode"),
    "solution_parsing": ("planning", "SolutionParsingNode"),
    "manipulator_control": ("control", "ManipulatorControlNode"),
}


class _Registry(Mapping[str, type[Node]]):
    def __getitem__(self, name: str) -> type[Node]:
        module, cls = _WHERE[name]
        node: type[Node] = getattr(importlib.import_module(f"sortbot.nodes.graph.{module}"), cls)
        return node

    def __iter__(self) -> Iterator[str]:
        return iter(_WHERE)

    def __len__(self) -> int:
        return len(_WHERE)


NODES: Mapping[str, type[Node]] = _Registry()
