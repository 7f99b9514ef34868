"""Semantic-map XML (contracts §1): safe reading, clear errors, stable round trips."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sortbot import data_dir
from sortbot.scene import SceneError, SceneObject, SemanticMap, format_map, parse_map, read_map
from sortbot.scene.xml_io import MAX_MAP_BYTES, write_map

GOOD = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="apple"  color="red"   shape="sphere" x="0.420" y="0.050"  z="0.700" size="0.090"/>
  <object id="6" name="basket" color="brown" shape="box"    x="0.100" y="0.450"  z="0.650" size="0.300"/>
</semantic_map>
"""


def test_reads_the_contract_example() -> None:
    m = parse_map(GOOD)
    assert m.frame == "robot"
    assert [o.id for o in m] == [1, 6]
    assert m.by_id(6).name == "basket" and m.by_id(1).size == pytest.approx(0.09)


def test_round_trip_is_stable(tmp_path: Path) -> None:
    m = parse_map(GOOD)
    path = tmp_path / "m.xml"
    write_map(m, path)
    again = read_map(path)
    assert again == m
    assert format_map(again) == path.read_text(encoding="utf-8")


def test_unknown_attributes_and_children_are_kept_or_ignored() -> None:
    text = GOOD.replace('size="0.090"/>', 'size="0.090" grasp="top"><note>x</note></object>')
    m = parse_map(text)
    assert m.by_id(1).extra == {"grasp": "top"}
    assert 'grasp="top"' in format_map(m)


def test_chinese_values_are_kept() -> None:
    m = parse_map(
        GOOD.replace('name="apple"', 'name="苹果"').replace('color="red"', 'color="红色"')
    )
    assert m.by_id(1).name == "苹果" and m.by_id(1).color == "红色"


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (('x="0.420"', 'x="abc"'), "attribute 'x' = 'abc' is not a number"),
        (('x="0.420"', 'x="nan"'), "attribute 'x' = 'nan' is not a finite number"),
        ((' color="red"  ', " "), "attribute 'color' is missing"),
        (('id="6"', 'id="1"'), "attribute 'id' = 1 is not unique"),
        (('id="6"', 'id="-3"'), "attribute 'id' = '-3' is not a positive integer"),
        (('size="0.300"', 'size="-1"'), "attribute 'size' = -1.0 m is not a real object's size"),
        (('size="0.300"', 'size="0"'), "<object> #2: attribute 'size' = 0.0 m is not a real"),
        (('x="0.100"', 'x="1e6"'), "<object> #2: attribute 'x' = 1000000.0 m is far outside"),
        (('id="6"', 'id="²"'), "attribute 'id' = '²' is not a positive integer"),
        (('id="6"', 'id="６"'), "attribute 'id' = '６' is not a positive integer"),
        (("</semantic_map>", ""), "not well-formed XML"),
    ],
)
def test_bad_files_name_the_problem(change: tuple[str, str], message: str) -> None:
    with pytest.raises(SceneError, match=r"<object>|root|XML") as info:
        parse_map(GOOD.replace(*change, 1), source="m.xml")
    assert message in str(info.value)
    assert str(info.value).startswith("m.xml")


def test_wrong_root_is_named() -> None:
    with pytest.raises(SceneError, match="root element is <map>, expected <semantic_map>"):
        parse_map(GOOD.replace("semantic_map", "map"))


def test_entities_and_dtds_are_refused() -> None:
    bomb = (
        '<?xml version="1.0"?><!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;">]>'
        "<semantic_map>&lol2;</semantic_map>"
    )
    with pytest.raises(SceneError, match="refused XML construct"):
        parse_map(bomb)
    xxe = (
        '<?xml version="1.0"?><!DOCTYPE r [<!ENTITY x SYSTEM "file:///etc/passwd">]>'
        "<semantic_map>&x;</semantic_map>"
    )
    with pytest.raises(SceneError, match="refused XML construct"):
        parse_map(xxe)


def test_size_limit_and_missing_files(tmp_path: Path) -> None:
    with pytest.raises(SceneError, match="larger than"):
        parse_map(b" " * (MAX_MAP_BYTES + 1))
    with pytest.raises(SceneError, match="no such file"):
        read_map(tmp_path / "nope.xml")
    with pytest.raises(SceneError, match="is a directory"):
        read_map(tmp_path)


def test_bundled_scenes_read() -> None:
    for path in sorted((data_dir() / "scenes").glob("*.xml")):
        assert len(read_map(path)) > 0, path


words = st.text(alphabet=st.characters(blacklist_categories=("Cs", "Cc")), min_size=1, max_size=12)
coords = st.floats(min_value=-10, max_value=10, allow_nan=False)


@st.composite
def maps(draw: st.DrawFn) -> SemanticMap:
    n = draw(st.integers(0, 6))
    ids = draw(st.lists(st.integers(1, 10_000), min_size=n, max_size=n, unique=True))
    objs = tuple(
        SceneObject(
            id=i,
            name=draw(words).strip().lower() or "x",
            color=draw(words).strip().lower() or "x",
            shape="sphere",
            x=draw(coords),
            y=draw(coords),
            z=draw(coords),
            size=draw(st.floats(min_value=0, max_value=2, exclude_min=True)),
        )
        for i in ids
    )
    return SemanticMap(objs)


@settings(max_examples=150, deadline=None)
@given(maps())
def test_any_valid_map_round_trips(m: SemanticMap) -> None:
    assert parse_map(format_map(m)) == m


@settings(max_examples=300, deadline=None)
@given(st.one_of(st.binary(max_size=400), st.text(max_size=400)))
def test_random_bytes_never_crash(data: bytes | str) -> None:
    try:
        parse_map(data)
    except SceneError:
        pass


@settings(max_examples=200, deadline=None)
@given(
    st.dictionaries(
        st.sampled_from(["id", "name", "color", "shape", "x", "y", "z", "size", "q"]),
        st.text(max_size=8),
    )
)
def test_random_attributes_never_crash(attrs: dict[str, str]) -> None:
    from xml.sax.saxutils import quoteattr

    body = " ".join(f"{k}={quoteattr(v)}" for k, v in attrs.items())
    try:
        parse_map(f"<semantic_map><object {body}/></semantic_map>")
    except SceneError:
        pass


def test_frames_and_encodings_name_the_problem() -> None:
    body = '<object id="1" name="a" color="red" shape="s" x="0.4" y="0" z="0.7" size="0.1"/>'
    with pytest.raises(SceneError, match="'frame' = 'mars' is not a known frame"):
        parse_map(f'<semantic_map frame="mars">{body}</semantic_map>')
    with pytest.raises(SceneError, match="the map is in the camera frame; this needs the robot"):
        parse_map(f'<semantic_map frame="camera">{body}</semantic_map>')
    camera = parse_map(f'<semantic_map frame="camera">{body}</semantic_map>', frames=("camera",))
    assert camera.frame == "camera" and len(camera) == 1
    with pytest.raises(SceneError, match="cannot decode XML"):
        parse_map(f'<?xml version="1.0" encoding="klingon"?><semantic_map>{body}</semantic_map>')


def test_dev_zero_is_capped() -> None:
    with pytest.raises(SceneError, match="larger than"):
        read_map("/dev/zero")
