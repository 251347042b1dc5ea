#!/usr/bin/env python3
"""Writes the compressed .vtp heads of the catalogue's reader cases (docs/reliability.md,
"Readers") into the folder it is given; run by tests/hostile/CMakeLists.txt at configure time
(3 MB in all, in well under a second). Each is the sphere of the CLI tests
(projects/heads/sphere.vtp: 162 points, 320 triangles) in VTK's compressed layout
(vtkZLibDataCompressor): per data array a header of header_type words (the number of blocks,
the uncompressed block size, the size of a partial last block or 0, then each block's
compressed size) and the zlib streams of the blocks.

    compressed-sphere.vtp         sound: UInt64 header words, appended raw data, blocks of
                                  32 KiB as VTK's writer makes them
    compressed-sphere-inline.vtp  sound: UInt32 words, inline base64 data, three blocks each
    zlib-bomb.vtp                 the points followed by 1 GiB of zeros in one block, a valid
                                  zlib stream of 1 MB (1029:1): the reader decompresses the
                                  whole block to use its first 3888 bytes
    ratio-declared.vtp            NumberOfPoints 20 000 000 and a header that claims their
                                  480 000 000 bytes, from a file of 9 KB
    ratio-block.vtp               a block of 3888 bytes claimed from 3 compressed bytes
    array-over-1gib.vtp           connectivity whose header claims two blocks of 1 GiB
    arrays-over-2gib.vtp          the connectivity of Verts and of Lines, each a valid zlib
                                  stream of 1 GiB of zeros (1 MB) in one block

    python3 tests/hostile/make_compressed.py <folder>
"""

import base64
import pathlib
import re
import struct
import sys
import zlib

HERE = pathlib.Path(__file__).resolve().parent
SPHERE_VTP = HERE / "projects" / "heads" / "sphere.vtp"
GIB = 1 << 30


def sphere_arrays():
    """The sphere's points (Float64), connectivity and offsets (Int64) as raw bytes."""
    text = SPHERE_VTP.read_text()
    arrays = re.findall(r"<DataArray[^>]*>([^<]*)</DataArray>", text)
    points, connectivity, offsets = (a.split() for a in arrays)
    return (struct.pack(f"<{len(points)}d", *map(float, points)),
            struct.pack(f"<{len(connectivity)}q", *map(int, connectivity)),
            struct.pack(f"<{len(offsets)}q", *map(int, offsets)))


def words(values, word):
    return struct.pack(f"<{len(values)}{word}", *values)


def compressed(raw, block, word):
    """VTK's compressed form of `raw`: header and blocks."""
    blocks = [raw[i:i + block] for i in range(0, len(raw), block)]
    streams = [zlib.compress(b) for b in blocks]
    last = len(blocks[-1]) if blocks and len(blocks[-1]) != block else 0
    return words([len(blocks), block, last] + [len(s) for s in streams], word), b"".join(streams)


