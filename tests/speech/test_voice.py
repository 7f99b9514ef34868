"""Talking to the robot by voice: WAV turns in, WAV replies out, the microphone path with a
request split by a pause, the confidence rule, and bad input (issue 12)."""

from __future__ import annotations

import json
import subprocess
import sys
import wave
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from sortbot import data_dir
from sortbot.language.lexicon import Lexicon
from sortbot.language.registry import load_language
from sortbot.reasoning.learning import CaseBase
from sortbot.scene.model import SceneObject, SemanticMap
from sortbot.scene.xml_io import read_map
from sortbot.speech.audio import RATE, Audio, mix_at_snr, silence, with_floor, write_wav
from sortbot.speech.corpus import CorpusBuilder
from sortbot.speech.endpoint import Endpointing
from sortbot.speech.errors import SpeechError
from sortbot.speech.recognizer import AsrModel, DomainRecognizer, default_model
from sortbot.speech.synth import EspeakSynthesizer, speak
from sortbot.speech.voice import Listener, microphone_turns
from tests.speech.conftest import needs_asr, needs_espeak

SCENE = data_dir() / "scenes" / "platform.xml"


@pytest.fixture(scope="module")
def listener() -> Listener:
    lexicon = Lexicon.load()
    cases = CaseBase.load(load_language("en", lexicon))
    builder = CorpusBuilder("en", lexicon, cases)
    return Listener(DomainRecognizer(builder, AsrModel.english(), read_map(SCENE)))


def _say(text: str) -> Audio:
    return speak(EspeakSynthesizer("en", 150, 50), text)


def _stereo_44k(path: Path, audio: Audio) -> None:
    a = audio.at(44100)
    pcm = (np.repeat(a.samples[:, None], 2, axis=1) * 32767).astype("<i2").tobytes()
    with wave.open(str(path), "wb") as w:
        w.setnchannels(2)
        w.setsampwidth(2)
        w.setframerate(44100)
        w.writeframes(pcm)


def sortbot(*args: str, stdin: str = "") -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "sortbot", *args],
        input=stdin,
        capture_output=True,
        text=True,
        timeout=300,
    )


class FakeMicrophone:
    """Plays a prepared recording as if it came from a microphone, frame by frame."""

    rate = RATE

    def __init__(self, audio: Audio) -> None:
        self.audio = audio

    def frames(self, frame_bytes: int) -> Iterator[bytes]:
        pcm = self.audio.pcm16()
        for i in range(0, len(pcm) - frame_bytes + 1, frame_bytes):
            yield pcm[i : i + frame_bytes]

    def pause(self, paused: bool) -> None:
        pass


@needs_asr
def test_a_request_split_by_a_pause_is_one_turn(listener: Listener) -> None:
    """The paper's problem: a long pause cut the request. The fragment reads as unfinished
    ("... put them in the"), so it waits and is joined to what follows; nothing answers it
    alone. (espeak's last word before a pause is the least stable: "put the small green apples
    into the" was heard "... you to all the" or "... into" depending on speed and pitch; this
    fragment is heard "... put them into" at 140-160 wpm, pitch 40-50.)"""
    timing = Endpointing(pause=0.4, merge_window=1.5)
    stream = (
        silence(0.5)
        + _say("grab the small green apples and put them in the")
        + silence(0.9)
        + _say("right basket")
        + silence(2.0)
    )
    turns = list(microphone_turns(listener, FakeMicrophone(stream), timing))
    assert len(turns) == 1
    assert turns[0].parts == 2
    heard = turns[0].recognition  # what was heard (whether confident enough is another test)
    assert heard is not None and heard.text.endswith("right basket")
    assert "apples" in heard.text


@needs_asr
def test_a_finished_sentence_is_answered_without_waiting(listener: Listener) -> None:
    timing = Endpointing(pause=0.4, merge_window=1.5)
    first, second = "put the big red apple into the left basket", "two of them"
    stream = silence(0.3) + _say(first) + silence(0.8) + _say(second) + silence(2.0)
    turns = list(microphone_turns(listener, FakeMicrophone(stream), timing))
    assert len(turns) == 2 and all(t.parts == 1 for t in turns)
    heard = turns[0].recognition  # the first sentence alone ("left" is at times heard "lift")
    assert heard is not None and heard.text.startswith("put") and heard.text.endswith("basket")


@needs_asr
def test_noise_is_not_forced_into_a_command(listener: Listener) -> None:
    rng = np.random.default_rng(3)
    babble = Audio((0.3 * rng.standard_normal(RATE * 2)).astype(np.float32))
    heard = listener.hear(babble, "noise")
    assert heard.text is None, heard.recognition  # "say again", never an action
    assert heard.recognition is not None


