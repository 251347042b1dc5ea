"""Every sample loads from Python and sweeps into exactly the mesh of the command-line tool:
the counts of `tuft info --json`, and the arrays of `tuft export -o .vtp`, bit for bit, also
through Mesh.to_vtk (the same arrays, names, types and order as the file)."""

import numpy as np
import pytest

import tuft
from conftest import (SAMPLES, arrays_of, assert_mesh_is_vtp, cli_info, cli_vtp, same_bits,
                      sample_name)


@pytest.mark.parametrize("project", SAMPLES, ids=sample_name)
def test_sample_is_the_clis_mesh(project, out):
    info = cli_info(project)
    vtp = cli_vtp(project, out / (sample_name(project) + ".vtp"))

    loaded = tuft.load(project)
    mesh = loaded.sweep()
    assert len(loaded.tufts) == info["userTufts"]
    assert len(loaded.generate()) == info["totalTufts"]
    assert mesh.vertex_count == info["points"]
    assert mesh.triangle_count == info["triangles"]
    assert len(mesh.tuft_ranges) == info["totalTufts"]
    assert [(c["id"], c["around"], c["crown"], c["neck"]) for c in loaded.fill_counts()] == [
        (c["id"], c["around"], c["crown"], c["neck"]) for c in info["fills"]]
    head = loaded.head
    assert (len(head.vertices), len(head.triangles)) == (info["head"]["points"],
                                                         info["head"]["triangles"])
    assert list(head.center) == info["head"]["center"]
    assert [list(corner) for corner in mesh.bounds] == [info["bounds"]["min"],
                                                        info["bounds"]["max"]]
    assert_mesh_is_vtp(mesh, vtp)

    # to_vtk: the file's arrays in the file's order, with its types and active attributes.
    ours, theirs = arrays_of(mesh.to_vtk()), arrays_of(vtp)
    for kind in ("point", "cell", "field"):
        assert [(n, t) for n, t, _ in ours[kind]] == [(n, t) for n, t, _ in theirs[kind]]
        for (_, _, a), (_, _, b) in zip(ours[kind], theirs[kind]):
            assert list(a) == list(b) if isinstance(a, list) else same_bits(a, b)
    assert same_bits(ours["points"], theirs["points"])
    assert np.array_equal(ours["connectivity"], theirs["connectivity"])
    assert ours["active normals"] == "Normals" and ours["active tcoords"] == "TCoords"


def test_arrays_are_views_of_the_mesh():
    mesh = tuft.load(SAMPLES[0]).sweep()
    points = mesh.points
    # No copy: numpy does not own the buffer, the Mesh does, and each view keeps it alive.
    assert not points.flags.owndata and not points.flags.writeable
    assert points.base is not None
    assert mesh.points.__array_interface__["data"][0] == points.__array_interface__["data"][0]
    del mesh
    assert np.isfinite(points).all()
