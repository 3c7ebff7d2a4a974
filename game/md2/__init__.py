"""Quake 2 MD2 keyframe models: read, validate, write, group into clips, morph, animate.

* ``format``: the file layout, :func:`read_md2` (validating) and :func:`write_md2`.
* ``build``: quantised frames and strip/fan glcmds from float geometry.
* ``clips``: frame names -> clips.
* ``model``: :class:`Md2Model`, the drawable form in engine conventions (the one
  place Quake's winding and texture coordinates are converted).
* ``anim``: :class:`Move` tables and the :class:`Animator`.
* ``cache``: :func:`load_model` by asset name, once per file version.

Nothing here imports OpenGL or pygame.
"""

from game.md2.anim import Animator, Move
from game.md2.build import build_md2, make_glcmds, quantise_frame
from game.md2.cache import forget_models, load_model
from game.md2.clips import clips_from_names, frame_stem
from game.md2.format import Frame, GlCmd, Md2, md2_bytes, parse_md2, read_md2, write_md2
from game.md2.model import Md2Model

__all__ = [
    "Animator", "Frame", "GlCmd", "Md2", "Md2Model", "Move", "build_md2", "clips_from_names",
    "forget_models", "frame_stem", "load_model", "make_glcmds", "md2_bytes", "parse_md2",
    "quantise_frame", "read_md2", "write_md2",
]
