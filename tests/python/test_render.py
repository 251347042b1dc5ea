"""docs/python.md's PyVista example renders a sample offscreen (through OSMesa: the ctest
entry unsets DISPLAY and asks VTK's wheel for vtkOSOpenGLRenderWindow), and the picture shows
the head and the hair: not blank, not one colour."""

import os
import pathlib
import subprocess
import sys

import numpy as np

from conftest import DATA

EXAMPLE = pathlib.Path(__file__).parents[2] / "python" / "examples" / "render_sample.py"


def read_png(path):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    reader = vtkPNGReader()
    reader.SetFileName(str(path))
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    return pixels.reshape(height, width, -1)[:, :, :3].astype(int)


def test_pyvista_render_of_a_sample_is_not_blank(out):
    png = pathlib.Path(os.environ.get("TUFT_TEST_TEMPORARY", out)) / "python-anime-bob.png"
    subprocess.run([sys.executable, str(EXAMPLE), str(DATA / "samples" / "anime-bob.tuft.json"),
                    str(png), "320x320"], check=True)
    pixels = read_png(png)
    assert pixels.shape == (320, 320, 3)
    white = (pixels >= 250).all(axis=2)
    # The bob's tufts are violet (#3c2d63 .. #5d4a94), the head is skin-coloured.
    hair = (pixels[:, :, 2] - pixels[:, :, 0] > 15) & ~white
    skin = (pixels[:, :, 0] > 150) & (pixels[:, :, 0] - pixels[:, :, 2] > 20)
    total = pixels.shape[0] * pixels.shape[1]
    assert 0.2 < white.sum() / total < 0.9, white.sum() / total
    assert hair.sum() / total > 0.05, hair.sum() / total
    assert skin.sum() / total > 0.02, skin.sum() / total
