"""The one asset resolver: which file an asset reference means, for every user of assets.

``validate`` (and so the editor and F5), the renderer's textures and meshes, the MD2
loader, height maps and sounds all ask :class:`Assets`, so a name that validates is
the file that loads. A reference is looked up in three folders, in order:

1. the level's own folder;
2. the game's own assets folder (``GameSpec.assets``: a plugin ships its own);
3. the shared ``assets/`` (:data:`game.core.paths.ASSETS_DIR`).

In each folder, a reference of a category (``textures``, ``meshes``, ``models``,
``sounds``, ``heightmaps``) is tried as::

    <folder>/<category>/<ref><ext>   <folder>/<ref><ext>      (ref without a suffix)
    <folder>/<ref>   <folder>/<category>/<ref>                 (ref with a suffix)

with the category's extensions (``.png`` for a texture). So ``model = "mine.md2"``
and ``model = "mine"`` both find ``mine.md2`` beside the level, and ``"troll"`` finds
``assets/models/troll.md2``. A file found must really (after links) lie inside one of
the folders. Checks of a file's content live in :mod:`game.core.assetref`.
"""

from __future__ import annotations

import os
from pathlib import Path

from game.core.paths import ASSETS_DIR

EXTENSIONS = {  # category -> the suffixes a bare name may have, in order of preference
    "textures": (".png",),
    "meshes": (".obj",),
    "models": (".md2",),
    "sounds": (".wav", ".ogg"),
    "heightmaps": (".png",),
}
NOUNS = {"textures": "texture", "meshes": "mesh", "models": "MD2 model", "sounds": "sound",
         "heightmaps": "height map"}


class Assets:
    """The folders one level's asset references resolve in: level, game, shared."""

    def __init__(self, level_dir=None, game_dir=None, shared=None):
        """Folders may be None (no level, a game without assets); ``shared`` defaults to
        the shipped ``assets/``."""
        roots = [("the level folder", level_dir), ("the game's assets", game_dir),
                 ("assets/", ASSETS_DIR if shared is None else shared)]
        self.roots = [(label, Path(p)) for label, p in roots if p is not None]
        self._names: dict[Path, dict[str, list[str]]] = {}  # folder -> its names, listed once
        self._subfolders: dict[Path, list[Path]] = {}  # folder -> the folders in it

    def __eq__(self, other) -> bool:
        return isinstance(other, Assets) and self.roots == other.roots

    __hash__ = None

    def __repr__(self) -> str:
        return f"Assets({', '.join(str(p) for _, p in self.roots)})"

    def candidates(self, ref: str, category: str | None = None) -> list[Path]:
        """Every path ``ref`` may mean, in lookup order (existing or not).

        Without a category (a generic asset reference) a bare name matches a file of
        that name and any suffix in a folder or in any of its category folders.
        """
        ref = str(ref)
        if Path(ref).is_absolute():  # not from a level (their references are relative)
            return [Path(ref)]
        out = []
        suffix = Path(ref).suffix
        for _, root in self.roots:
            if category is None:
                out.append(root / ref)
                if not suffix:
                    out += self._named(root / ref)
                    if "/" not in ref:
                        for sub in self._folders(root):
                            out += self._named(sub / ref)
            elif suffix:
                out.append(root / ref)
                if "/" not in ref:
                    out.append(root / category / ref)
            else:
                exts = EXTENSIONS.get(category, ())
                if "/" not in ref:
                    out += [root / category / f"{ref}{ext}" for ext in exts]
                out += [root / f"{ref}{ext}" for ext in exts]
        return out

    def find(self, ref: str, category: str | None = None) -> Path | None:
        """The file ``ref`` means, or None; a link leading outside the folders is no file."""
        for path in self.candidates(ref, category):
            if path.is_file() and (Path(ref).is_absolute() or self.inside(path)):
                return path
        return None

    def path(self, ref: str, category: str | None = None) -> Path:
        """The file ``ref`` means; UserError with :meth:`missing` when there is none."""
        from game.core.errors import UserError

        found = self.find(ref, category)
        if found is None:
            raise UserError(self.missing(ref, category))
        return found

    def inside(self, path: Path) -> bool:
        """Whether ``path``, links followed, lies inside one of the folders."""
        real = Path(os.path.realpath(path))
        for _, root in self.roots:
            r = Path(os.path.realpath(root))
            if real == r or r in real.parents:
                return True
        return False

    def missing(self, ref: str, category: str | None = None) -> str:
        """The one message for a reference that resolves to no file, everywhere."""
        where = ", ".join(label for label, _ in self.roots[:-1])
        where = f"{where} or {self.roots[-1][0]}" if where else self.roots[-1][0]
        noun = NOUNS.get(category, "asset")
        if Path(ref).suffix:
            return f"{noun} {ref!r} not found in {where}"
        tried = (" or ".join(f"{ref}{e}" for e in EXTENSIONS[category]) if category in EXTENSIONS
                 else f"{ref}.*")
        return f"no {noun} is named {ref!r} (looked for {tried} in {where})"

    def _listing(self, folder: Path) -> dict[str, list[str]]:
        """The names in ``folder`` by what comes before their first dot, sorted; listed
        once per Assets (a level check asks for thousands of names in a few folders)."""
        names = self._names.get(folder)
        if names is None:
            names = {}
            try:
                found = sorted(os.listdir(folder))
            except OSError:  # missing, or not a folder
                found = []
            for n in found:
                names.setdefault(n.split(".", 1)[0], []).append(n)
            self._names[folder] = names
        return names

    def _named(self, path: Path) -> list[Path]:
        """Files in path's folder called ``path.name`` plus any suffix (``glow.*``)."""
        return [path.parent / n for n in self._listing(path.parent).get(path.name, [])
                if n != path.name]

    def _folders(self, root: Path) -> list[Path]:
        """The category folders directly in ``root`` (``textures``, ``meshes``, ...)."""
        found = self._subfolders.get(root)
        if found is None:
            names = [n for group in self._listing(root).values() for n in group]
            found = self._subfolders[root] = [root / n for n in sorted(names)
                                              if not n.startswith(".") and (root / n).is_dir()]
        return found
