#!/usr/bin/env python3
"""Validate evaluation-episode files (contracts §3) and the scenes they use (contracts §1).

    python data/eval/check.py data/eval/*.jsonl

Standard library only. Prints one line per problem (``FILE:LINE: problem``) and exits 1 if
there is any; otherwise prints the number of episodes per file, language and dataset.

Checked: every line is a JSON object with ``id`` (unique over all files given), ``lang``
(en|zh), ``dataset`` (1-4), ``scene`` (a file relative to the JSONL file's folder that parses as
a semantic map), ``say`` (non-empty), ``answers`` (slot name -> non-empty string, slot names of
contracts §2) and ``expect`` (sort: count >= 1, count <= len(from), ``from`` distinct existing
non-container ids, ``to`` an existing container; inform: ``count`` >= 0 or ``objects`` a list of
distinct existing non-container ids). An id shaped like ``en-1-001`` must agree with ``lang``
and ``dataset``. The optional ``case`` must name a case of ``src/sortbot/data/cases/<lang>.json``.
Containers are the names of the lexicon's ``container`` category (src/sortbot/data/lexicon/concepts.json,
English and Chinese words), so a Chinese-valued scene (``name="篮子"``) is checked too.
"""

from __future__ import annotations

import json
import math
import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

HERE = Path(__file__).resolve().parent
# The runtime data the package ships (case bases, lexicon), read as plain files.
DATA = HERE.parent.parent / "src" / "sortbot" / "data"
SLOTS = {
    "location",
    "interrogative",
    "Obj_qty",
    "Obj_name",
    "Obj_location",
    "Obj_color",
    "Obj_size",
    "Des_name",
    "Des_location",
}
REQUIRED = ("id", "name", "color", "shape", "x", "y", "z", "size")
ID_SHAPE = re.compile(r"^(en|zh)-([1-4])-\d+$")
FALLBACK_CONTAINERS = {"basket", "box", "bin", "tray", "bowl", "bucket", "container"}


def container_words() -> set[str]:
    """Every word (English or Chinese) that names a container in the lexicon."""
    words = set(FALLBACK_CONTAINERS)
    try:
        lex = json.loads((DATA / "lexicon" / "concepts.json").read_text(encoding="utf-8"))
        members = lex["categories"]["container"]["members"]
        for name in members:
            entry = lex["names"].get(name, {})
            words.add(name)
            words.update(w.lower() for w in entry.get("en", []))
            words.update(entry.get("zh", []))
    except (OSError, ValueError, KeyError, TypeError):
        pass
    return words


def case_ids(lang: str, cache: dict[str, set[str] | None]) -> set[str] | None:
    if lang not in cache:
        try:
            raw = json.loads((DATA / "cases" / f"{lang}.json").read_text(encoding="utf-8"))
            cache[lang] = {c["id"] for c in raw["cases"]}
        except (OSError, ValueError, KeyError, TypeError):
            cache[lang] = None
    return cache[lang]


def load_scene(path: Path, containers: set[str]) -> tuple[dict[int, bool] | None, list[str]]:
    """Object id -> is-container, and the problems of the file (contracts §1)."""
    problems: list[str] = []
    try:
        root = ET.parse(path).getroot()
    except FileNotFoundError:
        return None, [f"scene {path} does not exist"]
    except (ET.ParseError, OSError) as err:
        return None, [f"scene {path} is not well-formed XML ({err})"]
    if root.tag != "semantic_map":
        return None, [f"scene {path}: root element is <{root.tag}>, expected <semantic_map>"]
    objects: dict[int, bool] = {}
    for n, elem in enumerate(root.findall("object"), start=1):
        where = f"scene {path}: <object> #{n}"
        missing = [a for a in REQUIRED if a not in elem.attrib]
        if missing:
            problems.append(f"{where}: missing attribute(s) {', '.join(missing)}")
            continue
        raw_id = elem.get("id", "").strip()
        if not raw_id.isdigit() or int(raw_id) <= 0:
            problems.append(f"{where}: id {raw_id!r} is not a positive integer")
            continue
        for a in ("x", "y", "z", "size"):
            try:
                v = float(elem.get(a, ""))
                if not math.isfinite(v) or (a == "size" and v < 0):
                    raise ValueError
            except ValueError:
                problems.append(f"{where}: attribute {a}={elem.get(a)!r} is not a valid number")
        for a in ("name", "color", "shape"):
            if not elem.get(a, "").strip():
                problems.append(f"{where}: attribute {a} is empty")
        oid = int(raw_id)
        if oid in objects:
            problems.append(f"{where}: id {oid} is not unique")
        objects[oid] = elem.get("name", "").strip().lower() in containers
    if not objects:
        problems.append(f"scene {path}: no objects")
    return objects, problems


def is_int(v: object) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def check_ids(value: object, what: str, objects: dict[int, bool] | None) -> list[str]:
    if not isinstance(value, list) or not all(is_int(i) for i in value):
        return [f"'{what}' must be a list of integer object ids"]
    out = []
    if len(set(value)) != len(value):
        out.append(f"'{what}' lists an id twice")
    if objects is not None:
        for i in value:
            if i not in objects:
                out.append(f"'{what}' id {i} is not in the scene")
            elif objects[i]:
                out.append(f"'{what}' id {i} is a container")
    return out


