"""What the Python tests share: the `tuft` command-line tool they compare with, its JSON
summary and .vtp export read back with VTK's wheel, and a bit-for-bit mesh comparison.

The ctest entries (CMakeLists.txt) set TUFT_CLI (the tool), TUFT_TEST_DATA (the repository's
data folder) and TUFT_TEST_OUT (a folder of this build tree for what the tests write)."""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

CLI = os.environ.get("TUFT_CLI", "tuft")
DATA = pathlib.Path(os.environ.get("TUFT_TEST_DATA", pathlib.Path(__file__).parents[2] / "data"))
OUT = pathlib.Path(os.environ.get("TUFT_TEST_OUT", "out"))
SAMPLES = sorted((DATA / "samples").glob("*.tuft.json"))


def sample_name(path):
    return path.name[: -len(".tuft.json")]


def run_cli(*args):
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)


def cli_info(project):
    result = run_cli("info", project, "--json")
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def cli_error(project):
    """The one-line message `tuft info` gives for a project it refuses, without "tuft: "."""
    result = run_cli("info", project)
    assert result.returncode == 2, (result.returncode, result.stdout, result.stderr)
    line = result.stderr.strip()
    assert line.startswith("tuft: ") and "\n" not in line, line
    return line[len("tuft: "):]


def cli_vtp(project, out):
    result = run_cli("export", project, "-o", out)
    assert result.returncode == 0, result.stderr
    return read_polydata(out)


def read_polydata(path):
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

    reader = vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    assert reader.GetErrorCode() == 0
    return reader.GetOutput()


def arrays_of(poly):
    """Every array of a vtkPolyData by kind and name, in order, as numpy arrays (the cells as
    offsets and connectivity, the string field as a list)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    def attributes(data):
        out = []
        for i in range(data.GetNumberOfArrays()):
            array = data.GetAbstractArray(i)
            if array.IsA("vtkStringArray"):
                values = [array.GetValue(k) for k in range(array.GetNumberOfValues())]
            else:
                values = vtk_to_numpy(array)
            out.append((array.GetName(), array.GetDataTypeAsString(), values))
        return out

    polys = poly.GetPolys()
    point_data = poly.GetPointData()
    return {
        "points": vtk_to_numpy(poly.GetPoints().GetData()),
        "offsets": vtk_to_numpy(polys.GetOffsetsArray()).astype(np.int64),
        "connectivity": vtk_to_numpy(polys.GetConnectivityArray()).astype(np.int64),
        "point": attributes(point_data),
        "cell": attributes(poly.GetCellData()),
        "field": attributes(poly.GetFieldData()),
        "active normals": point_data.GetNormals().GetName(),
        "active tcoords": point_data.GetTCoords().GetName(),
    }


def same_bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def assert_mesh_is_vtp(mesh, vtp):
    """The Mesh's arrays are the .vtp's, bit for bit, each under its .vtp name."""
    f = arrays_of(vtp)
    point = {name: values for name, _, values in f["point"]}
    cell = {name: values for name, _, values in f["cell"]}
    assert same_bits(mesh.points, f["points"])
    assert same_bits(mesh.normals, point["Normals"])
    assert same_bits(mesh.uv, point["TCoords"])
    assert same_bits(mesh.radius, point["Radius"])
    assert same_bits(mesh.arc_fraction, point["ArcFraction"])
    assert same_bits(mesh.tuft_id, point["TuftId"])
    assert same_bits(mesh.colors, point["Colors"])
    assert same_bits(mesh.triangle_tuft_id, cell["TuftId"])
    assert np.array_equal(mesh.triangles.astype(np.int64).reshape(-1), f["connectivity"])
    assert np.array_equal(f["offsets"], np.arange(0, 3 * mesh.triangle_count + 1, 3))
    field = {name: values for name, _, values in f["field"]}
    assert list(field["ProjectName"]) == [mesh.project_name]
    assert list(field["FormatVersion"]) == [1]


@pytest.fixture(scope="session")
def out():
    OUT.mkdir(parents=True, exist_ok=True)
    return OUT
