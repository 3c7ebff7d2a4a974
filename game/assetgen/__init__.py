"""Asset generators: every texture, mesh, model and sound the games use is made here.

Each module has ``generate(assets_dir: Path) -> list[Path]`` that (re)writes its
files deterministically (no randomness but seeded generators, no clock).
``python -m game assets`` runs them all.
"""