def zeros_after(prefix, total):
    """A zlib stream of `prefix` and zeros up to `total` bytes (a multiple of 1 MiB), made
    without compressing them all: after a sync flush each further MiB of zeros compresses to
    the same bytes, the stream ends with an empty final block and the Adler-32 of the zeros is
    worked out (RFC 1950: A stays, B grows by A a byte)."""
    chunk = 1 << 20
    first = prefix + bytes(chunk - len(prefix))
    c = zlib.compressobj(9)
    head = c.compress(first) + c.flush(zlib.Z_SYNC_FLUSH)
    zero = c.compress(bytes(chunk)) + c.flush(zlib.Z_SYNC_FLUSH)
    adler = zlib.adler32(first)
    a, b = adler & 0xFFFF, adler >> 16
    b = (b + (total - chunk) * a) % 65521
    return head + zero * (total // chunk - 1) + b"\x03\x00" + struct.pack(">I", b << 16 | a)


def document(word, piece, groups, appended=b""):
    """A VTKFile of one Piece (`piece`: its attributes) with `groups`: (name, arrays), each
    array (attributes, inline text or None)."""
    header_type = "UInt64" if word == "Q" else "UInt32"
    out = ['<?xml version="1.0"?>\n',
           f'<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" '
           f'header_type="{header_type}" compressor="vtkZLibDataCompressor">\n',
           '  <PolyData>\n', f'    <Piece {piece}>\n']
    for group, arrays in groups:
        out.append(f"      <{group}>\n")
        for attributes, text in arrays:
            if text is None:
                out.append(f"        <DataArray {attributes}/>\n")
            else:
                out.append(f"        <DataArray {attributes}>\n{text}\n        </DataArray>\n")
        out.append(f"      </{group}>\n")
    out += ["    </Piece>\n", "  </PolyData>\n"]
    data = "".join(out).encode()
    if appended:
        data += b'  <AppendedData encoding="raw">\n   _' + appended + b"\n  </AppendedData>\n"
    return data + b"</VTKFile>\n"


PIECE = 'NumberOfPoints="{points}" NumberOfVerts="0" NumberOfLines="0" NumberOfStrips="0" ' \
        'NumberOfPolys="320"'


def appended_file(word, arrays, points=162, extra_groups=()):
    """`arrays`: (group, type, name, components, header, streams) in the order of the
    appended data."""
    groups = {}
    blob = b""
    for group, kind, name, components, header, streams in arrays:
        attributes = f'type="{kind}" Name="{name}" NumberOfComponents="{components}" ' \
                     f'format="appended" offset="{len(blob)}"'
        groups.setdefault(group, []).append((attributes, None))
        blob += header + streams
    order = [g for g in ("Points", "Verts", "Lines", "Polys") if g in groups]
    return document(word, PIECE.format(points=points), [(g, groups[g]) for g in order], blob)


def main(folder):
    out = pathlib.Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    points, connectivity, offsets = sphere_arrays()
    assert len(points) == 162 * 24 and len(connectivity) == 960 * 8 and len(offsets) == 320 * 8

    def sound(word, block):
        return [("Points", "Float64", "Points", 3, *compressed(points, block, word)),
                ("Polys", "Int64", "connectivity", 1, *compressed(connectivity, block, word)),
                ("Polys", "Int64", "offsets", 1, *compressed(offsets, block, word))]

    (out / "compressed-sphere.vtp").write_bytes(appended_file("Q", sound("Q", 32768)))

    # Inline base64: the header and the blocks are two base64 texts, as vtkXMLWriter writes
    # them; UInt32 words and three blocks make the header 24 bytes, 32 characters.
    inline = []
    for group, kind, name, components, raw in (("Points", "Float64", "Points", 3, points),
                                               ("Polys", "Int64", "connectivity", 1, connectivity),
                                               ("Polys", "Int64", "offsets", 1, offsets)):
        header, streams = compressed(raw, -(-len(raw) // 3), "I")
        text = (base64.b64encode(header) + base64.b64encode(streams)).decode()
        inline.append((group, (f'type="{kind}" Name="{name}" NumberOfComponents="{components}" '
                               f'format="binary"', text)))
    groups = [("Points", [a for g, a in inline if g == "Points"]),
              ("Polys", [a for g, a in inline if g == "Polys"])]
    (out / "compressed-sphere-inline.vtp").write_bytes(
        document("I", PIECE.format(points=162), groups))

    # One block of 1 GiB: the points, then zeros.
    arrays = sound("I", 32768)
    stream = zeros_after(points, GIB)
    arrays[0] = arrays[0][:4] + (words([1, GIB, 0, len(stream)], "I"), stream)
    (out / "zlib-bomb.vtp").write_bytes(appended_file("I", arrays))

    # 20 million points (480 000 000 bytes, within the limits) claimed in one block whose
    # stream is the sphere's 162 points.
    arrays = sound("Q", 32768)
    stream = zlib.compress(points)
    arrays[0] = arrays[0][:4] + (words([1, 480000000, 0, len(stream)], "Q"), stream)
    (out / "ratio-declared.vtp").write_bytes(appended_file("Q", arrays, points=20000000))

    # The points' block claimed from 3 of its compressed bytes.
    arrays = sound("Q", 32768)
    stream = zlib.compress(points)
    arrays[0] = arrays[0][:4] + (words([1, 32768, len(points), 3], "Q"), stream)
    (out / "ratio-block.vtp").write_bytes(appended_file("Q", arrays))

    # Connectivity claimed as two blocks of 1 GiB.
    arrays = sound("I", 32768)
    stream = zlib.compress(connectivity)
    arrays[1] = arrays[1][:4] + (words([2, GIB, 0, len(stream), 0], "I"), stream)
    (out / "array-over-1gib.vtp").write_bytes(appended_file("I", arrays))

    # The connectivity of Verts and of Lines (of no cells), each a valid zlib stream of 1 GiB
    # of zeros in one block: each within the limit of an array, both more than 2 GiB with the
    # points.
    arrays = sound("I", 32768)
    stream = zeros_after(b"", GIB)
    claim = (words([1, GIB, 0, len(stream)], "I"), stream)
    empty = compressed(b"", 32768, "I")
    arrays = [arrays[0],
              ("Verts", "Int64", "connectivity", 1, *claim),
              ("Verts", "Int64", "offsets", 1, *empty),
              ("Lines", "Int64", "connectivity", 1, *claim),
              ("Lines", "Int64", "offsets", 1, *empty),
              arrays[1], arrays[2]]
    (out / "arrays-over-2gib.vtp").write_bytes(appended_file("I", arrays))


if __name__ == "__main__":
    main(sys.argv[1])
