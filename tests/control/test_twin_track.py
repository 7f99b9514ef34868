"""Where the twin aims each physics step: on the encoders' path at the step's time, never a
jump to the newest reading (a twin that looked seldom chased jumps and reported a lag)."""

from __future__ import annotations

import numpy as np

from sortbot.control.twin import EncoderTrack


def _track(*readings: tuple[float, float]) -> EncoderTrack:
    track = EncoderTrack()
    for t, q in readings:
        track.add(t, np.array([q, -q]), np.array([1.0, -1.0]) * q)
    return track


def test_between_two_readings_the_target_is_on_the_line_between_them() -> None:
    track = _track((0.0, 0.0), (0.25, 0.25), (0.5, 0.3))
    for t, want in ((0.1, 0.1), (0.2, 0.2), (0.25, 0.25), (0.375, 0.275)):
        q, v = track.at(t)
        assert np.allclose(q, [want, -want]) and np.allclose(v, [want, -want]), t


def test_before_the_first_and_after_the_last_reading_it_holds_them() -> None:
    track = _track((0.01, 0.5), (0.02, 0.6))
    assert np.allclose(track.at(0.0)[0], [0.5, -0.5])
    assert np.allclose(track.at(1.0)[0], [0.6, -0.6])


def test_readings_added_while_it_is_asked_in_order_are_used() -> None:
    track = _track((0.0, 0.0))
    assert np.allclose(track.at(0.004)[0], [0.0, 0.0])  # nothing newer yet: hold
    track.add(0.2, np.array([0.2, -0.2]), np.zeros(2))
    assert np.allclose(track.at(0.1)[0], [0.1, -0.1])
