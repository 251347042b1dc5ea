"""Mesh.to_vtk and Mesh.to_pyvista: the swept hair as VTK and PyVista meshes.

The arrays and their names are those of ``tuft export``'s .vtp (libtuft/vtk polydata.h,
docs/interop.md), so that code written for exported files works on these meshes too.
"""

from __future__ import annotations

import numpy as np

FORMAT_VERSION_NAME = "FormatVersion"
PROJECT_NAME_NAME = "ProjectName"


def _shared(array, vtk_class, name=None):
    """A VTK array of `vtk_class` over the numpy array's buffer (no copy), which it keeps
    alive."""
    flat = np.ascontiguousarray(array)
    result = vtk_class()
    components = 1 if flat.ndim == 1 else flat.shape[1]
    result.SetNumberOfComponents(components)
    if flat.size:
        result.SetVoidArray(flat.reshape(-1), flat.size, 1)
    result._tuft_buffer = flat  # the buffer lives as long as the VTK array's Python object
    if name is not None:
        result.SetName(name)
    return result


def to_vtk(mesh):
    """The Mesh as a vtkPolyData: float points, 32-bit triangle cells, point arrays Normals
    (active normals), TCoords (active texture coordinates), Radius, ArcFraction, TuftId and
    Colors, cell array TuftId, field data FormatVersion and ProjectName."""
    try:
        from vtkmodules.vtkCommonCore import (vtkFloatArray, vtkIntArray, vtkPoints,
                                              vtkStringArray, vtkTypeInt32Array,
                                              vtkUnsignedCharArray)
        from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    except ImportError:
        raise ImportError("Mesh.to_vtk needs VTK's Python wheel: pip install vtk") from None
    from ._tuft import FORMAT_VERSION

    poly = vtkPolyData()
    points = vtkPoints()
    points.SetData(_shared(mesh.points, vtkFloatArray))
    poly.SetPoints(points)
    # Offsets 0, 3, 6, ... and the indices as they are (below 2^31: the sweep's limit).
    triangles = mesh.triangles.reshape(-1).view(np.int32)
    offsets = np.arange(0, 3 * mesh.triangle_count + 1, 3, dtype=np.int32)
    cells = vtkCellArray()
    cells.SetData(_shared(offsets, vtkTypeInt32Array), _shared(triangles, vtkTypeInt32Array))
    poly.SetPolys(cells)
    poly._tuft_cells = (offsets, triangles)

    point_data = poly.GetPointData()
    point_data.SetNormals(_shared(mesh.normals, vtkFloatArray, "Normals"))
    point_data.SetTCoords(_shared(mesh.uv, vtkFloatArray, "TCoords"))
    point_data.AddArray(_shared(mesh.radius, vtkFloatArray, "Radius"))
    point_data.AddArray(_shared(mesh.arc_fraction, vtkFloatArray, "ArcFraction"))
    point_data.AddArray(_shared(mesh.tuft_id, vtkIntArray, "TuftId"))
    point_data.AddArray(_shared(mesh.colors, vtkUnsignedCharArray, "Colors"))
    poly.GetCellData().AddArray(_shared(mesh.triangle_tuft_id, vtkIntArray, "TuftId"))

    version = vtkIntArray()
    version.SetName(FORMAT_VERSION_NAME)
    version.InsertNextValue(FORMAT_VERSION)
    name = vtkStringArray()
    name.SetName(PROJECT_NAME_NAME)
    name.InsertNextValue(mesh.project_name)
    poly.GetFieldData().AddArray(version)
    poly.GetFieldData().AddArray(name)
    return poly


def to_pyvista(mesh):
    """The Mesh as a pyvista.PolyData (to_vtk, wrapped without a copy)."""
    try:
        import pyvista
    except ImportError:
        raise ImportError("Mesh.to_pyvista needs PyVista: pip install pyvista") from None
    return pyvista.wrap(to_vtk(mesh))


def head_to_vtk(head):
    """The Head as a vtkPolyData: double points and one triangle cell per triangle."""
    try:
        from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints, vtkTypeInt32Array
        from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    except ImportError:
        raise ImportError("Head.to_vtk needs VTK's Python wheel: pip install vtk") from None
    poly = vtkPolyData()
    points = vtkPoints()
    points.SetData(_shared(head.vertices, vtkDoubleArray))
    poly.SetPoints(points)
    triangles = head.triangles.reshape(-1).view(np.int32)
    offsets = np.arange(0, triangles.size + 1, 3, dtype=np.int32)
    cells = vtkCellArray()
    cells.SetData(_shared(offsets, vtkTypeInt32Array), _shared(triangles, vtkTypeInt32Array))
    poly.SetPolys(cells)
    return poly


def head_to_pyvista(head):
    """The Head as a pyvista.PolyData."""
    try:
        import pyvista
    except ImportError:
        raise ImportError("Head.to_pyvista needs PyVista: pip install pyvista") from None
    return pyvista.wrap(head_to_vtk(head))
