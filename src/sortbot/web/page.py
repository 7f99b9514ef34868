"""The console's page: ``static/index.html`` with the session's wording filled in (escaped).

Every sentence on the page comes from the console phrasebook (``data/phrases/web/<lang>.json``)
through the same :class:`~sortbot.dialogue.phrases.Phrasebook` the dialogue uses.
"""

from __future__ import annotations

import html
import json
import re
from importlib import resources

from sortbot import data_dir
from sortbot.dialogue.phrases import Phrasebook

#: Every key the page and the server use; a phrasebook missing one fails at start, not later.
UI_KEYS = (
    "title", "camera", "view3d", "conversation", "placeholder", "send", "you", "robot",
    "other_viewer", "trace", "trace_act", "trace_case", "trace_similarity", "trace_filled",
    "trace_map_match", "trace_missing", "trace_notes", "map", "col_id", "col_name", "col_color",
    "col_size", "col_xyz", "col_in", "container", "outcome", "outcome_none", "outcome_ok",
    "outcome_failed", "viewers", "floor_you", "floor_other", "floor_free", "busy", "connecting",
    "disconnected", "refused_malformed", "refused_too_long", "refused_rate", "refused_busy",
    "refused_floor", "refused_empty", "refused_starting", "refused_no_voice", "refused_not_heard",
    "mic", "mic_stop", "speak_replies", "spoken", "mic_denied", "robot_error", "forbidden", "starting",
)  # fmt: skip
_SLOT = re.compile(r"\{\{(ui:[a-z0-9_]+|lang|ui_json)\}\}")


def load_phrases(lang: str) -> Phrasebook:
    """The console phrasebook of ``lang``, checked to have every key."""
    book = Phrasebook.load(lang, data_dir() / "phrases" / "web" / f"{lang}.json")
    for key in UI_KEYS:
        book.say(key, error="{error}")  # raises DialogueError naming a missing key
    return book


def ui_phrases(book: Phrasebook) -> dict[str, str]:
    return {key: book.say(key, error="{error}") for key in UI_KEYS}


def render_index(book: Phrasebook, lang: str) -> str:
    """The page with its wording in ``lang``; the script gets the same phrases as JSON."""
    template = resources.files("sortbot.web").joinpath("static/index.html").read_text("utf-8")
    ui = ui_phrases(book)
    # Inside <script>, "<" would let a phrase close the element: JSON-escape it.
    ui_json = json.dumps(ui, ensure_ascii=False).replace("<", "\\u003c")

    def fill(m: re.Match[str]) -> str:
        slot = m.group(1)
        if slot == "lang":
            return html.escape(lang)
        if slot == "ui_json":
            return ui_json
        return html.escape(ui[slot[3:]])

    return _SLOT.sub(fill, template)
