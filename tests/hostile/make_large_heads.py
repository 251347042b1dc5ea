#!/usr/bin/env python3
"""Large heads for the peak memory of the OBJ and PLY readers (docs/reliability.md, "Limits"),
written at configure time into OUT_DIR: 1 000 000 vertices and 2 000 000 triangles, as a binary
PLY (float x y z, uchar uint faces; 38 MB) and as an OBJ (24 MB). Every vertex is at the origin,
so the head is refused as degenerate once it is read, before anything else is built from it:
the peak memory of `tuft info` on it is the reader's. A file of the right size is left as it is.

    python3 tests/hostile/make_large_heads.py OUT_DIR
"""

import pathlib
import sys

VERTICES = 1_000_000
TRIANGLES = 2_000_000


def ply():
    header = (f"ply\nformat binary_little_endian 1.0\nelement vertex {VERTICES}\n"
              "property float x\nproperty float y\nproperty float z\n"
              f"element face {TRIANGLES}\nproperty list uchar uint vertex_indices\n"
              "end_header\n").encode()
    face = bytes([3, 0, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0])  # 3 corners: 0, 1, 2
    return [header, bytes(12 * VERTICES), face * TRIANGLES]


def obj():
    return [b"v 0 0 0\n" * VERTICES, b"f 1 2 3\n" * TRIANGLES]


def main():
    out = pathlib.Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    for name, parts in ((f"degenerate-{TRIANGLES}.ply", ply), (f"degenerate-{TRIANGLES}.obj", obj)):
        path = out / name
        data = parts()
        if path.exists() and path.stat().st_size == sum(len(p) for p in data):
            continue
        with open(path, "wb") as f:
            for p in data:
                f.write(p)


if __name__ == "__main__":
    main()
