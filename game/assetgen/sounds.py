"""Sound effects of the games, synthesized with numpy, written as WAV.

``shot`` (the player's guns): a bright falling square-ish chirp; ``enemy_shot``: a
lower, buzzing sawtooth zap, so the ear tells incoming fire from one's own; ``hit``:
a short metallic ping with noise; ``explosion``: low-passed noise with a rumbling
decay; ``growl`` (a troll winding up to strike): a low rough sawtooth. The music
loops are made by :mod:`game.assetgen.music`. 16-bit mono PCM at ``RATE`` Hz, written
with the standard ``wave`` module. Deterministic: the noise comes from a generator
seeded per sound, and nothing reads the clock.
"""

from __future__ import annotations

import io
import wave
from pathlib import Path

import numpy as np

from game.core.files import atomic_write_bytes

RATE = 22050  # samples/s
PEAK = 0.8  # of full scale; headroom so mixed sounds clip less


def _time(seconds: float) -> np.ndarray:
    return np.arange(int(RATE * seconds)) / RATE


def _lowpass(x: np.ndarray, alpha: float) -> np.ndarray:
    """One-pole low-pass, y[n] = y[n-1] + alpha (x[n] - y[n-1])."""
    y = np.empty_like(x)
    acc = 0.0
    for i, v in enumerate(x):  # a few thousand samples: a plain loop is fine
        acc += alpha * (v - acc)
        y[i] = acc
    return y


def shot() -> np.ndarray:
    """A laser 'pew': frequency falling 1400 -> 300 Hz over 0.16 s."""
    t = _time(0.16)
    freq = 1400.0 * (300.0 / 1400.0) ** (t / t[-1])  # Hz, exponential sweep
    phase = 2 * np.pi * np.cumsum(freq) / RATE
    tone = np.tanh(3.0 * np.sin(phase))  # soft square
    return tone * np.exp(-t * 18.0)


def enemy_shot() -> np.ndarray:
    """A buzzing sawtooth zap falling 520 -> 140 Hz over 0.24 s, with a fast wobble."""
    t = _time(0.24)
    freq = 520.0 * (140.0 / 520.0) ** (t / t[-1]) * (1.0 + 0.08 * np.sin(2 * np.pi * 38.0 * t))
    phase = np.cumsum(freq) / RATE  # cycles
    saw = 2.0 * (phase - np.floor(phase + 0.5))
    return _lowpass(saw, 0.35) * np.minimum(t / 0.004, 1.0) * np.exp(-t * 11.0)


def hit() -> np.ndarray:
    """A short metallic ping with a burst of noise, 0.22 s."""
    rng = np.random.default_rng(2)
    t = _time(0.22)
    ping = np.sin(2 * np.pi * 880.0 * t) + 0.6 * np.sin(2 * np.pi * 1330.0 * t)
    noise = rng.uniform(-1.0, 1.0, len(t)) * np.exp(-t * 60.0)
    return (0.6 * ping * np.exp(-t * 22.0) + noise) / 1.6


def explosion() -> np.ndarray:
    """Low-passed noise with a slow rumble, 1.1 s."""
    rng = np.random.default_rng(3)
    t = _time(1.1)
    noise = _lowpass(rng.uniform(-1.0, 1.0, len(t)), 0.08)
    rumble = np.sin(2 * np.pi * 55.0 * t) * 0.3
    env = np.minimum(t / 0.01, 1.0) * np.exp(-t * 4.0)
    return (noise * 4.0 + rumble) * env


def growl() -> np.ndarray:
    """A troll squaring up to strike: a low, rough growl rising 70 -> 110 Hz, 0.6 s."""
    rng = np.random.default_rng(4)
    t = _time(0.6)
    freq = 70.0 + 40.0 * (t / t[-1]) + 6.0 * np.sin(2 * np.pi * 9.0 * t)  # Hz, with a wobble
    phase = np.cumsum(freq) / RATE  # cycles
    saw = 2.0 * (phase - np.floor(phase + 0.5))
    rough = _lowpass(rng.uniform(-1.0, 1.0, len(t)), 0.05) * 3.0
    env = np.minimum(t / 0.05, 1.0) * np.minimum((t[-1] - t) / 0.12, 1.0)
    return _lowpass(saw + rough, 0.12) * env


SOUNDS = {"shot": shot, "enemy_shot": enemy_shot, "hit": hit, "explosion": explosion,
          "growl": growl}


def wav_bytes(samples: np.ndarray) -> bytes:
    """16-bit mono PCM WAV of ``samples`` normalized to ``PEAK``."""
    peak = float(np.max(np.abs(samples))) or 1.0
    pcm = np.round(samples / peak * PEAK * 32767.0).astype("<i2")
    buf = io.BytesIO()
    with wave.open(buf, "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(RATE)
        w.writeframes(pcm.tobytes())
    return buf.getvalue()


def generate(assets_dir: Path) -> list[Path]:
    """Write every sound to ``assets_dir/sounds/<name>.wav``; return the paths."""
    out_dir = Path(assets_dir) / "sounds"
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, make in SOUNDS.items():
        path = out_dir / f"{name}.wav"
        atomic_write_bytes(path, wav_bytes(make()))
        paths.append(path)
    return paths
