#!/usr/bin/env python3
"""Writes the seeds of fuzz_vtp_structure and fuzz_png_baseline (docs/reliability.md,
"Fuzzing"): corpus/vtp_structure/, choices in the order fuzz_vtp_structure.cpp reads them,
one seed per kind of file it builds; corpus/png_baseline/, small PNG pictures of every colour
type, bit depth and interlacing, made byte by byte here (zlib and struct only). Running it
again writes the same files.

    python3 tests/fuzz/make_reader_seeds.py
"""

import pathlib
import struct
import zlib

HERE = pathlib.Path(__file__).resolve().parent

# fuzz_vtp_structure.cpp reads: flags, points format, then one byte per pick (the index of an
# option) for points, polys, depth, siblings, attributes, attribute length, comment length,
# then the number of extra arrays, the Float64 bit of the points, the size claim of each of
# the three arrays, and per extra array: type, components, format, group (2: field data, with
# a pick of its tuples) and its size claim.
FLAGS = {"big-endian": 1, "uint64": 2, "zlib": 4, "base64": 8, "wrong-sizes": 16,
         "doctype": 32, "unclosed-comment": 64}


def choices(flags=(), points_format=0, points=0, polys=0, depth=0, siblings=0, attributes=0,
            attribute_length=0, comment=0, extras=(), claim=0):
    f = sum(FLAGS[name] for name in flags)
    out = [f, points_format, points, polys, depth, siblings, attributes, attribute_length,
           comment, len(extras), 0, claim, claim, claim]
    for extra in extras:
        out += extra
    return bytes(out)


VTP_SEEDS = {
    "ascii-tetra": choices(),
    "inline-binary": choices(points_format=1),
    "appended-raw": choices(points_format=2),
    "appended-base64-zlib": choices(("zlib", "base64"), points_format=2),
    "inline-zlib": choices(("zlib",), points_format=1),
    "big-endian-uint64-appended": choices(("big-endian", "uint64"), points_format=2),
    "deep-nesting-200000": choices(depth=6),
    "nesting-at-the-limit": choices(depth=3),
    "attributes-150000": choices(attributes=4),
    "attributes-65": choices(attributes=3),
    "attribute-70000-bytes": choices(attribute_length=4),
    "comment-70000-bytes": choices(comment=3),
    "doctype": choices(("doctype",)),
    "unclosed-comment": choices(("unclosed-comment",)),
    "siblings-10001": choices(siblings=3),
    "points-20000001": choices(points=6),
    # Point data of 100 000 000 components (Float32, ascii, point data, claim 0).
    "components-100000000": choices(extras=[(0, 6, 0, 0, 0)]),
    "components-1025-cell-data": choices(extras=[(1, 5, 1, 1, 0)]),
    # Field data of 4 294 967 295 tuples.
    "field-data-tuples-4294967295": choices(extras=[(0, 0, 0, 2, 5, 0)]),
    "appended-wrong-sizes": choices(("wrong-sizes",), points_format=2, claim=3),
    "zlib-wrong-blocks": choices(("wrong-sizes", "zlib"), points_format=2, claim=3),
    "string-and-bit-arrays": choices(extras=[(7, 0, 0, 0, 0), (8, 0, 2, 1, 0)]),
}


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png(width, height, depth, color, rows, interlace=0, extra=b""):
    header = struct.pack(">IIBBBBB", width, height, depth, color, 0, 0, interlace)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + extra +
            chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def raw_rows(width, height, bytes_per_pixel, value):
    return b"".join(b"\0" + bytes(value(x, y, c) for x in range(width) for c in range(bytes_per_pixel))
                    for y in range(height))


def adam7_rows(width, height, channels, value):
    """The rows of an interlaced 8-bit picture: the seven Adam7 passes one after the other."""
    passes = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2),
              (0, 1, 1, 2)]
    out = b""
    for x0, y0, dx, dy in passes:
        xs = range(x0, width, dx)
        for y in range(y0, height, dy):
            if xs:
                out += b"\0" + bytes(value(x, y, c) for x in xs for c in range(channels))
    return out


def gradient(x, y, c):
    return (x * 16 + y * 8 + c * 50) % 256


PNG_SEEDS = {
    "rgb-8": png(8, 6, 8, 2, raw_rows(8, 6, 3, gradient)),
    "rgba-8": png(8, 6, 8, 6, raw_rows(8, 6, 4, gradient)),
    "rgb-16": png(4, 4, 16, 2, raw_rows(4, 4, 6, gradient)),
    "grey-8": png(4, 4, 8, 0, raw_rows(4, 4, 1, gradient)),
    "grey-1": png(8, 2, 1, 0, raw_rows(1, 2, 1, gradient)),
    "grey-alpha-8": png(4, 4, 8, 4, raw_rows(4, 4, 2, gradient)),
    "palette-4": png(8, 4, 4, 3, raw_rows(4, 4, 1, lambda x, y, c: (x + y) % 4 * 17),
                     extra=chunk(b"PLTE", bytes(range(48)))),
    "palette-with-transparency": png(4, 4, 8, 3, raw_rows(4, 4, 1, lambda x, y, c: (x + y) % 3),
                                     extra=chunk(b"PLTE", bytes(range(9))) + chunk(b"tRNS", b"\0\x80")),
    "rgb-interlaced": png(9, 9, 8, 2, adam7_rows(9, 9, 3, gradient), interlace=1),
    "rgb-with-text": png(2, 2, 8, 2, raw_rows(2, 2, 3, gradient),
                         extra=chunk(b"tEXt", b"Comment\0made by make_reader_seeds.py")),
}


def main():
    for folder, seeds, suffix in (("vtp_structure", VTP_SEEDS, ""), ("png_baseline", PNG_SEEDS, ".png")):
        out = HERE / "corpus" / folder
        out.mkdir(parents=True, exist_ok=True)
        for name, data in seeds.items():
            (out / (name + suffix)).write_bytes(data)


if __name__ == "__main__":
    main()
