"""The player's side of ``play``: menus, options, progress, sound, replays.

* ``game.ui.player``: :class:`Player`, the window's loop and its screens;
* ``game.ui.menu``: menus as data (items, selection) and how they are drawn;
* ``game.ui.settings``: the options file in the user config folder;
* ``game.ui.progress``: best scores and times in the user data folder;
* ``game.ui.bindings``: physical keys -> the game's action keys (rebinding);
* ``game.ui.audio``: effects and music with the options' volumes;
* ``game.ui.replay``: watching a recording in the window.

Nothing here reaches the simulation except through ``LiveInput``: menus never
step the world, so a recording replays bit for bit whatever the menus did.
"""
