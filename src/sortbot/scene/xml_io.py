"""Read and write the semantic-map XML of contracts §1, safely and stably.

Reading refuses DTDs, entities and external references (no billion laughs, no XXE), caps the
file size, and reports a bad file in one message that names the element, the attribute and the
problem. Writing is deterministic, so a map read and written back is byte-identical.
"""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Literal

import defusedxml.ElementTree as SafeET
from defusedxml import DefusedXmlException

from sortbot.datafile import read_bytes_capped, write_text_atomic
from sortbot.scene.errors import SceneError
from sortbot.scene.model import SceneObject, SemanticMap

__all__ = ["format_map", "parse_map", "read_map", "write_map", "write_text_atomic"]

#: Largest semantic-map file we read (a map of thousands of objects is far below it).
MAX_MAP_BYTES = 4 * 1024 * 1024

#: The frames a map may be in (contracts §1); the dialogue and the arm need "robot".
Frame = Literal["robot", "camera"]
FRAMES: tuple[Frame, ...] = ("robot", "camera")
#: Bounds of a sane map: an object larger than this, or further from the arm's base, is an
#: error in the file (metres; the table is about 1.2 x 1.6 m).
MAX_SIZE = 3.0
MAX_COORDINATE = 10.0

_REQUIRED = ("id", "name", "color", "shape", "x", "y", "z", "size")
_FLOATS = ("x", "y", "z", "size")


def parse_map(
    text: str | bytes, source: str = "<map>", frames: tuple[Frame, ...] = ("robot",)
) -> SemanticMap:
    """Parse semantic-map XML text whose ``frame`` is one of ``frames`` (contracts §1).

    >>> m = parse_map('<semantic_map><object id="1" name="apple" color="red" shape="sphere" '
    ...               'x="0.4" y="0.05" z="0.7" size="0.09"/></semantic_map>')
    >>> m.objects[0].name, m.objects[0].size
    ('apple', 0.09)
    """
    raw = text.encode("utf-8") if isinstance(text, str) else text
    if len(raw) > MAX_MAP_BYTES:
        raise SceneError(f"{source}: file is larger than {MAX_MAP_BYTES} bytes")
    try:
        root = SafeET.fromstring(raw, forbid_dtd=True, forbid_entities=True, forbid_external=True)
    except DefusedXmlException as err:
        raise SceneError(f"{source}: refused XML construct ({type(err).__name__})") from err
    except ET.ParseError as err:
        raise SceneError(f"{source}: not well-formed XML ({err})") from err
    except (ValueError, UnicodeError, LookupError) as err:  # LookupError: unknown encoding
        raise SceneError(f"{source}: cannot decode XML ({err})") from None
    if root.tag != "semantic_map":
        raise SceneError(f"{source}: root element is <{root.tag}>, expected <semantic_map>")
    frame = _frame(root.get("frame", "robot"), frames, source)
    objects: list[SceneObject] = []
    seen: set[int] = set()
    for index, elem in enumerate(root.findall("object"), start=1):
        obj = _parse_object(elem, index, source)
        if obj.id in seen:
            raise SceneError(
                f"{source}: <object> #{index}: attribute 'id' = {obj.id} is not unique"
            )
        seen.add(obj.id)
        objects.append(obj)
    return SemanticMap(objects=tuple(objects), frame=frame)


def _frame(raw: str, allowed: tuple[Frame, ...], source: str) -> str:
    frame = raw.strip() or "robot"
    if frame not in FRAMES:
        raise SceneError(
            f"{source}: <semantic_map> attribute 'frame' = {frame!r} is not a known frame "
            f"({', '.join(FRAMES)})"
        )
    if frame not in allowed:
        raise SceneError(
            f"{source}: the map is in the {frame} frame; this needs the {' or '.join(allowed)} "
            "frame (perceive the frame again without --frame camera: eq. 12 needs the mount)"
        )
    return frame


