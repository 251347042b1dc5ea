#!/usr/bin/env python3
"""Writes the hostile head meshes of the catalogue (tests/hostile/projects/heads/ and memory/) from the
sphere of the CLI tests (tests/cli/projects/sphere-head.obj, radius 10 around the origin).

Every file is made from that sphere by one defect, so that a test failing on it names the
defect and nothing else. Random bytes come from a fixed seed: running the script again
writes the same files.

    python3 tests/hostile/make_heads.py
"""

import math
import pathlib
import random
import struct

HERE = pathlib.Path(__file__).resolve().parent
SPHERE = HERE.parent / "cli" / "projects" / "sphere-head.obj"
OUT = HERE / "projects" / "heads"
MEMORY = HERE / "memory"


def read_obj(path):
    vertices, faces = [], []
    for line in path.read_text().splitlines():
        words = line.split()
        if not words:
            continue
        if words[0] == "v":
            vertices.append(tuple(float(w) for w in words[1:4]))
        elif words[0] == "f":
            faces.append(tuple(int(w.split("/")[0]) - 1 for w in words[1:]))
    return vertices, faces


def obj_text(vertices, faces, header="", coordinate=repr):
    lines = [f"# {header}"] if header else []
    lines += ["v " + " ".join(coordinate(c) for c in v) for v in vertices]
    lines += ["f " + " ".join(str(i + 1) for i in f) for f in faces]
    return "\n".join(lines) + "\n"


def ply_bytes(vertices, faces):
    header = (
        "ply\nformat binary_little_endian 1.0\ncomment made by make_heads.py\n"
        f"element vertex {len(vertices)}\nproperty float x\nproperty float y\nproperty float z\n"
        f"element face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n"
    ).encode()
    body = b"".join(struct.pack("<3f", *v) for v in vertices)
    body += b"".join(struct.pack("<B3i", 3, *f) for f in faces)
    return header + body


def stl_bytes(vertices, faces):
    out = bytearray(b"binary STL made by make_heads.py".ljust(80, b" "))
    out += struct.pack("<I", len(faces))
    for f in faces:
        a, b, c = (vertices[i] for i in f)
        u = [b[k] - a[k] for k in range(3)]
        w = [c[k] - a[k] for k in range(3)]
        n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
        length = math.sqrt(sum(x * x for x in n)) or 1.0
        out += struct.pack("<3f", *(x / length for x in n))
        for p in (a, b, c):
            out += struct.pack("<3f", *p)
        out += b"\0\0"
    return bytes(out)


def vtp_text(vertices, faces, coordinate=repr):
    points = " ".join(coordinate(c) for v in vertices for c in v)
    connectivity = " ".join(str(i) for f in faces for i in f)
    offsets = " ".join(str(3 * (k + 1)) for k in range(len(faces)))
    return (
        '<?xml version="1.0"?>\n'
        '<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian">\n'
        "  <PolyData>\n"
        f'    <Piece NumberOfPoints="{len(vertices)}" NumberOfPolys="{len(faces)}">\n'
        '      <Points>\n        <DataArray type="Float64" NumberOfComponents="3" format="ascii">\n'
        f"          {points}\n        </DataArray>\n      </Points>\n"
        "      <Polys>\n"
        '        <DataArray type="Int64" Name="connectivity" format="ascii">\n'
        f"          {connectivity}\n        </DataArray>\n"
        '        <DataArray type="Int64" Name="offsets" format="ascii">\n'
        f"          {offsets}\n        </DataArray>\n"
        "      </Polys>\n    </Piece>\n  </PolyData>\n</VTKFile>\n"
    )


