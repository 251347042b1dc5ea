"""Head mesh files without VTK's C++ libraries.

The core reads no mesh file itself (its readers are the VTK bridge's, tuft/vtk/head_io.h).
PLY, the format of the bundled heads, is read here with numpy alone; OBJ, STL and VTP, and
PLY faces other than triangles, through VTK's Python wheel when it is installed, with the
readers the command-line tool uses (vtkOBJReader, vtkSTLReader with merging, vtkXMLPolyData-
Reader, vtkTriangleFilter). What is done after reading (orientation, transform, the bundled
heads' metadata, H) is the core's, in C++ (tuft/head_load.h, called by python/src/head.cpp).
"""

from __future__ import annotations

import os
import re
from typing import List, Tuple

import numpy as np

from ._tuft import ProjectError

_SUPPORTED = ".obj, .ply, .stl, .vtp"
_PLY_TYPES = {
    "char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1",
    "short": "i2", "int16": "i2", "ushort": "u2", "uint16": "u2",
    "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
    "float": "f4", "float32": "f4", "double": "f8", "float64": "f8",
}


def data_directory() -> str:
    """The folder of bundled data: ``$TUFT_DATA_DIR`` when set and not empty, else the
    package's own copy of the repository's ``data`` folder (its heads)."""
    env = os.environ.get("TUFT_DATA_DIR", "")
    if env:
        return env
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")


def builtin_heads() -> List[str]:
    """Names of the bundled heads (``<name>.ply`` with a ``<name>.json`` beside it), sorted."""
    folder = os.path.join(data_directory(), "heads")
    try:
        entries = os.listdir(folder)
    except OSError:
        return []
    names = []
    for entry in entries:
        stem, ext = os.path.splitext(entry)
        if ext.lower() == ".ply" and os.path.isfile(os.path.join(folder, stem + ".json")):
            names.append(stem)
    return sorted(names)


def read_mesh(path: str) -> Tuple[np.ndarray, np.ndarray]:
    """The vertices (float64, n x 3) and triangles (int64, m x 3) of a mesh file, in the
    file's own frame. Raises ProjectError naming the file."""
    if not os.path.exists(path):
        raise ProjectError(f"{path}: no such file")
    if os.path.isdir(path):
        raise ProjectError(f"{path}: is a directory, not a mesh file")
    if not os.path.isfile(path):
        raise ProjectError(f"{path}: not a regular file")
    if os.path.getsize(path) == 0:
        raise ProjectError(f"{path}: empty file")
    ext = os.path.splitext(path)[1]
    if ext.lower() == ".ply":
        try:
            return _read_ply(path)
        except _NeedsVtk as reason:
            return _read_with_vtk(path, ext.lower(), str(reason))
    if ext.lower() in (".obj", ".stl", ".vtp"):
        return _read_with_vtk(path, ext.lower(), "")
    raise ProjectError(f'{path}: unknown extension "{ext}" (supported: {_SUPPORTED})')


class _NeedsVtk(Exception):
    """A PLY file this reader leaves to VTK's (faces other than triangles)."""


def _read_ply(path: str) -> Tuple[np.ndarray, np.ndarray]:
    with open(path, "rb") as f:
        data = f.read()
    match = re.search(rb"end_header[ \t]*\r?\n", data[:65536])
    if not data.startswith(b"ply") or match is None:
        raise ProjectError(f"{path}: not a PLY file (bad header)")
    body = data[match.end():]
    lines = data[:match.start()].decode("ascii", "replace").splitlines()
    fmt = None
    elements = []  # (name, count, [(name, type) | (name, count type, item type)])
    for line in lines[1:]:
        words = line.split()
        if not words or words[0] in ("comment", "obj_info"):
            continue
        try:
            if words[0] == "format":
                fmt = words[1]
            elif words[0] == "element":
                elements.append((words[1], int(words[2]), []))
            elif words[0] == "property" and words[1] == "list":
                elements[-1][2].append((words[4], _PLY_TYPES[words[2]], _PLY_TYPES[words[3]]))
            elif words[0] == "property":
                elements[-1][2].append((words[2], _PLY_TYPES[words[1]]))
            else:
                raise ValueError(line)
        except (IndexError, KeyError, ValueError):
            raise ProjectError(f"{path}: not a PLY file (bad header line \"{line[:60]}\")") from None
    if fmt not in ("ascii", "binary_little_endian", "binary_big_endian"):
        raise ProjectError(f"{path}: not a PLY file (unknown format {fmt})")
    for _, count, _ in elements:
        if count < 0:
            raise ProjectError(f"{path}: not a PLY file (a negative element count)")

    vertices = faces = None
    if fmt == "ascii":
        tokens = body.split()
        position = 0
    else:
        order = "<" if fmt == "binary_little_endian" else ">"
        offset = 0
    for name, count, properties in elements:
        lists = [p for p in properties if len(p) == 3]
        if fmt == "ascii":
            records, position = _ascii_element(path, name, count, properties, tokens, position)
        elif not lists:
            dtype = np.dtype([(p[0], order + p[1]) for p in properties])
            records = _binary(path, name, body, offset, dtype, count)
            offset += dtype.itemsize * count
        else:
            records, offset = _binary_lists(path, name, count, properties, body, offset, order)
        if name == "vertex":
            try:
                vertices = np.stack([np.asarray(records[k], dtype=np.float64) for k in "xyz"], 1)
            except (KeyError, ValueError, IndexError):
                raise ProjectError(f"{path}: the PLY vertices have no x, y and z") from None
        elif name == "face":
            key = next((p[0] for p in lists if p[0] in ("vertex_indices", "vertex_index")), None)
            if key is None:
                raise ProjectError(f"{path}: not a triangle mesh (the PLY file has no polygons)")
            faces = records[key]
    if vertices is None:
        raise ProjectError(f"{path}: the PLY file has no vertex element")
    if faces is None or len(faces) == 0:
        raise ProjectError(f"{path}: not a triangle mesh (the PLY file has no polygons)")
    return vertices, faces