def _parse_object(elem: ET.Element, index: int, source: str) -> SceneObject:
    where = f"{source}: <object> #{index}"
    for attr in _REQUIRED:
        if attr not in elem.attrib:
            raise SceneError(f"{where}: attribute '{attr}' is missing")
    raw_id = elem.attrib["id"].strip()
    if not (raw_id.isascii() and raw_id.isdigit()) or int(raw_id) <= 0 or len(raw_id) > 18:
        raise SceneError(f"{where}: attribute 'id' = {raw_id!r} is not a positive integer")
    values: dict[str, float] = {}
    for attr in _FLOATS:
        raw = elem.attrib[attr].strip()
        try:
            value = float(raw)
        except ValueError:
            raise SceneError(f"{where}: attribute '{attr}' = {raw!r} is not a number") from None
        if not math.isfinite(value):
            raise SceneError(f"{where}: attribute '{attr}' = {raw!r} is not a finite number")
        values[attr] = value
    if not 0 < values["size"] <= MAX_SIZE:
        raise SceneError(
            f"{where}: attribute 'size' = {values['size']} m is not a real object's size "
            f"(more than 0, at most {MAX_SIZE:g} m)"
        )
    for attr in ("x", "y", "z"):
        if abs(values[attr]) > MAX_COORDINATE:
            raise SceneError(
                f"{where}: attribute '{attr}' = {values[attr]} m is far outside any table "
                f"(at most {MAX_COORDINATE:g} m from the arm's base)"
            )
    words: dict[str, str] = {}
    for attr in ("name", "color", "shape"):
        word = elem.attrib[attr].strip().lower()
        if not word:
            raise SceneError(f"{where}: attribute '{attr}' is empty")
        words[attr] = word
    extra = {k: v for k, v in elem.attrib.items() if k not in _REQUIRED}
    return SceneObject(
        id=int(raw_id),
        name=words["name"],
        color=words["color"],
        shape=words["shape"],
        x=values["x"],
        y=values["y"],
        z=values["z"],
        size=values["size"],
        extra=extra,
    )


def read_map(path: str | os.PathLike[str], frames: tuple[Frame, ...] = ("robot",)) -> SemanticMap:
    """Read a semantic-map file; every problem is a :class:`SceneError` naming the file."""
    p = Path(path)
    data = read_bytes_capped(p, MAX_MAP_BYTES, "map file", SceneError)
    return parse_map(data, source=str(p), frames=frames)


def _number(value: float) -> str:
    # Shortest text that reads back as the same float: round trips are exact.
    text = repr(float(value))
    return "0.0" if text == "-0.0" else text


def format_map(smap: SemanticMap) -> str:
    """The XML text of a map, deterministic (objects in map order, fixed attribute order)."""
    lines = ['<?xml version="1.0" encoding="utf-8"?>', f'<semantic_map frame="{_esc(smap.frame)}">']
    for obj in smap.objects:
        attrs = [
            f'id="{obj.id}"',
            f'name="{_esc(obj.name)}"',
            f'color="{_esc(obj.color)}"',
            f'shape="{_esc(obj.shape)}"',
            *(f'{a}="{_number(getattr(obj, a))}"' for a in _FLOATS),
            *(f'{k}="{_esc(v)}"' for k, v in sorted(obj.extra.items())),
        ]
        lines.append("  <object " + " ".join(attrs) + "/>")
    lines.append("</semantic_map>")
    return "\n".join(lines) + "\n"


def _esc(text: str) -> str:
    return (
        text.replace("&", "&amp;")
        .replace("<", "&lt;")
        .replace(">", "&gt;")
        .replace('"', "&quot;")
        .replace("\n", "&#10;")
        .replace("\t", "&#9;")
        .replace("\r", "&#13;")
    )


def write_map(smap: SemanticMap, path: str | os.PathLike[str]) -> None:
    """Write a map atomically: the file is either the old one or the complete new one."""
    write_text_atomic(Path(path), format_map(smap))
