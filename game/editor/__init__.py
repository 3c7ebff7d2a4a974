"""The level editor: a top-down 2D view of a level (``python -m game edit LEVEL``).

``model`` holds the logic (the TOML document, selection, edits, undo and redo, saving)
and ``camera`` the window/viewport transform; neither needs a window, so tests drive
them directly. ``app`` is the pygame front end (2D drawing only, no OpenGL). Nothing
here is imported by the simulation.
"""
