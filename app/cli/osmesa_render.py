#!/usr/bin/env python3
"""Renders an exported hair file (.vtp or .ply) offscreen through OSMesa, with no X server.

Debian's VTK 9.1 renders through X11/GLX only, so `tuft render` needs a display (or
xvfb-run). Where there is none at all, export the hair and render it with VTK's Python wheel,
which can draw into an OSMesa (software, offscreen) window:

    tuft export PROJECT -o hair.vtp --with-head
    VENV/bin/python app/cli/osmesa_render.py hair.vtp -o hair.png [--size 800x800] [--view front]

VENV is a virtual environment with `vtk==9.5.2` from PyPI (the tests make one in the build tree:
build/<preset>/python-tools/venv) and Debian's libosmesa6 must be installed. The camera, the
lights and the colours follow tuft::vtk::renderScene: the same views, the per-tuft colours
from the file (.vtp "Colors", .ply RGB), the head part (TuftId -1) in the colour it was
written with. The pictures come from another VTK, so they are compared with their own
baselines (tests/baselines/osmesa-*.png), never with those of `tuft render`.
"""

import argparse
import os
import sys

# The window class must be chosen before VTK's rendering modules are loaded.
os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkOSOpenGLRenderWindow")

from vtkmodules.vtkCommonCore import vtkObject  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkImageData  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGWriter  # noqa: E402
from vtkmodules.vtkIOPLY import vtkPLYReader  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402
from vtkmodules.vtkRenderingCore import (  # noqa: E402
    vtkActor,
    vtkLightKit,
    vtkPolyDataMapper,
    vtkRenderer,
    vtkRenderWindow,
    vtkWindowToImageFilter,
)
import vtkmodules.vtkRenderingOpenGL2  # noqa: E402,F401  (registers the OpenGL windows)

# The views of tuft::vtk::renderViews: direction from the focal point to the camera, view up.
VIEWS = {
    "front": ((0, -1, 0), (0, 0, 1)),
    "back": ((0, 1, 0), (0, 0, 1)),
    "left": ((1, 0, 0), (0, 0, 1)),
    "right": ((-1, 0, 0), (0, 0, 1)),
    "top": ((0, 0, 1), (0, 1, 0)),
    "three-quarter": ((0.6830127, -0.6830127, 0.2588190), (0, 0, 1)),
}
DEFAULT_HAIR_COLOR = (0x4A / 255.0, 0x3B / 255.0, 0x8C / 255.0)
BACKGROUND_BOTTOM = (0.84, 0.86, 0.89)
BACKGROUND_TOP = (1.0, 1.0, 1.0)


class RenderError(Exception):
    """A file that cannot be read or a window that is not the OSMesa one."""


def read_polydata(path):
    """The polydata of a .vtp or .ply file; RenderError when VTK cannot read it."""
    extension = os.path.splitext(path)[1].lower()
    if extension == ".vtp":
        reader = vtkXMLPolyDataReader()
    elif extension == ".ply":
        reader = vtkPLYReader()
    else:
        raise RenderError(f"{path}: not a .vtp or .ply file")
    if not os.path.isfile(path):
        raise RenderError(f"{path}: no such file")
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    if data is None or data.GetNumberOfCells() == 0:
        raise RenderError(f"{path}: VTK read no cells from it")
    return data


def color_array(data):
    """The per-vertex RGB colours a writer of ours stored: "Colors" (.vtp) or "RGB" (.ply)."""
    for name in ("Colors", "RGB"):
        array = data.GetPointData().GetArray(name)
        if array is not None and array.GetNumberOfComponents() >= 3:
            return name
    return None


def render(data, width=400, height=400, view="three-quarter"):
    """Renders `data` offscreen and returns (vtkImageData RGB, the render window's class)."""
    if view not in VIEWS:
        raise RenderError(f"unknown view {view!r}; use one of {', '.join(VIEWS)}")
    towards, up = VIEWS[view]
    if data.GetPointData().GetNormals() is None:
        # PLY carries no normals: smooth ones from the closed, consistently oriented triangles.
        normals = vtkPolyDataNormals()
        normals.SetInputData(data)
        normals.SplittingOff()
        normals.ConsistencyOff()
        normals.Update()
        data = normals.GetOutput()

    mapper = vtkPolyDataMapper()
    mapper.SetInputData(data)
    colors = color_array(data)
    if colors:
        mapper.ScalarVisibilityOn()
        mapper.SetScalarModeToUsePointFieldData()
        mapper.SelectColorArray(colors)
        mapper.SetColorModeToDirectScalars()
    else:
        mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.SetColor(*DEFAULT_HAIR_COLOR)
    prop.SetAmbient(0.15)
    prop.SetDiffuse(0.8)
    prop.SetSpecular(0.25)
    prop.SetSpecularPower(30)

    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.GradientBackgroundOn()
    renderer.SetBackground(*BACKGROUND_BOTTOM)
    renderer.SetBackground2(*BACKGROUND_TOP)
    renderer.AutomaticLightCreationOff()
    renderer.RemoveAllLights()
    vtkLightKit().AddLightsToRenderer(renderer)

    bounds = data.GetBounds()
    center = [(bounds[2 * i] + bounds[2 * i + 1]) / 2 for i in range(3)]
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(*center)
    camera.SetPosition(*(center[i] + towards[i] for i in range(3)))
    camera.SetViewUp(*up)
    camera.SetViewAngle(30)
    renderer.ResetCamera(bounds)
    camera.Zoom(1.15)
    renderer.ResetCameraClippingRange(bounds)

    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(width, height)
    window.AddRenderer(renderer)
    window_class = window.GetClassName()
    if window_class != "vtkOSOpenGLRenderWindow":
        raise RenderError(
            f"the render window is a {window_class}, not a vtkOSOpenGLRenderWindow: set "
            "VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow before VTK is loaded")
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    image = vtkImageData()
    image.DeepCopy(grab.GetOutput())
    window.Finalize()
    return image, window_class


def write_png(image, path):
    writer = vtkPNGWriter()
    writer.SetInputData(image)
    writer.SetFileName(path)
    writer.Write()
    if writer.GetErrorCode() != 0:
        raise RenderError(f"cannot write {path}")


def parse_size(text):
    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: expected WIDTHxHEIGHT, e.g. 800x600")
    if not (1 <= width <= 8192 and 1 <= height <= 8192):
        raise argparse.ArgumentTypeError(f"{text!r}: each side must be 1..8192 pixels")
    return width, height


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("input", help="exported hair: .vtp or .ply")
    parser.add_argument("-o", "--output", required=True, help="PNG to write")
    parser.add_argument("--size", type=parse_size, default=(800, 800), help="WIDTHxHEIGHT")
    parser.add_argument("--view", default="three-quarter", choices=sorted(VIEWS))
    args = parser.parse_args()
    vtkObject.GlobalWarningDisplayOff()
    try:
        image, _ = render(read_polydata(args.input), *args.size, args.view)
        write_png(image, args.output)
    except RenderError as error:
        print(f"osmesa_render.py: {error}", file=sys.stderr)
        return 1
    print(f"wrote {args.output} ({args.size[0]}x{args.size[1]}, {args.view}, OSMesa)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
