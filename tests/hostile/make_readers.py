#!/usr/bin/env python3
"""Writes the small inputs of the catalogue's reader cases (tests/hostile/readers/,
docs/reliability.md, "Readers"); the large ones are written by CMakeLists.txt at configure
time. Baselines for `tuft render --baseline`: a sound 64x64 RGB PNG and copies of it with one
defect each, made byte by byte (zlib and struct only). Heads: a .vtp whose point data declare
100 000 000 components, one with a string array of point data, one with cell data that cannot
be read, PLY faces of 256 and 300 corners (ASCII and binary) and one of 255, PLY headers that
claim 10 and 30 million faces; for the double-precision OBJ and PLY readers, the sphere as a
big-endian PLY of double coordinates (read whole) and cut inside its faces, an ASCII PLY whose
counts the file cannot hold, one with an infinite coordinate, one with a face index past its
vertices, and an OBJ whose negative index counts back past its first vertex.
Running it again writes the same files.

    python3 tests/hostile/make_readers.py
"""

import math
import pathlib
import struct
import zlib

HERE = pathlib.Path(__file__).resolve().parent
OUT = HERE / "readers"
SPHERE_VTP = HERE / "projects" / "heads" / "sphere.vtp"
SPHERE_PLY = HERE / "projects" / "heads" / "sphere.ply"
SPHERE_OBJ = HERE / "projects" / "heads" / "sphere.obj"


def chunk(kind, data, crc=None):
    if crc is None:
        crc = zlib.crc32(kind + data) & 0xFFFFFFFF
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", crc)


def ihdr(width, height, depth=8, color=2):
    return chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, depth, color, 0, 0, 0))


def pixels(width, height):
    """Filter byte 0 and an RGB gradient per row."""
    return b"".join(
        b"\0" + b"".join(bytes((x * 4 % 256, y * 4 % 256, (x + y) * 2 % 256)) for x in range(width))
        for y in range(height))


SIGNATURE = b"\x89PNG\r\n\x1a\n"
IDAT = zlib.compress(pixels(64, 64), 9)
SOUND = SIGNATURE + ihdr(64, 64) + chunk(b"IDAT", IDAT) + chunk(b"IEND", b"")


def write(name, data):
    (OUT / name).write_bytes(data)


def ply_with_big_face(corners, ascii):
    """The sphere's PLY (162 vertices, 320 triangles) with one planar face of `corners`
    corners added inside it: a circle of radius 2 around the centre, on new vertices.
    vtkPLYReader would read the face as `corners` modulo 256."""
    sphere = SPHERE_PLY.read_bytes()
    end = sphere.index(b"end_header\n") + len(b"end_header\n")
    header, body = sphere[:end].decode(), sphere[end:]
    vertices = int(header.split("element vertex ")[1].split()[0])
    faces = int(header.split("element face ")[1].split()[0])
    points = [struct.unpack_from("<3f", body, 12 * k) for k in range(vertices)]
    triangles = [struct.unpack_from("<3i", body, 12 * vertices + 13 * k + 1) for k in range(faces)]
    points += [(2 * math.cos(2 * math.pi * k / corners), 2 * math.sin(2 * math.pi * k / corners), 0.0)
               for k in range(corners)]
    big = list(range(vertices, vertices + corners))
    header = header.replace(f"element vertex {vertices}", f"element vertex {len(points)}")
    header = header.replace(f"element face {faces}", f"element face {faces + 1}")
    # A count of type int: a byte could not say more than 255.
    header = header.replace("property list uchar int vertex_indices", "property list int int vertex_indices")
    polygons = [list(t) for t in triangles] + [big]
    if ascii:
        header = header.replace("format binary_little_endian 1.0", "format ascii 1.0")
        lines = [" ".join(repr(c) for c in p) for p in points]
        lines += [" ".join(str(v) for v in [len(f)] + f) for f in polygons]
        return header.encode() + ("\n".join(lines) + "\n").encode()
    out = header.encode() + b"".join(struct.pack("<3f", *p) for p in points)
    out += b"".join(struct.pack(f"<{len(f) + 1}i", len(f), *f) for f in polygons)
    return out


def sphere_ply_parts():
    """The sphere's PLY (binary little endian, float x y z, uchar int lists): its vertices and
    triangles."""
    sphere = SPHERE_PLY.read_bytes()
    end = sphere.index(b"end_header\n") + len(b"end_header\n")
    header, body = sphere[:end].decode(), sphere[end:]
    vertices = int(header.split("element vertex ")[1].split()[0])
    faces = int(header.split("element face ")[1].split()[0])
    points = [struct.unpack_from("<3f", body, 12 * k) for k in range(vertices)]
    triangles = [struct.unpack_from("<3i", body, 12 * vertices + 13 * k + 1) for k in range(faces)]
    return points, triangles