def _brown(rng: np.random.Generator, seconds: float) -> Audio:
    """Brown (random-walk) noise without its drift, a rumble as of traffic or a fan."""
    x = np.cumsum(rng.standard_normal(int(RATE * seconds)))
    x -= np.convolve(x, np.ones(400) / 400, "same")
    return Audio((rng.uniform(0.05, 0.4) * x / x.std()).astype(np.float32))


@needs_asr
def test_noise_bursts_are_not_heard_as_a_word(listener: Listener) -> None:
    """Brown noise was heard as one stretched "what" (1.2-2.7 s for a word of four phones)
    with word posteriors 0.5-0.8, and "what" alone reads as the task: half of such bursts were
    acted on (docs/speech.md, session 10). A word far longer than its phones allow is noise."""
    rng = np.random.default_rng(11)
    bursts = [_brown(rng, s) for s in (1.5, 2.0, 2.5, 3.0)]
    bursts += [Audio((0.2 * rng.standard_normal(RATE * 2)).astype(np.float32))]
    for audio in bursts:
        heard = listener.hear(audio, "noise")
        assert heard.text is None, heard.recognition
    stretched = [listener.recognizer.recognize(a).overlong for a in bursts[:4]]
    assert any(stretched)  # the rule is what refuses them, not the other checks alone
    said = listener.hear(_say("what is on the table"), "test")  # "what" said is no noise
    assert said.recognition is not None and not said.recognition.overlong


@needs_asr
def test_out_of_domain_speech_keeps_its_own_words(listener: Listener) -> None:
    rec = listener.recognizer.recognize(_say("what is the weather like tomorrow"))
    assert rec.out_of_domain  # heard as general words, not bent into a sorting command
    assert not {"basket", "apple", "apples", "put"} & set(rec.words)


@needs_asr
def test_a_new_object_name_gets_a_generated_pronunciation() -> None:
    lexicon = Lexicon.load()
    cases = CaseBase.load(load_language("en", lexicon))
    scene = SemanticMap(
        (
            SceneObject(1, "rambutan", "red", "sphere", 0.3, 0.0, 0.8, 0.05),
            SceneObject(2, "basket", "brown", "box", 0.3, 0.3, 0.8, 0.3),
        )
    )
    rec = DomainRecognizer(CorpusBuilder("en", lexicon, cases), AsrModel.english(), scene)
    assert "rambutan" in rec.vocabulary
    assert "rambutan" in rec.generated
    heard = rec.recognize(_say("put the rambutan into the basket"))
    assert "rambutan" in heard.words


def test_chinese_speech_input_needs_a_model_folder(tmp_path: Path) -> None:
    with pytest.raises(SpeechError) as err:
        default_model("zh", None)
    assert "--asr-model" in str(err.value)
    with pytest.raises(SpeechError) as err:
        default_model("zh", tmp_path / "nowhere")
    assert "nowhere" in str(err.value)
    (tmp_path / "graph").mkdir()
    with pytest.raises(SpeechError) as err:
        default_model("zh", tmp_path)
    assert "Vosk" in str(err.value)


@needs_espeak
def test_mandarin_replies_are_spoken_from_pinyin() -> None:
    a = speak(EspeakSynthesizer("zh"), "好的，把两个小青苹果放进右边的篮子，对吗？")
    assert a.rate == RATE and a.seconds > 2.0


@needs_asr
@pytest.mark.slow
def test_chat_headless_from_wav_turns_to_wav_replies(tmp_path: Path) -> None:
    turns = tmp_path / "turns"
    turns.mkdir()
    for i, text in enumerate(["put the small green apples into the right basket", "two", "yes"]):
        _stereo_44k(turns / f"{i:02d}.wav", _say(text))
    out = tmp_path / "replies"
    r = sortbot(
        "chat", "--scene", str(SCENE), "--no-learn", "--json", "--explain",
        "--audio-in", str(turns), "--audio-out", str(out),
    )  # fmt: skip
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    acts = [json.loads(x)["act"] for x in lines if x.startswith("{")]
    assert acts[-1] == "execute", r.stdout
    assert any(x.startswith("  heard: ") and "confidence=" in x for x in lines)
    replies = sorted(out.glob("reply-*.wav"))
    # greeting and every reply, each one WAV (a "say that again" too, which has no act)
    assert len(replies) == sum(x.startswith("Robot: ") for x in lines) >= len(acts)