def _binary(path, name, body, offset, dtype, count):
    if offset + dtype.itemsize * count > len(body):
        raise ProjectError(f"{path}: cannot be read as PLY: the file ends inside its {count} "
                           f"{name} elements")
    return np.frombuffer(body, dtype=dtype, count=count, offset=offset)


def _binary_lists(path, name, count, properties, body, offset, order):
    # The usual layout, every list of three: one structured read, checked after.
    fields = []
    for p in properties:
        if len(p) == 3:
            fields += [("__n_" + p[0], order + p[1]), (p[0], order + p[2], (3,))]
        else:
            fields.append((p[0], order + p[1]))
    dtype = np.dtype(fields)
    if offset + dtype.itemsize * count <= len(body):
        records = np.frombuffer(body, dtype=dtype, count=count, offset=offset)
        if all((records["__n_" + p[0]] == 3).all() for p in properties if len(p) == 3):
            return {p[0]: np.asarray(records[p[0]], dtype=np.int64) for p in properties}, \
                offset + dtype.itemsize * count
    raise _NeedsVtk(f"its {name} element has lists other than of 3 entries")


def _ascii_element(path, name, count, properties, tokens, position):
    scalar = [p for p in properties if len(p) == 2]
    out = {p[0]: [] for p in properties}
    try:
        for _ in range(count):
            for p in properties:
                if len(p) == 2:
                    out[p[0]].append(float(tokens[position]))
                    position += 1
                else:
                    n = int(tokens[position])
                    if n != 3:
                        raise _NeedsVtk(f"its {name} element has lists other than of 3 entries")
                    out[p[0]].append([int(t) for t in tokens[position + 1:position + 4]])
                    position += 1 + n
    except (IndexError, ValueError):
        raise ProjectError(f"{path}: cannot be read as PLY: the file ends inside its {count} "
                           f"{name} elements") from None
    del scalar
    return {k: np.asarray(v) for k, v in out.items()}, position


def _read_with_vtk(path: str, ext: str, why: str) -> Tuple[np.ndarray, np.ndarray]:
    try:
        from vtkmodules.util.numpy_support import vtk_to_numpy
        from vtkmodules.vtkFiltersCore import vtkTriangleFilter
        from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
        from vtkmodules.vtkIOPLY import vtkPLYReader
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    except ImportError:
        because = f" ({why})" if why else ""
        raise ProjectError(
            f"{path}: reading this head file{because} needs VTK's Python wheel (pip install "
            f"vtk); PLY triangle meshes are read without it, and any head can be given as "
            f"tuft.Head(vertices, triangles)") from None
    reader = {".obj": vtkOBJReader, ".ply": vtkPLYReader, ".stl": vtkSTLReader,
              ".vtp": vtkXMLPolyDataReader}[ext]()
    reader.SetFileName(path)
    if ext == ".stl":
        reader.MergingOn()  # STL repeats every corner: joined into one connected mesh
    reader.Update()
    if reader.GetErrorCode() != 0:
        raise ProjectError(f"{path}: cannot be read as {ext[1:].upper()}")
    triangulate = vtkTriangleFilter()
    triangulate.SetInputData(reader.GetOutput())
    triangulate.PassVertsOff()
    triangulate.PassLinesOff()
    triangulate.Update()
    surface = triangulate.GetOutput()
    if surface.GetNumberOfPolys() == 0 or surface.GetPoints() is None:
        raise ProjectError(f"{path}: not a triangle mesh (the {ext[1:].upper()} file has no "
                           f"polygons)")
    vertices = vtk_to_numpy(surface.GetPoints().GetData())
    # The command-line tool reads OBJ positions as doubles (tuft/vtk/head_io.h), as the
    # wheel's vtkOBJReader does: the same head, to the bit.
    vertices = vertices.astype(np.float64)
    cells = surface.GetPolys()
    connectivity = vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64)
    return vertices, connectivity.reshape(-1, 3)
