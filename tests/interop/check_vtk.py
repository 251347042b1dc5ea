#!/usr/bin/env python3
"""Reads exported hair back with the VTK of the Python wheel (not the VTK we link) and checks it.

    check_vtk.py read   OUT NAME
    check_vtk.py osmesa OUT NAME BASELINES TEMP

OUT holds NAME.info.json (`tuft info --json`) and NAME.vtp/.ply/.obj/.stl (run_exports.cmake).

read:   every format opens with the wheel's own reader and holds exactly the points and
        triangles that `tuft info` counts, every cell a triangle, every coordinate finite.
osmesa: with DISPLAY unset and VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow (the test sets
        both), the arrays of the .vtp (Normals, TCoords, Radius, ArcFraction, TuftId, Colors,
        field data FormatVersion and ProjectName) and of the .ply (TCoords, RGB) survived with
        their exact counts and sane values; then each file is rendered offscreen through OSMesa
        (app/cli/osmesa_render.py), the window checked to be a vtkOSOpenGLRenderWindow, and the
        picture compared with BASELINES/osmesa-NAME-<ext>.png by vtkImageDifference (the error
        vtkTesting's legacy comparison uses, threshold 0.15). The picture is always written to
        TEMP/osmesa-NAME-<ext>.png; a missing baseline fails with a message saying where it is.
Exit status 0 when everything holds, 1 with one line per failure otherwise.
"""

import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "app", "cli"))

from vtkmodules.vtkCommonCore import vtkObject  # noqa: E402
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402
from vtkmodules.vtkImagingCore import vtkImageDifference, vtkImageExtractComponents  # noqa: E402
from vtkmodules.vtkIOPLY import vtkPLYReader  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
import numpy  # noqa: E402

THRESHOLD = 0.15
FORMAT_VERSION = 1  # tuft::kProjectFormatVersion

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def read(path):
    extension = os.path.splitext(path)[1]
    reader = {".vtp": vtkXMLPolyDataReader, ".ply": vtkPLYReader, ".obj": vtkOBJReader,
              ".stl": vtkSTLReader}[extension]()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def triangle_count(data, what):
    """Number of polygons; every one must be a triangle."""
    polys = data.GetPolys()
    sizes = numpy.diff(vtk_to_numpy(polys.GetOffsetsArray()))
    check(data.GetNumberOfCells() == polys.GetNumberOfCells(),
          f"{what}: {data.GetNumberOfCells() - polys.GetNumberOfCells()} cells are not polygons")
    check(bool((sizes == 3).all()), f"{what}: {int((sizes != 3).sum())} polygons are not triangles")
    return polys.GetNumberOfCells()


def finite(array, what):
    values = vtk_to_numpy(array)
    return check(bool(numpy.isfinite(values).all()), f"{what}: values that are not finite")


def check_counts(data, info, what):
    print(f"{what}: {data.GetNumberOfPoints()} points, {data.GetNumberOfCells()} cells")
    check(data.GetNumberOfPoints() == info["points"],
          f"{what}: {data.GetNumberOfPoints()} points, tuft info says {info['points']}")
    triangles = triangle_count(data, what)
    check(triangles == info["triangles"],
          f"{what}: {triangles} triangles, tuft info says {info['triangles']}")
    finite(data.GetPoints().GetData(), f"{what} points")


def point_array(data, name, components, what):
    array = data.GetPointData().GetArray(name)
    if not check(array is not None, f"{what}: no point array {name}"):
        return None
    check(array.GetNumberOfComponents() == components,
          f"{what}: {name} has {array.GetNumberOfComponents()} components, not {components}")
    check(array.GetNumberOfTuples() == data.GetNumberOfPoints(),
          f"{what}: {name} has {array.GetNumberOfTuples()} tuples for "
          f"{data.GetNumberOfPoints()} points")
    finite(array, f"{what} {name}")
    return vtk_to_numpy(array)