@needs_asr
def test_bad_wav_and_bad_output_folder_are_one_line_before_any_work(tmp_path: Path) -> None:
    turns = tmp_path / "turns"
    turns.mkdir()
    write_wav(turns / "01.wav", _say("yes"))
    (turns / "02.wav").write_bytes(b"RIFF\x10\x00\x00\x00WAVEfmt garbage")
    out = tmp_path / "replies"
    r = sortbot("chat", "--scene", str(SCENE), "--no-learn", "--audio-in", str(turns),
                "--audio-out", str(out))  # fmt: skip
    assert r.returncode != 0
    assert "02.wav" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert not list(out.glob("*.wav")) if out.exists() else True
    assert r.stdout == ""  # no greeting: nothing started
    blocker = tmp_path / "file"
    blocker.write_text("x")
    r = sortbot("chat", "--scene", str(SCENE), "--audio-out", str(blocker))
    assert r.returncode != 0 and "not a folder" in r.stderr and r.stdout == ""


@needs_asr
def test_voice_without_a_sound_device_says_so_and_typing_still_works(tmp_path: Path) -> None:
    r = sortbot(
        "chat", "--scene", str(SCENE), "--no-learn", "--voice", stdin="what is on the platform?\n"
    )
    assert r.returncode == 0, r.stderr
    if "no " not in r.stderr:
        pytest.skip("this machine has a sound device")
    assert len(r.stderr.strip().splitlines()) == 1 and "typed input instead" in r.stderr
    assert "Robot: There" in r.stdout


def test_run_checks_the_voice_paths_before_building_the_world(tmp_path: Path) -> None:
    r = sortbot("run", "--audio-in", str(tmp_path / "missing.wav"))
    assert r.returncode != 0 and r.stdout == ""
    assert r.stderr.strip().splitlines() == [
        f"sortbot run: {tmp_path / 'missing.wav'}: no such WAV file or folder"
    ]


def test_what_the_robot_asked_decides_what_is_expected() -> None:
    from sortbot.dialogue.reply import Reply
    from sortbot.speech.voice import expected_slots

    assert expected_slots(Reply("Which colour?", "ask", ("Obj_color",))) == ("Obj_color",)
    assert expected_slots(Reply("Okay, grab it. Correct?", "confirm")) == ("confirm",)
    assert expected_slots(Reply("There are two.", "inform")) == ()


def test_answer_patterns_are_filled_from_the_scene() -> None:
    lexicon = Lexicon.load()
    builder = CorpusBuilder("en", lexicon, CaseBase.load(load_language("en", lexicon)))
    scene = read_map(SCENE)
    colours = builder.answers_to(scene, ("Obj_color",))
    assert ("the", "green", "ones") in colours and ("red",) in colours
    # an interjection may lead an answer ("oh, the green ones", "no, the red one"): the
    # episodes' "ah, the big red one then" was heard "all the ..." and "no, ..." "blue ..."
    assert ("oh", "the", "green", "ones") in colours and ("no", "red") in colours
    # the lead's list is named as the lexicon spells it (pos.INTJ); a slot pattern of
    # lower-case letters only had left it as the words "pos intj" in a third of the answers
    assert "intj" not in colours.vocabulary
    led = [p for p in colours.patterns if p.generates(("ah", "red"))]
    mass = sum(p.mass for p in colours.patterns)
    assert led and sum(p.mass for p in led) < mass / 2
    assert len(builder.answers_to(scene, ("no_such_slot",))) == 0
    general = builder.build(scene)
    assert ("will", "you") not in general  # a lexicon fragment is no sentence of its own
    assert "will" in builder.words()
    # a name's plural is a word too, for a scene without the thing ("how many kiwis?")
    assert {"kiwi", "kiwis"} <= set(builder.words()) and "kiwi" not in {o.name for o in scene}


@needs_asr
def test_an_expected_answer_gets_its_own_model(listener: Listener) -> None:
    rec = listener.recognizer
    name = rec.expectation(("Obj_color", "Obj_size"))
    assert name is not None and rec.expectation(("Obj_size", "Obj_color")) == name
    assert rec.expectation(("nothing_known",)) is None
    general, answers = rec.model_for(None), rec.model_for(name)
    assert answers.p("ones", ["the", "green"]) > general.p("ones", ["the", "green"])
    heard = rec.recognize(_say("the green ones"), expect=("Obj_color",))
    assert heard.words[:2] == ("the", "green")  # espeak's "ones" is often heard as "one"