def main():
    vertices, faces = read_obj(SPHERE)
    rng = random.Random(7)
    OUT.mkdir(parents=True, exist_ok=True)
    files = {}
    # Inputs that ask for more memory than there is go to memory/: they are not seeds of the
    # fuzz targets (which would run out of memory on them), and they run under a cap.
    memory_files = {}

    # The sound sphere in every format, for the projects that are hostile elsewhere.
    files["sphere.obj"] = obj_text(vertices, faces, "icosphere of radius 10").encode()
    files["sphere.ply"] = ply_bytes(vertices, faces)
    files["sphere.stl"] = stl_bytes(vertices, faces)
    files["sphere.vtp"] = vtp_text(vertices, faces).encode()

    for ext in ("obj", "ply", "stl", "vtp"):
        sound = files[f"sphere.{ext}"]
        files[f"empty.{ext}"] = b""
        files[f"garbage.{ext}"] = bytes(rng.randrange(256) for _ in range(700))
        files[f"truncated.{ext}"] = sound[: len(sound) * 3 // 5]

    # A valid PLY header over random bytes: the face indices name vertices that do not exist.
    ply_header = files["sphere.ply"][: files["sphere.ply"].index(b"end_header\n") + 11]
    body = len(files["sphere.ply"]) - len(ply_header)
    files["header-then-garbage.ply"] = ply_header + bytes(rng.randrange(256) for _ in range(body))

    # A PLY element other than vertex and face, before them: vtkPLYReader skips the header
    # line but not the element's data, so it reads the vertices and faces from the wrong
    # bytes. Its data here is one int, then the sound sphere.
    sphere_ply = files["sphere.ply"]
    body = sphere_ply[sphere_ply.index(b"end_header\n") + 11:]
    files["extra-element.ply"] = (
        b"ply\nformat binary_little_endian 1.0\nelement junk 1\nproperty int a\n"
        + ply_header[len(b"ply\nformat binary_little_endian 1.0\n"):] + struct.pack("<i", 1 << 30)
        + body)
    # The vertex element declared twice.
    files["two-vertex-elements.ply"] = (
        ply_header.replace(b"element face", b"element vertex 4\nproperty float x\n"
                           b"property float y\nproperty float z\nelement face")
        + body[:12 * len(vertices)] + struct.pack("<12f", *range(12)) + body[12 * len(vertices):])

    # An STL that starts with "solid" but is binary: vtkSTLReader reads it as binary (it looks
    # at the bytes, not at the word) and believes any triangle count larger than the file: 400
    # million asks it for 24 GB.
    stl = bytearray(files["sphere.stl"])
    stl[0:80] = b"solid but binary".ljust(80, b"\0")
    stl[80:84] = struct.pack("<I", 400_000_000)
    memory_files["solid-but-binary.stl"] = bytes(stl)

    # Vertices and no faces.
    files["no-triangles.obj"] = obj_text(vertices, [], "vertices only").encode()
    files["no-triangles.ply"] = ply_bytes(vertices, [])
    files["no-triangles.stl"] = stl_bytes(vertices, [])
    files["no-triangles.vtp"] = vtp_text(vertices, []).encode()

    # One vertex (the sixth) not a number.
    nan = list(vertices)
    nan[5] = (math.nan, math.nan, math.nan)
    files["nan-vertices.obj"] = obj_text(nan, faces, "vertex 6 is NaN",
                                         lambda c: "nan" if math.isnan(c) else repr(c)).encode()
    files["nan-vertices.ply"] = ply_bytes(nan, faces)
    files["nan-vertices.stl"] = stl_bytes(nan, faces)
    files["nan-vertices.vtp"] = vtp_text(nan, faces,
                                         lambda c: "nan" if math.isnan(c) else repr(c)).encode()

    # One vertex finite but at 1e308: any sum or square of it overflows.
    huge = list(vertices)
    huge[5] = (1e308, -1e308, 1e308)
    files["huge-vertices.obj"] = obj_text(huge, faces, "vertex 6 is at 1e308").encode()

    # Degenerate faces added to the sphere: a repeated index, a single point, and a zero-area
    # sliver through a new vertex on the edge between the first two vertices.
    mid = tuple((vertices[0][k] + vertices[1][k]) / 2 for k in range(3))
    degenerate_faces = faces + [(0, 0, 1), (2, 2, 2), (0, 1, len(vertices))]
    files["degenerate.obj"] = obj_text(vertices + [mid], degenerate_faces,
                                       "sphere plus degenerate faces").encode()
    # Non-manifold: the first face again (its edges now have three faces) and a fin from the
    # first edge to the centre (a fourth face on that edge).
    fin_faces = faces + [faces[0], (faces[0][0], faces[0][1], len(vertices))]
    files["non-manifold.obj"] = obj_text(vertices + [(0.0, 0.0, 0.0)], fin_faces,
                                         "sphere plus a doubled face and a fin").encode()
    # Nothing but degenerate faces: no surface to grow hair on.
    files["only-degenerate.obj"] = obj_text(vertices, [(i, i, (i + 1) % len(vertices))
                                                       for i in range(len(vertices))],
                                            "every face has a repeated vertex").encode()

    for name, data in sorted(files.items()):
        (OUT / name).write_bytes(data)
    MEMORY.mkdir(parents=True, exist_ok=True)
    for name, data in sorted(memory_files.items()):
        (MEMORY / name).write_bytes(data)
    print(f"wrote {len(files)} files to {OUT} and {len(memory_files)} to {MEMORY}")


if __name__ == "__main__":
    main()
