#!/usr/bin/env python3
"""The hostile cases of heads and projects at the ends of the coordinate range
(docs/reliability.md, "Hostile inputs"): the CLI tests' sphere of radius 10 and the head cases'
project (head-case.tuft.json.in), every length scaled by the same factor, so that each case is
the same hairstyle in other units. Run from this folder; writes scaled/*."""

import json
import re

SCALES = {"1e6": 1e5, "1e-7": 1e-8}  # the sphere's radius: 10 times the factor


def scaled_obj(text, s):
    out = []
    for line in text.splitlines():
        if line.startswith("v "):
            x, y, z = (float(v) * s for v in line.split()[1:4])
            out.append("v %r %r %r" % (x, y, z))
        elif line.startswith("#"):
            out.append("# icosphere of radius %r" % (10 * s))
        else:
            out.append(line)
    return "\n".join(out) + "\n"


def scaled_project(template, radius, s):
    project = json.loads(template.replace("@HEAD@", "sphere-%s.obj" % radius))
    project["name"] = "sphere of radius %s" % radius
    for tuft in project["tufts"]:
        tuft["points"] = [[v * s for v in p] for p in tuft["points"]]
    # f and D are lengths too; k = 1 / (50 diameterScale) then scales inversely, so the fill
    # makes the same tufts.
    # (f no smaller than the 1e-6 a project allows: docs/project-format.md.)
    project["settings"] = {"f": max(1.0 * s, 1e-6), "diameterScale": 0.05 * s}
    return json.dumps(project, indent=2) + "\n"


def main():
    sphere = open("projects/heads/sphere.obj").read()
    template = open("head-case.tuft.json.in").read()
    for radius, s in SCALES.items():
        open("scaled/sphere-%s.obj" % radius, "w").write(scaled_obj(sphere, s))
        open("scaled/sphere-%s.tuft.json" % radius, "w").write(
            scaled_project(template, radius, s))


if __name__ == "__main__":
    main()