@needs_asr
def test_a_whole_utterance_is_filtered_without_its_lead_in(
    listener: Listener, monkeypatch: pytest.MonkeyPatch
) -> None:
    import sortbot.speech.recognizer as recognizer
    from sortbot.speech import denoise

    seen: list[int] = []
    real = denoise.background

    def spy(x: np.ndarray) -> np.ndarray | None:
        seen.append(len(x))
        return real(x)

    audio = _say("put the red apple into the basket")
    rng = np.random.default_rng(0)
    noise = rng.standard_normal(len(audio.samples)).astype(np.float32)
    noisy = Audio(mix_at_snr(audio.samples, noise, 20.0), audio.rate)
    monkeypatch.setattr(recognizer, "background", spy, raising=True)
    heard = listener.recognizer.recognize(noisy)
    assert seen == [len(noisy.at(RATE).samples)]  # the lead-in's silence is not its background
    assert heard.words


@needs_asr
def test_a_streamed_turn_is_filtered_with_the_last_turns_background(listener: Listener) -> None:
    rec = listener.recognizer
    audio = _say("put the red apple into the basket")
    noise = np.random.default_rng(1).standard_normal(len(audio.samples)).astype(np.float32)
    noisy = Audio(mix_at_snr(audio.samples, noise, 20.0), audio.rate)
    rec.recognize(noisy)
    decoder = rec._decoder
    assert decoder is not None and decoder.noise is not None  # the room's noise, kept
    live = rec.start()
    assert live._filter is not None
    for i in range(0, len(noisy.samples), 480):
        live.feed(Audio(noisy.samples[i : i + 480], noisy.rate))
    streamed = live.finish()
    assert streamed.words and live.samples == len(noisy.samples)
    rec.recognize(audio)  # a clean turn: nothing to remove next time
    assert decoder.noise is None


def test_a_language_without_recogniser_patterns_says_so_in_one_line(tmp_path: Path) -> None:
    """A Chinese model folder given, but no patterns for the domain model: one clear line
    before any work, naming what is missing (it was a TypeError traceback)."""
    lexicon = Lexicon.load()
    with pytest.raises(SpeechError) as err:
        CorpusBuilder("zh", lexicon, CaseBase.load(load_language("zh", lexicon)))
    assert err.value.kind == "no_model" and "'zh'" in str(err.value)
    bad = tmp_path / "patterns.json"
    with pytest.raises(SpeechError) as err:  # a missing or malformed patterns file names it
        CorpusBuilder("en", lexicon, CaseBase.load(load_language("en", lexicon)), bad)
    assert err.value.kind == "bad_path" and str(bad) in str(err.value)
    model = tmp_path / "zh-model" / "hmm"
    model.mkdir(parents=True)
    (model / "mdef").write_text("")
    (tmp_path / "zh-model" / "zh.dic").write_text("")
    write_wav(tmp_path / "turn.wav", silence(0.5))
    r = sortbot(
        "chat", "--lang", "zh", "--scene", str(SCENE), "--no-learn",
        "--audio-in", str(tmp_path / "turn.wav"), "--asr-model", str(tmp_path / "zh-model"),
    )  # fmt: skip
    assert r.returncode != 0
    assert "Traceback" not in r.stderr and "not available yet" in r.stderr, r.stderr


@needs_asr
def test_babble_after_a_whole_utterance_is_not_decoded(
    listener: Listener, monkeypatch: pytest.MonkeyPatch
) -> None:
    # other people talking go on after the command: that stretch was searched as words
    import sortbot.speech.recognizer as recognizer
    from sortbot.speech.denoise import SPAN_MARGIN

    said = speak(EspeakSynthesizer("en", 140, 35), "put the red apple into the basket")
    audio = np.concatenate([said.at(RATE).samples, np.zeros(RATE, np.float32)])
    others = ["what is on the table", "how many lemons are there", "move the cups to the left"]
    babble = np.zeros(len(audio))
    for i, text in enumerate(others):
        x = np.tile(_say(text).at(RATE).samples, 4)
        babble += x[1000 * i : 1000 * i + len(audio)]
    noisy = Audio(mix_at_snr(audio, babble.astype(np.float32), 10.0), RATE)
    decoded: list[int] = []
    real = with_floor

    def spy(x: np.ndarray, level: float, rng: np.random.Generator, below: float) -> np.ndarray:
        decoded.append(len(x))
        return real(x, level, rng, below)

    monkeypatch.setattr(recognizer, "with_floor", spy, raising=True)
    heard = listener.recognizer.recognize(noisy)
    lead = round(recognizer.LEAD_IN * RATE)
    voice = len(said.at(RATE).samples)
    assert decoded and decoded[0] < lead + voice + round((SPAN_MARGIN + 0.1) * RATE)
    assert heard.words
