"""game.gym.frames: small observation frames are rasterised in the calling thread (the
same pixels as with llvmpipe's worker threads), and the setting does not outlive the
context it was made for."""

from __future__ import annotations

import json
import os
import subprocess
import sys

PROBE = """
import json, os
import numpy as np
from game.gym.env import RetroEnv
before = len(os.listdir("/proc/self/task"))
env = RetroEnv("space/level1", obs="rgb")
frames = [env.reset(seed=3)[0]]
for _ in range(20):
    frames.append(env.step(np.zeros(env.action_space.shape, np.int8))[0])
after = len(os.listdir("/proc/self/task"))
print(json.dumps({"threads": after - before, "left": os.environ.get("LP_NUM_THREADS"),
                  "pixels": np.stack(frames).astype(np.int64).ravel()[::7].tolist()}))
"""


def _probe(**env) -> dict:
    full = {k: v for k, v in os.environ.items() if k != "LP_NUM_THREADS"}
    full.update(env)
    out = subprocess.run([sys.executable, "-c", PROBE], env=full, capture_output=True,
                         text=True, timeout=120, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def test_small_frames_rasterise_in_the_calling_thread_with_the_same_pixels():
    own = _probe()
    workers = _probe(LP_NUM_THREADS="2")
    assert workers["threads"] >= own["threads"] + 2  # llvmpipe's two workers, not started
    assert own["left"] is None  # not left in the environment for later contexts
    assert workers["left"] == "2"  # the user's setting is theirs
    assert own["pixels"] == workers["pixels"]
    assert max(own["pixels"]) > 0  # a picture, not a black frame
