"""NPR hair made of tufts: project files, fills and the sweep, for Python.

The geometry core of tuft (the paper *NPR Hair Modeling by Controlling the Shape of Tufts*)
compiled as a module: load a ``*.tuft.json`` project, edit its tufts and fills, run the fills
and sweep every tuft into one triangle mesh whose arrays are numpy arrays, and hand the mesh
to PyVista or VTK::

    import tuft
    project = tuft.load("data/samples/anime-bob.tuft.json")
    project.sweep().to_pyvista().plot()

See docs/python.md.
"""

import os

from ._tuft import (
    FORMAT_VERSION,
    Error,
    FileError,
    Fill,
    GeneratedTuft,
    Head,
    LimitError,
    Mesh,
    Project,
    ProjectError,
    Tuft,
)
from ._heads import builtin_heads, data_directory

__all__ = [
    "FORMAT_VERSION",
    "Error",
    "FileError",
    "Fill",
    "GeneratedTuft",
    "Head",
    "LimitError",
    "Mesh",
    "Project",
    "ProjectError",
    "Tuft",
    "builtin_heads",
    "data_directory",
    "load",
]

__version__ = "0.1.0"


def load(path: "str | os.PathLike[str]") -> Project:
    """Reads and validates a project file (``Project.load``).

    Raises ProjectError naming the file, the JSON path and the reason, with the messages of
    the command-line tool (``tuft info``).
    """
    return Project.load(path)
