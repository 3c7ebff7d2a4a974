"""Effects and music, at the options' volumes; silent where there is no audio.

Sounds are found as every asset is (:class:`game.core.assets.Assets`: the level's
folder, the game's, then ``assets/sounds/<name>.wav``); each game's music loop is
the sound its spec names (``GameSpec.music_track()``: ``music``, else
``music_<game>``), streamed by ``pygame.mixer.music`` and looped forever. Without an audio
device everything is a quiet no-op that says so by returning False.
"""

from __future__ import annotations

import sys


class Audio:
    """The mixer: ``play(name)`` an effect, ``music(track)`` a loop, ``set_volumes``."""

    def __init__(self, assets=None, settings=None):
        import pygame

        from game.quiet import c_stderr_captured

        self.pygame = pygame
        self.assets = assets  # a game.core.assets.Assets; use() gives the world's
        self.cache: dict = {}
        self.effects_volume = 1.0
        self.music_volume = 1.0
        self.track: str | None = None  # the sound name of the music loop playing, if any
        try:
            with c_stderr_captured():  # ALSA prints a dozen lines on a machine with no card
                pygame.mixer.init()
            self.ok = True
        except pygame.error as exc:  # no audio device: the game runs silent
            print(f"note: no sound ({exc}); playing silent", file=sys.stderr)
            self.ok = False
        if settings is not None:
            self.set_volumes(settings)

    def use(self, assets) -> None:
        """Find sounds through ``assets`` from now on (a new level may bring its own)."""
        if assets != self.assets:
            self.assets, self.cache = assets, {}

    def find(self, name: str):
        if self.assets is None:
            from game.core.assets import Assets

            self.assets = Assets()
        return self.assets.find(name, "sounds")

    def set_volumes(self, settings) -> None:
        """Follow the options (master x channel, 0 when muted)."""
        self.effects_volume = settings.volume("effects")
        self.music_volume = settings.volume("music")
        if self.ok and self.track is not None:
            self.pygame.mixer.music.set_volume(self.music_volume)

    def play(self, name: str) -> bool:
        """Start an effect; False when it could not be played (or the volume is 0)."""
        pg = self.pygame
        if not self.ok or self.effects_volume <= 0.0:
            return False
        if name not in self.cache:
            path = self.find(name)
            try:
                self.cache[name] = pg.mixer.Sound(str(path)) if path is not None else None
            except pg.error:
                self.cache[name] = None
        sound = self.cache[name]
        if sound is None:
            return False
        sound.set_volume(self.effects_volume)
        sound.play()
        return True

    def music(self, track: str | None) -> bool:
        """Loop the sound ``track`` (a game's ``spec.music_track()``; None stops the
        music); True when it plays."""
        pg = self.pygame
        if not self.ok or track == self.track:
            return self.ok and track is not None and self.track == track
        pg.mixer.music.stop()
        self.track = None
        if track is None:
            return False
        path = self.find(track)
        if path is None:
            return False
        try:
            pg.mixer.music.load(str(path))
            pg.mixer.music.set_volume(self.music_volume)
            pg.mixer.music.play(-1)
        except pg.error:
            return False
        self.track = track
        return True

    def pause_music(self, paused: bool) -> None:
        if self.ok and self.track is not None:
            if paused:
                self.pygame.mixer.music.pause()
            else:
                self.pygame.mixer.music.unpause()
