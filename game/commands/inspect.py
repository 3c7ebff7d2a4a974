"""``inspect``: print what an MD2 model file holds, as one JSON object."""

from __future__ import annotations

import argparse
import json


def add_parser(sub) -> None:
    p = sub.add_parser(
        "inspect",
        help="print the header, frames and clips of an MD2 model as JSON",
        description="Read and validate FILE.md2, then print one JSON object with skin_width, "
        "skin_height, skins, num_vertices, num_st, num_tris, num_glcmds, num_frames, frames, "
        "clips (name -> [first, last]) and bbox (frame 0, file coordinates).",
    )
    p.add_argument("file", metavar="MD2", help="an MD2 model file")
    p.set_defaults(run=run)


def describe(md2) -> dict:
    """The JSON object ``inspect`` prints, from a read ``game.md2.Md2``."""
    from game.md2 import clips_from_names

    names = [f.name for f in md2.frames]
    pos = md2.frames[0].positions()
    return {
        "skin_width": md2.skin_width,
        "skin_height": md2.skin_height,
        "skins": list(md2.skins),
        "num_vertices": md2.num_xyz,
        "num_st": len(md2.st),
        "num_tris": len(md2.tri_xyz),
        "num_glcmds": md2.header["num_glcmds"] if md2.header else md2.num_glcmds(),
        "num_frames": len(md2.frames),
        "frames": names,
        "clips": {k: [a, b] for k, (a, b) in clips_from_names(names).items()},
        "bbox": [
            [round(float(v), 6) for v in pos.min(axis=0)],
            [round(float(v), 6) for v in pos.max(axis=0)],
        ],
    }


def run(args: argparse.Namespace) -> int:
    from game.md2 import read_md2

    print(json.dumps(describe(read_md2(args.file))))
    return 0
