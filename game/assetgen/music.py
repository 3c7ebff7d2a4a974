"""Music loops, one per game, synthesized with numpy and written as WAV.

* ``music_space``: 120 BPM in A minor (Am - F - C - G, a bar each, twice): a
  low-passed square bass in eighths, a triangle arpeggio in sixteenths, a kick on
  the beats and a noise hat on the off-beats.
* ``music_troll``: 96 BPM in D dorian: a sawtooth drone on D and A, a plucked
  melody (sines with decaying overtones) and a frame drum.

Each loop is a whole number of bars; echoes and note tails that run past the end
are wrapped to the start, so ``pygame.mixer.music.play(-1)`` loops without a click.
Deterministic: the noise comes from generators with fixed seeds, nothing reads the
clock. 16-bit mono at ``game.assetgen.sounds.RATE``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from game.assetgen.sounds import RATE, wav_bytes
from game.core.files import atomic_write_bytes

A4 = 440.0  # Hz


def hz(semitones_from_a4: float) -> float:
    return A4 * 2.0 ** (semitones_from_a4 / 12.0)


def _place(out: np.ndarray, start: int, note: np.ndarray) -> None:
    """Add ``note`` into ``out`` from sample ``start``, wrapping past the end."""
    n = len(out)
    idx = (start + np.arange(len(note))) % n
    np.add.at(out, idx, note)


def _env(n: int, attack: float, decay: float) -> np.ndarray:
    t = np.arange(n) / RATE
    return np.minimum(t / attack, 1.0) * np.exp(-t * decay)


def _square(freq: float, n: int) -> np.ndarray:
    t = np.arange(n) / RATE
    return np.tanh(4.0 * np.sin(2 * np.pi * freq * t))


def _triangle(freq: float, n: int) -> np.ndarray:
    phase = (np.arange(n) * freq / RATE) % 1.0
    return 4.0 * np.abs(phase - 0.5) - 1.0


def _saw(freq: float, n: int) -> np.ndarray:
    phase = (np.arange(n) * freq / RATE) % 1.0
    return 2.0 * phase - 1.0


def _smooth(x: np.ndarray, width: int) -> np.ndarray:
    """A moving average (a gentle low-pass) that wraps around, as the loop does."""
    k = np.ones(width) / width
    padded = np.concatenate([x[-width:], x])
    return np.convolve(padded, k, mode="full")[width:width + len(x)]


def _echo(x: np.ndarray, delay: int, gain: float, repeats: int = 3) -> np.ndarray:
    out = x.copy()
    for i in range(1, repeats + 1):
        out += np.roll(x, delay * i) * gain ** i
    return out


def _kick(n: int) -> np.ndarray:
    t = np.arange(n) / RATE
    freq = 40.0 + 90.0 * np.exp(-t * 30.0)
    return np.sin(2 * np.pi * np.cumsum(freq) / RATE) * np.exp(-t * 9.0)


def music_space() -> np.ndarray:
    """Eight bars at 120 BPM: 16 s."""
    rng = np.random.default_rng(11)
    beat = RATE // 2  # samples per beat at 120 BPM
    bars = 8
    total = bars * 4 * beat
    out = np.zeros(total)
    chords = [(-12, -9, -5), (-16, -12, -9), (-21, -17, -14), (-14, -10, -7)]  # Am F C G
    for bar in range(bars):
        root, third, fifth = chords[bar % 4]
        base = bar * 4 * beat
        for eighth in range(8):  # bass: root, octave up on the off-eighths
            f = hz(root - 12 + (12 if eighth % 2 else 0))
            n = beat // 2
            _place(out, base + eighth * n, 0.35 * _square(f, n) * _env(n, 0.005, 7.0))
        arp = [root, third, fifth, third + 12 if bar % 2 else fifth + 12]
        for six in range(16):
            n = beat // 4
            f = hz(arp[six % 4] + 12)
            _place(out, base + six * n, 0.16 * _triangle(f, n * 2) * _env(n * 2, 0.003, 14.0))
        for b in range(4):
            _place(out, base + b * beat, 0.7 * _kick(beat // 2))
            hat = rng.uniform(-1, 1, beat // 8) * _env(beat // 8, 0.001, 60.0)
            _place(out, base + b * beat + beat // 2, 0.12 * hat)
    out = _smooth(out, 3)
    return _echo(out, int(beat * 0.75), 0.3)


def _pluck(freq: float, n: int) -> np.ndarray:
    t = np.arange(n) / RATE
    tone = sum(np.sin(2 * np.pi * freq * k * t) * np.exp(-t * (3.0 + 4.0 * k)) / k
               for k in range(1, 6))
    return tone * np.minimum(t / 0.002, 1.0)


def music_troll() -> np.ndarray:
    """Eight bars of 4 at 96 BPM: 20 s."""
    rng = np.random.default_rng(12)
    beat = RATE * 60 // 96  # samples per beat
    bars = 8
    total = bars * 4 * beat
    out = np.zeros(total)
    n = np.arange(total)
    d2, a2 = hz(-31), hz(-24)  # D2 and A2, the drone
    drone = 0.5 * _saw(d2, total) + 0.35 * _saw(a2, total)
    swell = 0.75 + 0.25 * np.sin(2 * np.pi * n / total * 2)  # two slow swells per loop
    out += 0.22 * _smooth(drone, 24) * swell
    # D dorian melody, in semitones from A4, one note per beat (0 = a rest)
    tune = [-7, -5, -2, 0, 3, 0, -2, -5, -7, -9, -7, None, -2, 0, -2, -5,
            -7, -5, -2, 0, 5, 3, 0, -2, 0, -2, -5, -7, -9, -7, -7, None]
    for i, note in enumerate(tune):
        if note is not None:
            _place(out, i * beat, 0.3 * _pluck(hz(note), beat * 2))
    for bar in range(bars):
        for b, gain in ((0, 0.6), (2, 0.35), (3, 0.25)):
            m = beat // 2
            thump = _kick(m) * 0.6 + rng.uniform(-1, 1, m) * _env(m, 0.001, 40.0) * 0.25
            _place(out, (bar * 4 + b) * beat, gain * thump)
    return _echo(out, beat // 2 * 3, 0.25, 2)


MUSIC = {"music_space": music_space, "music_troll": music_troll}


def generate(assets_dir: Path) -> list[Path]:
    """Write every loop to ``assets_dir/sounds/<name>.wav``; return the paths."""
    out_dir = Path(assets_dir) / "sounds"
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, make in MUSIC.items():
        path = out_dir / f"{name}.wav"
        atomic_write_bytes(path, wav_bytes(make()))
        paths.append(path)
    return paths
