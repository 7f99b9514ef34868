"""Compact notation for the hand-written tables of blind set 26.

E(dataset, scene, kind, say, expect, ans=None, chk=None, tchk=None)
  expect: S(count, from_ids, to_id) | N(count) | W(ids)
  ans:    O(...) object answers under every object slot, D(...) destination answers under both
          destination slots, Q(...) quantity, L(...) the `location` slot of a question;
          combine with |
  chk:    expression over the scene `s` (tools/scene.py) that re-derives `from` (or the
          objects of a what/where answer); build.py compares it.
  tchk:   expression that re-derives `to`.
"""

EPISODES = []


def S(count, frm, to):
    return {"act": "sort", "count": count, "from": list(frm), "to": to}


def N(count):
    return {"act": "inform", "count": count}


def W(ids):
    return {"act": "inform", "objects": list(ids)}


def O(text, loc=None, col=None, size=None, name=None):
    return {"Obj_location": loc or text, "Obj_color": col or text,
            "Obj_size": size or text, "Obj_name": name or text}


def D(text, loc=None, name=None):
    return {"Des_name": name or text, "Des_location": loc or text}


def Q(text):
    return {"Obj_qty": text}


def L(text):
    return {"location": text}


def E(ds, scene, kind, say, expect, ans=None, chk=None, tchk=None):
    EPISODES.append({"dataset": ds, "scene": scene, "kind": kind, "say": say,
                     "expect": expect, "answers": dict(ans or {}), "chk": chk, "tchk": tchk})