def check_vtp_arrays(data, info, what):
    normals = point_array(data, "Normals", 3, what)
    if normals is not None:
        check(data.GetPointData().GetNormals() is not None, f"{what}: Normals are not the active normals")
        length = numpy.linalg.norm(normals, axis=1)
        check(bool((abs(length - 1) < 1e-4).all()), f"{what}: normals that are not unit length")
    tcoords = point_array(data, "TCoords", 2, what)
    if tcoords is not None:
        check(data.GetPointData().GetTCoords() is not None, f"{what}: TCoords are not the active texture coordinates")
        check(bool(((tcoords >= 0) & (tcoords <= 1)).all()), f"{what}: TCoords outside [0, 1]")
    radius = point_array(data, "Radius", 1, what)
    if radius is not None:
        check(bool((radius >= 0).all()), f"{what}: negative Radius")
    arc = point_array(data, "ArcFraction", 1, what)
    if arc is not None:
        check(bool(((arc >= 0) & (arc <= 1)).all()), f"{what}: ArcFraction outside [0, 1]")
        check(float(arc.min()) == 0.0 and float(arc.max()) == 1.0,
              f"{what}: ArcFraction runs {arc.min()}..{arc.max()}, not 0..1")
    ids = point_array(data, "TuftId", 1, what)
    if ids is not None:
        check(len(numpy.unique(ids)) == info["totalTufts"],
              f"{what}: {len(numpy.unique(ids))} distinct point TuftIds, {info['totalTufts']} tufts")
    point_array(data, "Colors", 3, what)
    cell_ids = data.GetCellData().GetArray("TuftId")
    if check(cell_ids is not None, f"{what}: no cell array TuftId"):
        check(cell_ids.GetNumberOfTuples() == info["triangles"],
              f"{what}: cell TuftId has {cell_ids.GetNumberOfTuples()} tuples")
        check(len(numpy.unique(vtk_to_numpy(cell_ids))) == info["totalTufts"],
              f"{what}: the cell TuftIds name another number of tufts")
    field = data.GetFieldData()
    version = field.GetArray("FormatVersion")
    if check(version is not None, f"{what}: no field data FormatVersion"):
        check(version.GetNumberOfTuples() == 1 and version.GetValue(0) == FORMAT_VERSION,
              f"{what}: FormatVersion is not {FORMAT_VERSION}")
    name = field.GetAbstractArray("ProjectName")
    if check(name is not None, f"{what}: no field data ProjectName"):
        check(name.GetNumberOfValues() == 1 and name.GetValue(0) == info["name"],
              f"{what}: ProjectName is {name.GetValue(0)!r}, not {info['name']!r}")


def check_ply_arrays(data, what):
    tcoords = point_array(data, "TCoords", 2, what)
    if tcoords is not None:
        check(bool(((tcoords >= 0) & (tcoords <= 1)).all()), f"{what}: TCoords outside [0, 1]")
    point_array(data, "RGB", 3, what)


def compare(image, baseline_path, temp_path):
    import osmesa_render
    osmesa_render.write_png(image, temp_path)
    if not os.path.isfile(baseline_path):
        check(False, f"no baseline {baseline_path}; the picture is at {temp_path}: look at it, "
                     "then copy it there")
        return
    reader = vtkPNGReader()
    reader.SetFileName(baseline_path)
    reader.Update()
    baseline = reader.GetOutput()
    if baseline.GetNumberOfScalarComponents() == 4:
        extract = vtkImageExtractComponents()
        extract.SetInputData(baseline)
        extract.SetComponents(0, 1, 2)
        extract.Update()
        baseline = extract.GetOutput()
    if baseline.GetDimensions() != image.GetDimensions():
        check(False, f"{temp_path} is {image.GetDimensions()[:2]}, baseline {baseline_path} is "
                     f"{baseline.GetDimensions()[:2]}")
        return
    difference = vtkImageDifference()
    difference.SetInputData(image)
    difference.SetImageData(baseline)
    difference.Update()
    error = difference.GetThresholdedError()
    print(f"{temp_path}: error {error:.6g} against {baseline_path} (threshold {THRESHOLD})")
    check(error <= THRESHOLD, f"{temp_path} differs from {baseline_path}: error {error:.6g} > "
                              f"threshold {THRESHOLD}")


def run_osmesa(out, name, baselines, temp):
    check("DISPLAY" not in os.environ, "DISPLAY is set: this test must run without an X server")
    check(os.environ.get("VTK_DEFAULT_OPENGL_WINDOW") == "vtkOSOpenGLRenderWindow",
          "VTK_DEFAULT_OPENGL_WINDOW is not vtkOSOpenGLRenderWindow")
    import osmesa_render
    info = json.load(open(os.path.join(out, f"{name}.info.json")))
    os.makedirs(temp, exist_ok=True)
    for extension in ("vtp", "ply"):
        path = os.path.join(out, f"{name}.{extension}")
        data = read(path)
        check_counts(data, info, path)
        if extension == "vtp":
            check_vtp_arrays(data, info, path)
        else:
            check_ply_arrays(data, path)
        try:
            image, window_class = osmesa_render.render(data, 200, 200, "three-quarter")
        except osmesa_render.RenderError as error:
            check(False, f"{path}: {error}")
            continue
        print(f"{path}: rendered through a {window_class}")
        picture = f"osmesa-{name}-{extension}.png"
        compare(image, os.path.join(baselines, picture), os.path.join(temp, picture))


def run_read(out, name):
    info = json.load(open(os.path.join(out, f"{name}.info.json")))
    for extension in ("vtp", "ply", "obj", "stl"):
        path = os.path.join(out, f"{name}.{extension}")
        data = read(path)
        check_counts(data, info, path)
        normals = data.GetPointData().GetNormals()
        if normals is not None:
            finite(normals, f"{path} normals")
        tcoords = data.GetPointData().GetTCoords()
        if tcoords is not None:
            finite(tcoords, f"{path} texture coordinates")


def main():
    vtkObject.GlobalWarningDisplayOff()
    if len(sys.argv) == 4 and sys.argv[1] == "read":
        run_read(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 6 and sys.argv[1] == "osmesa":
        run_osmesa(*sys.argv[2:])
    else:
        print(__doc__, file=sys.stderr)
        return 2
    for failure in failures:
        print(f"FAILED: {failure}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
