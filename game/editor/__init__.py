"""The level editor: a top-down 2D view of a level (``python -m game edit LEVEL``).

``model`` holds the logic (the TOML document, selection, edits, undo and redo, saving),
made of ``queries`` (what the window reads), ``edits`` (the user's actions), ``tables``
(edits of one ``[[objects]]`` table at a time), ``history`` (undo steps), ``typed``
(typed values) and ``recovery`` (the copy kept after an error); ``camera`` is the
window/viewport transform. None of them needs a window, so tests drive them directly.
``app`` is the pygame front end (2D drawing only, no OpenGL), with ``view`` and
``tools``. Nothing here is imported by the simulation.
"""
