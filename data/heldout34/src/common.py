"""Shared helpers for the hand-written tables of blind set 34 (written only from contracts §1-§3)."""
import math
import os
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE_DIR = os.path.join(HERE, "..", "scenes")
CONTAINERS = {"bin", "basket", "box", "tray", "bowl", "bucket", "篮子", "盒子", "托盘", "桶", "碗"}
SCENES = {"sb": "sorting_bench", "pt": "picnic_table", "ct": "changing_table",
          "fj": "zh_fenjiantai", "cs": "zh_caitan"}
OBJ_SLOTS = ("Obj_location", "Obj_color", "Obj_size", "Obj_name")
DES_SLOTS = ("Des_name", "Des_location")


def load(key):
    root = ET.parse(os.path.join(SCENE_DIR, SCENES[key] + ".xml")).getroot()
    objs = {}
    for o in root.iter("object"):
        objs[int(o.get("id"))] = dict(id=int(o.get("id")), name=o.get("name"), color=o.get("color"),
                                      x=float(o.get("x")), y=float(o.get("y")), size=float(o.get("size")))
    for o in objs.values():
        o["container"] = o["name"] in CONTAINERS
        o["in"] = None
    for o in objs.values():
        if o["container"]:
            continue
        for c in objs.values():
            if c["container"] and math.hypot(o["x"] - c["x"], o["y"] - c["y"]) < c["size"] / 2:
                o["in"] = c["id"]
    return objs


# ---- answer builders: the same words under every slot a robot might ask ----
def O(text):
    return {s: text for s in OBJ_SLOTS}


def D(text):
    return {s: text for s in DES_SLOTS}


def Q(text):
    return {"Obj_qty": text}


def L(text):
    return {"location": text}


def A(*parts, **extra):
    out = {}
    for p in parts:
        out.update(p)
    out.update(extra)
    return out


# ---- expectations ----
def S(n, frm, to):
    return {"act": "sort", "count": n, "from": sorted(frm), "to": to}


def C(n):
    return {"act": "inform", "count": n}


def W(ids):
    return {"act": "inform", "objects": sorted(ids)}
