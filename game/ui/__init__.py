"""The player's side of ``play``: menus, options, progress, sound, replays.

* ``game.ui.player``: :class:`~game.ui.player.Player`, the window's loop;
* ``game.ui.menustack``: the Player's stack of open menus and its title screen;
* ``game.ui.runs``: the Player's level runs: start, restart, reload, chains, recording;
* ``game.ui.events``: what each pygame event does, and the loop's own HUD lines;
* ``game.ui.menu``: menus as data (items, selection), drawn with the HUD;
* ``game.ui.screens``: the title, pause, options, controls, result and ending menus;
* ``game.ui.options``: options applied live (fullscreen, volumes, bindings, the mouse);
* ``game.ui.results``: a level's score, its best results and the result menus;
* ``game.ui.settings``: the options file in the user config folder;
* ``game.ui.progress``: best scores and times in the user data folder;
* ``game.ui.bindings``: physical keys -> the game's action keys (rebinding);
* ``game.ui.clocks``: game time that stops in menus, mouse motion as one-step input;
* ``game.ui.audio``: effects and music with the options' volumes;
* ``game.ui.replay``: watching a recording in the window;
* ``game.ui.headless``: the play loop offscreen, frame by frame, for tests
  (``game.api.tools.HeadlessPlay``).

Nothing here reaches the simulation except through ``LiveInput``: menus never
step the world, so a recording replays bit for bit whatever the menus did.
"""
