"""Renders a hairstyle on its head with PyVista, offscreen (docs/python.md).

    python render_sample.py PROJECT.tuft.json OUT.png [WIDTHxHEIGHT [ARRAY]]

ARRAY colours the hair by one of the mesh's point arrays (ArcFraction, Radius, TuftId)
instead of the tufts' own colours.

Without an X server, VTK's wheel renders through OSMesa when asked to:
VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow (docs/interop.md).
"""

import sys

import pyvista as pv

import tuft


def render(project_path, png, size=(800, 800), scalars=None):
    project = tuft.load(project_path)
    hair = project.sweep().to_pyvista()          # the .vtp's arrays: Colors, TuftId, Radius...
    head = project.head.to_pyvista()

    plotter = pv.Plotter(off_screen=True, window_size=list(size))
    plotter.set_background("white")
    plotter.add_mesh(head, color=(1.0, 0.89, 0.8), smooth_shading=True)
    if scalars:
        plotter.add_mesh(hair, scalars=scalars, cmap="viridis", smooth_shading=True)
    else:
        plotter.add_mesh(hair, scalars="Colors", rgb=True, smooth_shading=True)
    # Three-quarter view from the front left: the face looks towards -Y, Z is up.
    plotter.camera_position = [(-38.0, -52.0, 20.0), (0.0, 0.0, -2.0), (0.0, 0.0, 1.0)]
    plotter.screenshot(png)
    plotter.close()


if __name__ == "__main__":
    size = tuple(int(v) for v in sys.argv[3].split("x")) if len(sys.argv) > 3 else (800, 800)
    render(sys.argv[1], sys.argv[2], size, sys.argv[4] if len(sys.argv) > 4 else None)
