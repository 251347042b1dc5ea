"""Head files as the command-line tool reads them: a project's head by path (OBJ through VTK's
wheel; PLY, binary and ASCII, by the package's own reader) with its orientation, transform and
fitted H, gives the CLI's head and mesh bit for bit; a broken PLY is refused naming the file."""

import json
import pathlib
import shutil

import numpy as np
import pytest

import tuft
from conftest import DATA, assert_mesh_is_vtp, cli_error, cli_info, cli_vtp

TINY = pathlib.Path(__file__).parents[1] / "cli" / "projects" / "tiny.tuft.json"


def same_as_cli(path, out, name):
    info = cli_info(path)
    project = tuft.load(path)
    mesh = project.sweep()
    head = project.head
    assert (len(head.vertices), len(head.triangles)) == (info["head"]["points"],
                                                         info["head"]["triangles"])
    assert list(head.center) == info["head"]["center"]
    assert (mesh.vertex_count, mesh.triangle_count) == (info["points"], info["triangles"])
    assert_mesh_is_vtp(mesh, cli_vtp(path, out / f"{name}.vtp"))


def test_obj_head_by_path(out):
    same_as_cli(TINY, out, "tiny")


def test_binary_ply_head_mirrored_and_scaled(out):
    folder = out / "mirrored"
    folder.mkdir(exist_ok=True)
    shutil.copy(DATA / "heads" / "mannequin.ply", folder / "head.ply")
    document = json.loads((DATA / "samples" / "anime-fill.tuft.json").read_text())
    # A mirror (the triangles are reversed) and a scale about H; H itself is fitted.
    document["head"] = {"path": "head.ply", "up": "+z", "front": "-y",
                        "transform": [-1.02, 0, 0, 0, 0, 1.02, 0, 0, 0, 0, 1.02, 0.05,
                                      0, 0, 0, 1]}
    path = folder / "mirrored.tuft.json"
    path.write_text(json.dumps(document))
    same_as_cli(path, out, "mirrored")


def test_ascii_ply_head_turned(out):
    folder = out / "ascii"
    folder.mkdir(exist_ok=True)
    head = tuft.load(TINY).head
    # The sphere written as ASCII PLY with Y up, read back with "up": "+y", "front": "+z".
    turned = head.vertices[:, [0, 2, 1]] * (1, 1, -1)
    lines = ["ply", "format ascii 1.0", f"element vertex {len(turned)}", "property double x",
             "property double y", "property double z", f"element face {len(head.triangles)}",
             "property list uchar int vertex_indices", "end_header"]
    lines += [" ".join(repr(float(c)) for c in v) for v in turned]
    lines += ["3 " + " ".join(str(i) for i in t[::-1]) for t in head.triangles]
    (folder / "sphere.ply").write_text("\n".join(lines) + "\n")
    document = json.loads(TINY.read_text())
    document["head"] = {"path": "sphere.ply", "up": "+y", "front": "+z"}
    path = folder / "ascii.tuft.json"
    path.write_text(json.dumps(document))
    same_as_cli(path, out, "ascii")


@pytest.mark.parametrize("cut", [10, 300, 200000])
def test_truncated_ply_is_refused(cut, out):
    folder = out / f"cut{cut}"
    folder.mkdir(exist_ok=True)
    (folder / "head.ply").write_bytes((DATA / "heads" / "mannequin.ply").read_bytes()[:cut])
    document = json.loads(TINY.read_text())
    document["head"] = {"path": "head.ply"}
    path = folder / "cut.tuft.json"
    path.write_text(json.dumps(document))
    project = tuft.load(path)  # the head is read when it is first needed
    with pytest.raises(tuft.ProjectError) as raised:
        project.sweep()
    assert str(raised.value).startswith(f"{folder / 'head.ply'}: ")
    cli_error(path)  # the CLI refuses it too (with its own reader's words)
