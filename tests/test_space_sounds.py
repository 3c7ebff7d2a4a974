"""Synthesized sounds: valid WAVs, deterministic, the committed files up to date."""

import wave

import numpy as np

from game.assetgen import sounds

from .test_space_levels import ROOT


def test_generate_writes_valid_deterministic_wavs(tmp_path):
    paths = sounds.generate(tmp_path / "a")
    again = sounds.generate(tmp_path / "b")
    assert [p.name for p in paths] == ["shot.wav", "hit.wav", "explosion.wav"]
    for p, q in zip(paths, again, strict=True):
        assert p.read_bytes() == q.read_bytes()
        with wave.open(str(p)) as w:
            assert (w.getnchannels(), w.getsampwidth(), w.getframerate()) == (1, 2, sounds.RATE)
            pcm = np.frombuffer(w.readframes(w.getnframes()), dtype="<i2")
        assert 0.05 * sounds.RATE < len(pcm) < 2 * sounds.RATE
        peak = np.abs(pcm).max()
        assert 0.7 * 32767 < peak <= 32767  # loud, normalized, not clipped past full scale
        assert np.abs(pcm[-50:]).max() < 0.2 * peak  # decays: no click at the end


def test_committed_sounds_match_the_generator(tmp_path):
    for p in sounds.generate(tmp_path):
        committed = ROOT / "assets" / "sounds" / p.name
        assert committed.read_bytes() == p.read_bytes(), f"regenerate {committed}"
