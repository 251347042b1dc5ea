#!/usr/bin/env python3
"""The hostile cases of heads far from the origin (docs/reliability.md, "Readers"): the CLI
tests' sphere of radius 10 and the head cases' project (head-case.tuft.json.in), every point
moved by the same offset, inside the coordinate range a project allows (-1e9..1e9). As .obj
and as .ply of double coordinates at (1e5, 0, 0), which single-precision readers still hold to
a thousandth of the radius; as .obj, .ply of double coordinates and .vtp of Float64 points at
(1e8, 1e8, 1e8), where single precision has a step of 8 (the sphere of radius 10 was planar):
all three are read in double precision and give the same head. Run from this folder; writes
offset/*."""

import json

CASES = [("1e5", (1e5, 0.0, 0.0), ("obj", "ply")), ("1e8", (1e8, 1e8, 1e8), ("obj", "ply", "vtp"))]


def sphere():
    vertices, faces = [], []
    for line in open("projects/heads/sphere.obj"):
        words = line.split()
        if words and words[0] == "v":
            vertices.append([float(w) for w in words[1:4]])
        elif words and words[0] == "f":
            faces.append([int(w.split("/")[0]) - 1 for w in words[1:]])
    return vertices, faces


def head_text(ext, vertices, faces):
    if ext == "obj":
        return "".join("v %r %r %r\n" % tuple(v) for v in vertices) + "".join(
            "f %s\n" % " ".join(str(i + 1) for i in f) for f in faces)
    if ext == "ply":
        header = ("ply\nformat ascii 1.0\nelement vertex %d\nproperty double x\n"
                  "property double y\nproperty double z\nelement face %d\n"
                  "property list uchar int vertex_indices\nend_header\n") % (len(vertices), len(faces))
        return header + "".join("%r %r %r\n" % tuple(v) for v in vertices) + "".join(
            "%d %s\n" % (len(f), " ".join(map(str, f))) for f in faces)
    points = " ".join("%r %r %r" % tuple(v) for v in vertices)
    connectivity = " ".join(str(i) for f in faces for i in f)
    offsets = " ".join(str(3 * (k + 1)) for k in range(len(faces)))
    return (
        '<?xml version="1.0"?>\n'
        '<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" header_type="UInt64">\n'
        '  <PolyData>\n'
        '    <Piece NumberOfPoints="%d" NumberOfVerts="0" NumberOfLines="0" NumberOfStrips="0" '
        'NumberOfPolys="%d">\n'
        '      <Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">%s'
        '</DataArray></Points>\n'
        '      <Polys><DataArray type="Int64" Name="connectivity" format="ascii">%s</DataArray>\n'
        '      <DataArray type="Int64" Name="offsets" format="ascii">%s</DataArray></Polys>\n'
        '    </Piece>\n  </PolyData>\n</VTKFile>\n') % (len(vertices), len(faces), points, connectivity,
                                                       offsets)


def main():
    vertices, faces = sphere()
    template = open("head-case.tuft.json.in").read()
    for name, offset, formats in CASES:
        moved = [[c + o for c, o in zip(v, offset)] for v in vertices]
        for ext in formats:
            head = "sphere-at-%s.%s" % (name, ext)
            open("offset/" + head, "w").write(head_text(ext, moved, faces))
            project = json.loads(template.replace("@HEAD@", head))
            project["name"] = "sphere of radius 10 at %s" % (offset,)
            for tuft in project["tufts"]:
                tuft["points"] = [[c + o for c, o in zip(p, offset)] for p in tuft["points"]]
            open("offset/sphere-at-%s-%s.tuft.json" % (name, ext), "w").write(
                json.dumps(project, indent=2) + "\n")


if __name__ == "__main__":
    main()
