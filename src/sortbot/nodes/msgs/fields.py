"""How a message's fields are typed: ROS 2 primitive kinds as ``Annotated`` aliases, so a frozen
dataclass is at once the Python type, the CDR layout and the ``.msg`` definition.

>>> from dataclasses import dataclass
>>> @message("example_msgs/msg/Pair")
... @dataclass(frozen=True)
... class Pair:
...     a: U32 = 0
...     b: Str = ""
>>> definition(Pair)
'uint32 a\\nstring b\\n'
"""

from __future__ import annotations

import dataclasses
import typing
from dataclasses import dataclass
from typing import Annotated, Literal, TypeVar, get_args, get_origin

Primitive = Literal[
    "bool",
    "byte",
    "char",
    "int8",
    "uint8",
    "int16",
    "uint16",
    "int32",
    "uint32",
    "int64",
    "uint64",
    "float32",
    "float64",
    "string",
]

#: ``struct`` format and size of each fixed-size primitive (little-endian CDR).
STRUCT: dict[str, tuple[str, int]] = {
    "bool": ("?", 1),
    "byte": ("B", 1),
    "char": ("B", 1),
    "int8": ("b", 1),
    "uint8": ("B", 1),
    "int16": ("h", 2),
    "uint16": ("H", 2),
    "int32": ("i", 4),
    "uint32": ("I", 4),
    "int64": ("q", 8),
    "uint64": ("Q", 8),
    "float32": ("f", 4),
    "float64": ("d", 8),
}


@dataclass(frozen=True)
class Prim:
    """A primitive field (``count`` None), a sequence (``count`` 0) or a fixed array."""

    kind: Primitive
    count: int | None = None


@dataclass(frozen=True)
class Blob:
    """``uint8[]`` carried as ``bytes``: the fast path for images and clouds."""


Bool = Annotated[bool, Prim("bool")]
U8 = Annotated[int, Prim("uint8")]
I32 = Annotated[int, Prim("int32")]
U32 = Annotated[int, Prim("uint32")]
F64 = Annotated[float, Prim("float64")]
Str = Annotated[str, Prim("string")]
Bytes = Annotated[bytes, Blob()]
F64s = Annotated[tuple[float, ...], Prim("float64", 0)]
U32s = Annotated[tuple[int, ...], Prim("uint32", 0)]
Strs = Annotated[tuple[str, ...], Prim("string", 0)]


F64x9 = Annotated[tuple[float, ...], Prim("float64", 9)]  # float64[9]
F64x12 = Annotated[tuple[float, ...], Prim("float64", 12)]  # float64[12]


@dataclass(frozen=True)
class Field:
    """One field of a message: a primitive, a byte blob, or a nested message (``nested``),
    single (``count`` None), a sequence (0) or a fixed array (n)."""

    name: str
    prim: Prim | None = None
    blob: bool = False
    nested: type | None = None
    count: int | None = None

    def __post_init__(self) -> None:
        if (self.prim is not None) + self.blob + (self.nested is not None) != 1:
            raise TypeError(f"field {self.name}: one of a primitive, a blob or a message")

    @property
    def message(self) -> type:
        """The nested message type of a field that is neither a primitive nor a blob."""
        if self.nested is None:
            raise TypeError(f"field {self.name} holds no message")
        return self.nested


T = TypeVar("T")
_TYPENAME = "__ros_typename__"


def message(typename: str) -> typing.Callable[[type[T]], type[T]]:
    """Mark a frozen dataclass as the ROS 2 message ``pkg/msg/Name``."""

    def mark(cls: type[T]) -> type[T]:
        setattr(cls, _TYPENAME, typename)
        return cls

    return mark


def typename(cls: type) -> str:
    """``pkg/msg/Name`` of a message class."""
    name = getattr(cls, _TYPENAME, None)
    if not isinstance(name, str):
        raise TypeError(f"{cls.__name__} is not a message class")
    return name


def dds_typename(cls: type) -> str:
    """The name ROS 2 RMWs use on DDS: ``pkg::msg::dds_::Name_``."""
    pkg, sub, name = typename(cls).split("/")
    return f"{pkg}::{sub}::dds_::{name}_"


def is_message(cls: object) -> bool:
    return isinstance(cls, type) and hasattr(cls, _TYPENAME)


_FIELDS: dict[type, tuple[Field, ...]] = {}


def fields(cls: type) -> tuple[Field, ...]:
    """The fields of a message class in declaration order."""
    known = _FIELDS.get(cls)
    if known is None:
        known = _FIELDS[cls] = _fields(cls)
    return known


def _fields(cls: type) -> tuple[Field, ...]:
    hints = typing.get_type_hints(cls, include_extras=True)
    out = []
    for f in dataclasses.fields(cls):
        hint = hints[f.name]
        if get_origin(hint) is Annotated:
            meta = get_args(hint)[1]
            if isinstance(meta, Blob):
                out.append(Field(f.name, blob=True))
            elif isinstance(meta, Prim):
                out.append(Field(f.name, prim=Prim(meta.kind), count=meta.count))
            else:
                raise TypeError(f"{cls.__name__}.{f.name}: unknown annotation {meta!r}")
        elif is_message(hint):
            out.append(Field(f.name, nested=hint))
        elif get_origin(hint) is tuple and is_message(get_args(hint)[0]):
            out.append(Field(f.name, nested=get_args(hint)[0], count=0))
        else:
            raise TypeError(f"{cls.__name__}.{f.name}: {hint!r} is not a message field type")
    return tuple(out)


def _type_text(field: Field, owner: type) -> str:
    if field.blob:
        return "uint8[]"
    if field.prim is not None:
        base: str = field.prim.kind
    else:
        pkg, _, name = typename(field.message).split("/")
        base = name if pkg == typename(owner).split("/")[0] else f"{pkg}/{name}"
    if field.count is None:
        return base
    return f"{base}[]" if field.count == 0 else f"{base}[{field.count}]"


def definition(cls: type) -> str:
    """The ``.msg`` text of a message class (fields only, as ROS 2 writes it)."""
    doc = getattr(cls, "__msg_comment__", "")
    head = "".join(f"# {line}\n".replace("# \n", "#\n") for line in doc.splitlines())
    return head + "".join(f"{_type_text(f, cls)} {f.name}\n" for f in fields(cls))


def dependencies(cls: type) -> tuple[type, ...]:
    """Every message type ``cls`` uses, directly or not, each once, depth first."""
    seen: list[type] = []

    def visit(c: type) -> None:
        for f in fields(c):
            if f.nested is not None and f.nested not in seen:
                seen.append(f.nested)
                visit(f.nested)

    visit(cls)
    return tuple(seen)


def full_definition(cls: type) -> str:
    """The ``ros2msg`` schema text: the type's definition, then each dependency after a
    ``MSG:`` separator (what rosbag2 and Foxglove read)."""
    parts = [definition(cls)]
    for dep in dependencies(cls):
        parts.append("=" * 80 + f"\nMSG: {typename(dep).replace('/msg/', '/')}\n" + definition(dep))
    return "\n".join(parts)