def ply_text(points, triangles, fmt, coordinate="double", count="uchar", index="int"):
    """A PLY of `points` and `triangles`: ASCII or binary (big or little endian)."""
    header = (f"ply\nformat {fmt} 1.0\nelement vertex {len(points)}\n"
              + "".join(f"property {coordinate} {a}\n" for a in "xyz")
              + f"element face {len(triangles)}\nproperty list {count} {index} vertex_indices\n"
              + "end_header\n").encode()
    if fmt == "ascii":
        lines = [" ".join(repr(c) for c in p) for p in points]
        lines += ["3 " + " ".join(str(v) for v in t) for t in triangles]
        return header + ("\n".join(lines) + "\n").encode()
    order = ">" if fmt == "binary_big_endian" else "<"
    codes = {"double": "d", "float": "f", "uchar": "B", "ushort": "H", "int": "i", "uint": "I"}
    out = header + b"".join(struct.pack(order + 3 * codes[coordinate], *p) for p in points)
    out += b"".join(struct.pack(order + codes[count] + 3 * codes[index], 3, *t) for t in triangles)
    return out


def main():
    OUT.mkdir(exist_ok=True)
    write("baseline-sound.png", SOUND)
    # Cut inside the image data: libpng reports a read error.
    write("baseline-truncated.png", SOUND[: 8 + 25 + 8 + len(IDAT) // 2])
    # The image data's CRC wrong by one bit.
    bad = bytearray(SOUND)
    crc_at = 8 + 25 + 8 + len(IDAT)
    bad[crc_at] ^= 1
    write("baseline-bad-crc.png", bytes(bad))
    # Image data that are not a zlib stream, with a correct CRC.
    garbage = bytes((i * 37 + 11) % 256 for i in range(len(IDAT)))
    write("baseline-corrupt-data.png", SIGNATURE + ihdr(64, 64) + chunk(b"IDAT", garbage) + chunk(b"IEND", b""))
    # Only the signature.
    write("baseline-signature-only.png", SIGNATURE)
    # A header claiming 100 000 x 100 000 pixels (30 GB as RGB) over the small image data.
    write("baseline-huge-header.png", SIGNATURE + ihdr(100000, 100000) + chunk(b"IDAT", IDAT) + chunk(b"IEND", b""))

    # Point data of 100 000 000 components for each of the sphere's 162 points: 16 GB.
    sphere = SPHERE_VTP.read_text()
    write("components.vtp", sphere.replace(
        "<Points>",
        '<PointData><DataArray type="UInt8" Name="junk" NumberOfComponents="100000000" '
        'format="ascii">0</DataArray></PointData>\n      <Points>', 1).encode())
    # A string array of point data whose values are not strings ended by 0: SIGSEGV in
    # vtkXMLDataReader::ReadPieceData (found by fuzz_vtp_structure).
    write("string-point-data.vtp", sphere.replace(
        "<Points>",
        '<PointData><DataArray type="String" Name="labels" format="ascii">0 1 2 3</DataArray>'
        '</PointData>\n      <Points>', 1).encode())
    # Cell data the reader cannot read (an integer array given decimals) in a Piece without
    # point data: vtkXMLDataReader::ReadPieceData's message names the missing <PointData> (a
    # SIGSEGV). The cell and point data of a head are not read at all now: accepted.
    write("cell-data-unreadable.vtp", sphere.replace(
        "<Points>",
        '<CellData><DataArray type="UInt64" Name="faces" format="ascii">' + " 0.5" * 320 +
        '</DataArray></CellData>\n      <Points>', 1).encode())
    for corners in (255, 256, 300):
        write(f"face-{corners}-corners.ply", ply_with_big_face(corners, ascii=False))
    write("face-300-corners-ascii.ply", ply_with_big_face(300, ascii=True))
    # The sphere's PLY with a header that claims 10 million faces (within the limit of a head,
    # more than the bytes after its vertices can hold) and 30 million (beyond that limit).
    for faces in (10000000, 30000000):
        write(f"faces-{faces}.ply", SPHERE_PLY.read_bytes().replace(
            b"element face 320\n", b"element face %d\n" % faces, 1))

    # For the double-precision readers: the sphere as a big-endian PLY of double coordinates,
    # ushort counts and uint indices (read whole; the sphere far from the origin, where floats
    # are too coarse, is offset/sphere-at-1e8.ply with its project moved too), and the same cut
    # inside face 300 of 320 (each 2 + 12 bytes).
    points, triangles = sphere_ply_parts()
    whole = ply_text(points, triangles, "binary_big_endian", "double", "ushort", "uint")
    write("sphere-double-be.ply", whole)
    write("truncated-double-be.ply", whole[: len(whole) - 14 * 19 - 5])
    # An ASCII PLY that declares 5 million vertices: the rest of the file holds a few thousand
    # characters, two a property at least.
    text = ply_text(points, triangles, "ascii")
    write("counts-beyond-file-ascii.ply", text.replace(b"element vertex 162\n",
                                                       b"element vertex 5000000\n", 1))
    # An infinite coordinate (vertex 5) and a face index past the 162 vertices (face 7).
    write("inf-vertex.ply", ply_text([(float("inf"), p[1], p[2]) if k == 5 else p
                                      for k, p in enumerate(points)], triangles, "ascii"))
    write("index-out-of-range.ply", ply_text(points, [(t[0], t[1], 162) if k == 7 else t
                                                      for k, t in enumerate(triangles)],
                                             "binary_little_endian", "float"))
    # A negative index counting back past the first vertex: -163 on a face after all 162.
    obj = SPHERE_OBJ.read_text().splitlines(keepends=True)
    first_face = next(k for k, line in enumerate(obj) if line.startswith("f "))
    obj[first_face] = "f -1 -2 -163\n"
    write("negative-index-before-start.obj", "".join(obj).encode())


if __name__ == "__main__":
    main()
