"""A bad value set from Python raises ProjectError (a ValueError) with the message the command-
line tool gives for a file holding that value, and changes nothing."""

import json
import shutil

import pytest

import tuft
from conftest import DATA, cli_error

CASES = [
    ("tufts", "d", "d", 0),
    ("tufts", "p", "p", 101),
    ("tufts", "d", "d", 50.5),
    ("tufts", "d", "d", 10**12),
    ("tufts", "color", "color", "red"),
    ("tufts", "shape", "shape", "square"),
    ("tufts", "flatness", "flatness", 1.5),
    ("tufts", "curl", "curl", {"kind": "coil", "turns": 2}),
    ("tufts", "profile", "profile", "wavy"),
    ("tufts", "points", "points", [[1.0, 2.0, 3.0]]),
    ("fills", "m_w", "mW", 0),
    ("fills", "start", "start", 999),
    ("fills", "random", "random", "yes"),
]


@pytest.mark.parametrize("kind,attribute,key,value", CASES,
                         ids=[f"{c[0]}.{c[1]}={c[3]!r}" for c in CASES])
def test_bad_value_has_the_file_formats_message(kind, attribute, key, value, out):
    path = out / f"bad-{kind}-{attribute}.tuft.json"
    shutil.copy(DATA / "samples" / "anime-fill.tuft.json", path)
    project = tuft.load(path)
    before = project.to_json()

    document = json.loads(path.read_text())
    document[kind][0][key] = value
    path.write_text(json.dumps(document))
    message = cli_error(path)

    target = (project.tufts if kind == "tufts" else project.fills)[0]
    with pytest.raises(tuft.ProjectError) as raised:
        setattr(target, attribute, value)
    assert str(raised.value) == message
    assert isinstance(raised.value, ValueError)
    assert project.to_json() == before
    with pytest.raises(tuft.ProjectError) as loading:
        tuft.load(path)
    assert str(loading.value) == message


def test_missing_file_and_bad_sweep_options(out):
    missing = out / "no-such.tuft.json"
    with pytest.raises(tuft.ProjectError) as raised:
        tuft.load(missing)
    assert str(raised.value) == cli_error(missing)
    project = tuft.load(DATA / "samples" / "fig9.tuft.json")
    with pytest.raises(tuft.ProjectError, match=r"fig9.tuft.json: settings.sides: 2 is outside 3..64$"):
        project.sweep(sides=2)
    with pytest.raises(KeyError):
        project.tuft(12345)


def test_head_from_arrays_is_checked():
    with pytest.raises(tuft.ProjectError, match="triangle 0 refers to vertex -1"):
        tuft.Head([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, -1]])
    head = tuft.Head([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
                     [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], center=(0.2, 0.2, 0.2))
    assert list(head.center) == [0.2, 0.2, 0.2] and head.triangles.shape == (4, 3)
