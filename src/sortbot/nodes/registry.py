"""The nodes by name: the seven boxes of the paper's Fig. 2 and the simulated world."""

from __future__ import annotations

from sortbot.nodes.graph.control import ManipulatorControlNode
from sortbot.nodes.graph.perception import CloudCollectionNode, ObjectRecognitionNode
from sortbot.nodes.graph.planning import SolutionParsingNode
from sortbot.nodes.graph.reasoning import ReasoningNode
from sortbot.nodes.graph.speech import SpeechRecognitionNode, SpeechSynthesisNode
from sortbot.nodes.graph.world import WorldNode
from sortbot.nodes.node import Node

NODES: dict[str, type[Node]] = {
    cls.name: cls
    for cls in (
        WorldNode,
        CloudCollectionNode,
        ObjectRecognitionNode,
        SpeechRecognitionNode,
        SpeechSynthesisNode,
        ReasoningNode,
        SolutionParsingNode,
        ManipulatorControlNode,
    )
}
