"""Synthesized sounds: valid WAVs, deterministic, the committed files up to date."""

import wave

import numpy as np

from game.assetgen import sounds

from .test_space_levels import ROOT


def test_generate_writes_valid_deterministic_wavs(tmp_path):
    paths = sounds.generate(tmp_path / "a")
    again = sounds.generate(tmp_path / "b")
    assert [p.name for p in paths] == ["shot.wav", "enemy_shot.wav", "hit.wav", "explosion.wav",
                                       "growl.wav"]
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


def test_enemy_shots_sound_unlike_the_players():
    def centroid(x):
        spec = np.abs(np.fft.rfft(x, 8192))
        return float((spec * np.arange(len(spec))).sum() / spec.sum()) * sounds.RATE / 8192

    mine, theirs = sounds.shot(), sounds.enemy_shot()
    assert centroid(theirs) < 0.85 * centroid(mine)  # lower: incoming fire is told by ear
    assert len(theirs) != len(mine)


def test_music_loops_one_per_game_seamless_and_committed(tmp_path):
    from game.assetgen import music

    paths = music.generate(tmp_path)
    assert [p.name for p in paths] == ["music_space.wav", "music_troll.wav"]
    loops = []
    for p in paths:
        assert (ROOT / "assets" / "sounds" / p.name).read_bytes() == p.read_bytes(), \
            f"regenerate assets/sounds/{p.name}"
        with wave.open(str(p)) as w:
            pcm = np.frombuffer(w.readframes(w.getnframes()), "<i2").astype(float) / 32767
        assert 8 * sounds.RATE < len(pcm) < 30 * sounds.RATE  # a loop, not a jingle
        seconds = pcm[: len(pcm) // sounds.RATE * sounds.RATE].reshape(-1, sounds.RATE)
        assert (np.sqrt((seconds ** 2).mean(axis=1)) > 0.03).all()  # no silent stretch
        steps = np.abs(np.diff(pcm))
        assert abs(pcm[-1] - pcm[0]) < 4 * np.median(steps) + 0.02  # the wrap joins up
        loops.append(pcm)
    assert not np.array_equal(loops[0][:1000], loops[1][:1000])