def check_episode(
    ep: object, folder: Path, scenes: dict, containers: set[str], cases: dict
) -> list[str]:
    if not isinstance(ep, dict):
        return ["an episode must be a JSON object"]
    out: list[str] = []
    for key in ("id", "lang", "scene", "say"):
        if not isinstance(ep.get(key), str) or not ep[key].strip():
            out.append(f"'{key}' must be a non-empty string")
    lang = ep.get("lang")
    if isinstance(lang, str) and lang not in ("en", "zh"):
        out.append(f"'lang' must be 'en' or 'zh', got {lang!r}")
    ds = ep.get("dataset")
    if not is_int(ds) or ds not in (1, 2, 3, 4):
        out.append(f"'dataset' must be 1, 2, 3 or 4, got {ds!r}")
    m = ID_SHAPE.match(ep["id"]) if isinstance(ep.get("id"), str) else None
    if m and (m.group(1) != lang or int(m.group(2)) != ds):
        out.append(f"id {ep['id']!r} disagrees with lang {lang!r} / dataset {ds!r}")
    answers = ep.get("answers")
    if not isinstance(answers, dict):
        out.append("'answers' must be an object")
    else:
        for k, v in answers.items():
            if k not in SLOTS:
                out.append(f"'answers' has unknown slot {k!r}")
            if not isinstance(v, str) or not v.strip():
                out.append(f"'answers.{k}' must be a non-empty string")
    if "case" in ep:
        known = case_ids(lang, cases) if isinstance(lang, str) else None
        if not isinstance(ep["case"], str):
            out.append("'case' must be a string")
        elif known is not None and ep["case"] not in known:
            out.append(f"'case' {ep['case']!r} is not a case of sortbot/data/cases/{lang}.json")
    objects = None
    if isinstance(ep.get("scene"), str) and ep["scene"].strip():
        path = (folder / ep["scene"]).resolve()
        if path not in scenes:
            scenes[path] = load_scene(path, containers)
            for p in scenes[path][1]:
                out.append(p)  # reported once, at the first episode using the scene
        objects = scenes[path][0]
        if objects is None and not scenes[path][1]:
            out.append(f"scene {path} is unusable")
    exp = ep.get("expect")
    if not isinstance(exp, dict):
        return [*out, "'expect' must be an object"]
    act = exp.get("act")
    if act == "sort":
        extra = set(exp) - {"act", "count", "from", "to"}
        if extra:
            out.append(f"'expect' (sort) has unknown key(s) {sorted(extra)}")
        count, frm, to = exp.get("count"), exp.get("from"), exp.get("to")
        if not is_int(count) or count < 1:
            out.append("'expect.count' must be a positive integer for a sort")
        out += check_ids(frm, "expect.from", objects)
        if is_int(count) and isinstance(frm, list) and count > len(set(frm)):
            out.append(f"'expect.count' {count} is larger than 'expect.from' ({len(set(frm))} ids)")
        if not is_int(to):
            out.append("'expect.to' must be an integer object id")
        elif objects is not None:
            if to not in objects:
                out.append(f"'expect.to' id {to} is not in the scene")
            elif not objects[to]:
                out.append(f"'expect.to' id {to} is not a container")
        if isinstance(frm, list) and to in frm:
            out.append("'expect.to' is also in 'expect.from'")
    elif act == "inform":
        has_c, has_o = "count" in exp, "objects" in exp
        if has_c == has_o:
            out.append("an inform 'expect' needs exactly one of 'count' and 'objects'")
        extra = set(exp) - {"act", "count", "objects"}
        if extra:
            out.append(f"'expect' (inform) has unknown key(s) {sorted(extra)}")
        if has_c and (not is_int(exp["count"]) or exp["count"] < 0):
            out.append("'expect.count' must be a non-negative integer")
        if has_o:
            out += check_ids(exp["objects"], "expect.objects", objects)
    else:
        out.append(f"'expect.act' must be 'sort' or 'inform', got {act!r}")
    return out


def main(argv: list[str]) -> int:
    if not argv:
        print("usage: python data/eval/check.py FILE.jsonl [FILE.jsonl ...]", file=sys.stderr)
        return 2
    containers = container_words()
    scenes: dict = {}
    cases: dict = {}
    seen: dict[str, str] = {}
    problems = 0
    summary: list[str] = []
    for name in argv:
        path = Path(name)
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as err:
            print(f"{name}: cannot read ({err})")
            problems += 1
            continue
        counts: dict[tuple[str, int], int] = {}
        for number, line in enumerate(text.split("\n"), start=1):
            if not line.strip():
                if number < len(text.split("\n")):
                    print(f"{name}:{number}: empty line")
                    problems += 1
                continue
            try:
                ep = json.loads(line)
            except json.JSONDecodeError as err:
                print(f"{name}:{number}: malformed JSON ({err.msg} at column {err.colno})")
                problems += 1
                continue
            found = check_episode(ep, path.resolve().parent, scenes, containers, cases)
            if isinstance(ep, dict) and isinstance(ep.get("id"), str):
                where = f"{name}:{number}"
                if ep["id"] in seen:
                    found.append(f"id {ep['id']!r} already used at {seen[ep['id']]}")
                else:
                    seen[ep["id"]] = where
                if is_int(ep.get("dataset")):
                    key = (str(ep.get("lang")), ep["dataset"])
                    counts[key] = counts.get(key, 0) + 1
            for p in found:
                print(f"{name}:{number}: {p}")
            problems += len(found)
        per = ", ".join(f"{lang} d{ds}: {n}" for (lang, ds), n in sorted(counts.items()))
        summary.append(f"{name}: {sum(counts.values())} episodes ({per})")
    if problems:
        print(f"{problems} problem(s)")
        return 1
    for s in summary:
        print(s)
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
