"""Pronunciations for the recogniser's dictionary: from the model's dictionary, else generated.

A word the dictionary lacks (a new object name) gets phones from espeak-ng's IPA, mapped to
the CMU phone set the en-us acoustic model uses; no word of the language model is dropped.
"""

from __future__ import annotations

import re
import subprocess
from collections.abc import Iterable, Mapping
from pathlib import Path

from sortbot.speech.errors import SpeechError
from sortbot.speech.synth import espeak_program

Dictionary = Mapping[str, tuple[str, ...]]  # word -> pronunciations (space-separated phones)

#: IPA (as espeak-ng writes it for en-us) -> CMU phones; longest symbol first when matching.
IPA_TO_CMU = {
    "aɪə": "AY ER",
    "aʊ": "AW",
    "aɪ": "AY",
    "eɪ": "EY",
    "oʊ": "OW",
    "ɔɪ": "OY",
    "ɑːɹ": "AA R",
    "ɔːɹ": "AO R",
    "ɛɹ": "EH R",
    "ɪɹ": "IH R",
    "ʊɹ": "UH R",
    "ɜː": "ER",
    "ɚ": "ER",
    "ɑː": "AA",
    "ɑ": "AA",
    "ɒ": "AA",
    "æ": "AE",
    "ʌ": "AH",
    "ə": "AH",
    "ɐ": "AH",
    "ɔː": "AO",
    "ɔ": "AO",
    "ɛ": "EH",
    "e": "EH",
    "ɪ": "IH",
    "ᵻ": "IH",
    "iː": "IY",
    "i": "IY",
    "o": "OW",
    "ʊ": "UH",
    "uː": "UW",
    "u": "UW",
    "a": "AA",
    "tʃ": "CH",
    "dʒ": "JH",
    "b": "B",
    "d": "D",
    "ð": "DH",
    "f": "F",
    "ɡ": "G",
    "g": "G",
    "h": "HH",
    "k": "K",
    "l": "L",
    "m": "M",
    "n": "N",
    "ŋ": "NG",
    "p": "P",
    "ɹ": "R",
    "r": "R",
    "s": "S",
    "ʃ": "SH",
    "t": "T",
    "ɾ": "T",
    "θ": "TH",
    "v": "V",
    "w": "W",
    "j": "Y",
    "z": "Z",
    "ʒ": "ZH",
    "x": "K",
    "ʔ": "",
}
_SYMBOLS = sorted(IPA_TO_CMU, key=len, reverse=True)
_IGNORED = set("ˈˌː.‿-_ ")


def ipa_to_cmu(ipa: str) -> str:
    """CMU phones for an IPA string (stress and length marks dropped).

    >>> ipa_to_cmu("kˈiːwiː")
    'K IY W IY'
    >>> ipa_to_cmu("wˈʌstɚ")
    'W AH S T ER'
    """
    phones: list[str] = []
    i = 0
    while i < len(ipa):
        if ipa[i] in _IGNORED:
            i += 1
            continue
        sym = next((s for s in _SYMBOLS if ipa.startswith(s, i)), None)
        if sym is None:  # a symbol with no CMU counterpart: skip it, keep the rest of the word
            i += 1
            continue
        if IPA_TO_CMU[sym]:
            phones.append(IPA_TO_CMU[sym])
        i += len(sym)
    return " ".join(phones)


def read_dictionary(path: Path, words: Iterable[str] | None = None) -> dict[str, tuple[str, ...]]:
    """A CMU-style dictionary (``word(2) PH ON ES``); with ``words``, only those entries."""
    wanted = set(words) if words is not None else None
    out: dict[str, list[str]] = {}
    try:
        with path.open(encoding="utf-8", errors="replace") as f:
            for line in f:
                head, _, phones = line.strip().partition(" ")
                word = re.sub(r"\(\d+\)$", "", head)
                if phones and (wanted is None or word in wanted):
                    out.setdefault(word, []).append(phones.strip())
    except OSError as err:
        raise SpeechError(
            "no_model", f"{path}: cannot read the pronunciation dictionary ({err})"
        ) from None
    return {w: tuple(p) for w, p in out.items()}


def espeak_pronunciations(words: Iterable[str], voice: str = "en-us") -> dict[str, str]:
    """CMU phones for each word through espeak-ng's IPA (one call for all of them)."""
    todo = sorted(set(words))
    if not todo:
        return {}
    try:
        done = subprocess.run(
            [espeak_program(), "-q", "-v", voice, "--ipa", "--sep=", "-b", "1"],
            input="\n".join(todo).encode("utf-8"),
            capture_output=True,
            timeout=60,
            check=True,
        )
    except (OSError, subprocess.SubprocessError) as err:
        raise SpeechError(
            "missing_tool", f"espeak-ng could not make pronunciations: {err}"
        ) from None
    lines = [ln.strip() for ln in done.stdout.decode("utf-8", "replace").splitlines()]
    lines = [ln for ln in lines if ln]
    out: dict[str, str] = {}
    if len(lines) == len(todo):
        out = {w: ipa_to_cmu(ipa) for w, ipa in zip(todo, lines, strict=True)}
    else:  # espeak joined or split lines: ask word by word
        for w in todo:
            one = subprocess.run(
                [espeak_program(), "-q", "-v", voice, "--ipa", "--", w],
                capture_output=True,
                timeout=30,
                check=False,
            )
            out[w] = ipa_to_cmu(one.stdout.decode("utf-8", "replace").strip())
    return {w: p for w, p in out.items() if p}


def letters(word: str, known: Dictionary) -> str:
    """Spell a word out from single letters the dictionary knows (the last resort)."""
    parts = [known[ch][0] for ch in word if ch in known]
    return " ".join(parts)


def complete_dictionary(
    words: Iterable[str], known: Dictionary, generate: bool = True
) -> tuple[dict[str, tuple[str, ...]], tuple[str, ...]]:
    """Pronunciations for every word: the dictionary's, else generated; and the generated ones.

    Raises :class:`SpeechError` naming the words no pronunciation could be found for.
    """
    words = sorted(set(words))
    out = {w: known[w] for w in words if w in known}
    missing = [w for w in words if w not in out]
    made = espeak_pronunciations(missing) if generate and missing else {}
    for w in missing:
        phones = made.get(w) or letters(w, known)
        if phones:
            out[w] = (phones,)
    lost = [w for w in missing if w not in out]
    if lost:
        raise SpeechError("recognition", f"no pronunciation for: {', '.join(lost)}")
    return out, tuple(w for w in missing)
