#!/usr/bin/env python3
"""Times the modeler's start-up: runs `tuft-modeler --quit-after-first-frame --timing
--no-recovery [PROJECT]` REPEATS times for each case and records the modeler's own "first
frame after N ms" (from the start of main to the end of the first frame with something in
it), the process's wall-clock time from exec to exit (loading the libraries and quitting
included) and its CPU time (all its threads).

Usage: modeler_timing.py MODELER OUT.json REPEATS NAME=PROJECT...   (PROJECT empty: none)
Needs an X display ($DISPLAY). Settings are kept in a temporary folder, not the user's.
"""
import json
import os
import re
import resource
import subprocess
import sys
import tempfile
import time

FIRST_FRAME = re.compile(r"first frame after (\d+) ms")


def run_once(modeler, project, env):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    args = [modeler, "--quit-after-first-frame", "--timing", "--no-recovery"]
    if project:
        args.append(project)
    done = subprocess.run(args, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True, timeout=300)
    wall = (time.perf_counter() - start) * 1e3
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = ((after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)) * 1e3
    match = FIRST_FRAME.search(done.stderr)
    if done.returncode != 0 or not match:
        sys.exit("modeler_timing.py: %s exited with %d%s; its stderr:\n%s"
                 % (" ".join(args), done.returncode,
                    "" if match else " and printed no first-frame time", done.stderr))
    return float(match.group(1)), wall, cpu


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    modeler, out, repeats = sys.argv[1], sys.argv[2], int(sys.argv[3])
    cases = [a.split("=", 1) for a in sys.argv[4:]]
    results = {"load_avg_start": list(os.getloadavg()), "repeats": repeats, "cases": []}
    with tempfile.TemporaryDirectory(prefix="tuft-modeler-timing-") as home:
        env = dict(os.environ)
        for key in ("XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME", "XDG_STATE_HOME"):
            env[key] = os.path.join(home, key.lower())
        # One run first: the disk cache then holds the libraries and the head for every
        # timed run alike.
        for _, project in cases:
            run_once(modeler, project, env)
        for name, project in cases:
            runs = [run_once(modeler, project, env) for _ in range(repeats)]
            results["cases"].append({
                "name": name, "project": project,
                "first_frame_ms": [r[0] for r in runs],
                "process_ms": [r[1] for r in runs],
                "cpu_ms": [r[2] for r in runs]})
            print("modeler_timing.py: %s: first frame after %s ms" %
                  (name, ", ".join("%.0f" % r[0] for r in runs)))
    results["load_avg_end"] = list(os.getloadavg())
    with open(out, "w") as f:
        json.dump(results, f, indent=1)


if __name__ == "__main__":
    main()
