"""The engine's stock kinds and the helpers around them, reached through ``game.api``.

Any game may register these kinds as they are: the level ``camera``
(:mod:`~game.common.camera`), the keyframed, IK-planted ``figure``
(:mod:`~game.common.figure`) and the particle ``emitter`` (:mod:`~game.common.emitter`).
Beside them: steering along a path (:mod:`~game.common.follow`), the ground under a point
(:mod:`~game.common.ground`) and HUD helpers (:mod:`~game.common.hud`). This package is
engine, below the API: it uses ``game.core`` and ``game.md2`` only, and games import its
names from ``game.api``, never from here.
"""
