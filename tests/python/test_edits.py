"""Edits from Python give the project file and the mesh the command-line tool makes of the
edited file."""

import json

import numpy as np
import pytest

import tuft
from conftest import DATA, assert_mesh_is_vtp, cli_info, cli_vtp


def test_edited_tuft_sweeps_as_the_cli_does(out):
    project = tuft.load(DATA / "samples" / "anime-bob.tuft.json")
    first = project.tufts[0]
    first.update(d=71, p=28, color="#a05030", shape="crescent", flatness=0.4, twist=90.0)
    first.curl = {"kind": "wave", "amplitude": 0.3, "turns": 2.5, "start": 0.2}
    points = first.points
    points[-1] += (0.5, -0.25, -1.0)
    first.points = points
    added = project.add_tuft(points + (1.5, 0.0, 0.0), d=40, name="added")
    project.add_fill(first.id, project.tufts[6].id, m_w=60, m_u=20, random=True, seed=7)
    assert added.id == max(t.id for t in project.tufts)

    saved = out / "edited.tuft.json"
    project.save(saved)
    assert project.path == str(saved)
    text = json.loads(saved.read_text())
    assert text["tufts"][0]["d"] == 71 and text["tufts"][0]["shape"] == "crescent"
    assert tuft.load(saved) == project

    mesh = project.sweep()
    info = cli_info(saved)
    assert (mesh.vertex_count, mesh.triangle_count) == (info["points"], info["triangles"])
    assert info["totalTufts"] == len(project.generate()) > len(project.tufts)
    assert_mesh_is_vtp(mesh, cli_vtp(saved, out / "edited.vtp"))


def test_deleting_a_tuft_removes_its_fills():
    project = tuft.load(DATA / "samples" / "anime-fill.tuft.json")
    fill = project.fills[0]
    fill_id, start = fill.id, fill.start
    assert project.delete_tuft(start) == [fill_id]
    assert fill_id not in [f.id for f in project.fills]
    with pytest.raises(KeyError, match=f"no fill with id {fill_id}"):
        fill.m_w


def test_sweep_options_override_the_file():
    project = tuft.load(DATA / "samples" / "fig9.tuft.json")
    coarse = project.sweep(sides=6, threads=1)
    ranges = coarse.tuft_ranges
    # A tuft of R rings of M sides has R M + 2 vertices.
    assert ((ranges[:, 2] - 2) % 6 == 0).all()
    assert project.settings["sides"] == 12
    assert np.array_equal(project.sweep(threads=1).points, project.sweep(threads=4).points)


def test_sweep_releases_the_gil():
    import sys
    import threading
    import time

    project = tuft.load(DATA / "samples" / "anime-fill.tuft.json")
    project.generate()
    span = []

    def sweep():
        start = time.perf_counter()
        project.sweep(sides=64, max_angle_degrees=2.0, threads=1)
        span.extend([start, time.perf_counter()])

    # With the interpreter's forced switches out of the way, a thread gives up the GIL only by
    # blocking: the loop below gets a turn between the sweep's start and end only if the sweep
    # lets go of the GIL, however fast or slow the machine is.
    interval = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        worker = threading.Thread(target=sweep)
        worker.start()
        ticks = []
        while worker.is_alive():
            ticks.append(time.perf_counter())
            time.sleep(0.0005)  # blocks, so the sweep can take the GIL back when it returns
        worker.join()
    finally:
        sys.setswitchinterval(interval)
    start, end = span
    inside = [t for t in ticks if start < t < end]
    assert len(inside) > 0, (len(ticks), end - start)
