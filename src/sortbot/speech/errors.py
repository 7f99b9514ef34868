"""Errors of the speech package; ``kind`` says what went wrong so callers choose the wording."""

from __future__ import annotations

from typing import Literal

from sortbot.errors import SortbotError, missing_extra_message

SpeechErrorKind = Literal[
    "missing_extra",  # a Python package of the `speech` extra is not installed
    "missing_tool",  # a program (espeak-ng) is not on PATH
    "no_device",  # no microphone or speaker
    "bad_audio",  # a WAV file that is corrupt, empty or of an unsupported kind
    "bad_path",  # an input that does not exist or an output folder that cannot be written
    "no_model",  # no recogniser model for the language (or a model folder that is not one)
    "synthesis",  # the synthesiser failed
    "recognition",  # the recogniser failed
]


class SpeechError(SortbotError, RuntimeError):
    """Speech in or out could not be done; the message is one line naming the problem."""

    def __init__(self, kind: SpeechErrorKind, message: str) -> None:
        super().__init__(message)
        self.kind: SpeechErrorKind = kind


def missing_extra(module: str) -> SpeechError:
    """The one line for a missing package of the ``speech`` extra."""
    return SpeechError("missing_extra", missing_extra_message("speech", module, "speech"))
