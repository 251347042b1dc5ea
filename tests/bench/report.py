#!/usr/bin/env python3
"""Turns the benchmark results (Google Benchmark JSON, run with repetitions) into the tables
of docs/performance.md: medians of the repetitions, the fastest repetition beside them, the
ratios, and each target of issue 6 with whether it was met.

Usage: report.py results.json [results.md]
render.json (tuft_bench_render), document.json (tuft_bench_modeler) and modeler.json
(modeler_timing.py) beside results.json are read too when they are there.
"""
import json
import os
import platform
import statistics
import sys


def load(path):
    with open(path) as f:
        data = json.load(f)
    stats = {}
    for b in data["benchmarks"]:
        if b.get("run_type") != "aggregate" or b.get("error_occurred"):
            continue
        name = b["run_name"].replace("/process_time", "").replace("/real_time", "")
        name = name.replace("/iterations:1", "")
        scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
        entry = stats.setdefault(name, {})
        entry[b["aggregate_name"]] = {
            "real": b["real_time"] * scale,
            "cpu": b["cpu_time"] * scale,
            "counters": {k: v for k, v in b.items() if isinstance(v, (int, float))},
        }
    return data["context"], stats


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


class Report:
    def __init__(self, stats):
        self.stats = stats
        self.lines = []

    def has(self, name):
        return name in self.stats and "median" in self.stats[name]

    def ms(self, name, which="median", kind="real"):
        return self.stats[name][which][kind]

    def counter(self, name, key):
        return self.stats[name]["median"]["counters"].get(key)

    def cell(self, name):
        """'median (min) / cpu' in ms, or a dash when the benchmark did not run."""
        if not self.has(name):
            return "-"
        return "%s (%s) / %s" % (fmt(self.ms(name)), fmt(self.ms(name, "min")),
                                 fmt(self.ms(name, "median", "cpu")))

    def ratio(self, a, b, which="median"):
        if not (self.has(a) and self.has(b)):
            return None
        return self.ms(a, which) / self.ms(b, which)

    def add(self, line=""):
        self.lines.append(line)


def fmt(ms):
    if ms >= 100:
        return "%.0f" % ms
    if ms >= 10:
        return "%.1f" % ms
    if ms >= 1:
        return "%.2f" % ms
    if ms >= 0.01:
        return "%.3f" % ms
    return "%.5f" % ms


def fmt_ratio(r):
    return "-" if r is None else "%.2f" % r


def verdict(ok):
    return "-" if ok is None else ("met" if ok else "**missed**")


def build(context, stats, render=None, modeler=None, document=None):
    r = Report(stats)
    r.add("Machine: %s, %s logical CPUs (nproc), %s; load average at the start %s."
          % (cpu_model(), context.get("num_cpus"), platform.platform(),
             ", ".join("%.2f" % x for x in context.get("load_avg", []))))
    r.add("Times in ms: wall-clock median of the repetitions (fastest repetition in brackets) / "
          "median CPU time of the whole process (all its threads). On a machine shared with "
          "other work the wall clock includes waiting for a core; for one thread the CPU time "
          "is what the work itself took.")
    r.add("")

    r.add("### Sweep and merge, against VTK's pipeline and memcpy (one thread)")
    r.add("")
    r.add("| tufts | vertices | triangles | output MB | sweep, reused buffers | sweep, fresh buffers "
          "| sweep + hairToPolyData | hairToPolyData alone | VTK spline+tube+append "
          "| **VTK / ours** | memcpy warm | memcpy fresh | reused / memcpy warm "
          "| fresh / memcpy fresh |")
    r.add("|" + "---|" * 14)
    for n in (100, 1000, 10000):
        reuse, fresh = "Sweep_Reuse/%d/1" % n, "Sweep_Fresh/%d/1" % n
        poly, conv = "Sweep_ToPolyData/%d/1" % n, "HairToPolyData/%d" % n
        vtk, warm, cold = "VtkPipeline_Strips/%d" % n, "Memcpy_Warm/%d" % n, "Memcpy_Fresh/%d" % n
        if not r.has(reuse):
            continue
        r.add("| %d | %.0f | %.0f | %.1f | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            n, r.counter(reuse, "vertices"), r.counter(reuse, "triangles"),
            r.counter(reuse, "bytes") / 1e6, r.cell(reuse), r.cell(fresh), r.cell(poly),
            r.cell(conv), r.cell(vtk), fmt_ratio(r.ratio(vtk, poly)), r.cell(warm), r.cell(cold),
            fmt_ratio(r.ratio(reuse, warm)), fmt_ratio(r.ratio(fresh, cold))))
    if r.has("VtkPipeline_Triangles/1000"):
        r.add("")
        r.add("VTK's pipeline with vtkTriangleFilter at the end (triangles like ours instead of "
              "strips), 1000 tufts: %s ms, %s times sweep + hairToPolyData."
              % (r.cell("VtkPipeline_Triangles/1000"),
                 fmt_ratio(r.ratio("VtkPipeline_Triangles/1000", "Sweep_ToPolyData/1000/1"))))
    faults = [(label, name % n, n) for n in (1000, 10000)
              for label, name in (("fresh sweep", "Sweep_Fresh/%d/1"),
                                  ("memcpy fresh", "Memcpy_Fresh/%d"),
                                  ("reused sweep", "Sweep_Reuse/%d/1"))
              if r.has(name % n) and r.counter(name % n, "faults") is not None]
    if faults:
        r.add("")
        r.add("Page faults per iteration (4 KiB pages, or 2 MiB huge pages where the kernel gave "
              "them), which say whether \"fresh\" was new memory: " +
              "; ".join("%s %d tufts: %.0f" % (label, n, r.counter(name, "faults"))
                        for label, name, n in faults) + ".")
    if r.has("Memcpy_FreshZeroed/1000"):
        r.add("")
        r.add("memcpy into fresh buffers that are zero-filled first (what std::vector::resize "
              "would do to a new HairMesh's arrays without MeshArray's allocator): " +
              "; ".join("%d tufts: %s ms, %s times the memcpy into fresh buffers; the fresh "
                        "sweep is %s times it" % (
                            n, r.cell("Memcpy_FreshZeroed/%d" % n),
                            fmt_ratio(r.ratio("Memcpy_FreshZeroed/%d" % n, "Memcpy_Fresh/%d" % n)),
                            fmt_ratio(r.ratio("Sweep_Fresh/%d/1" % n, "Memcpy_FreshZeroed/%d" % n)))
                        for n in (1000, 10000) if r.has("Memcpy_FreshZeroed/%d" % n)) + ".")
    r.add("")

    r.add("### Into the vtkPolyData: the three ways of the bridge (one thread)")
    r.add("")
    r.add("Copying into new VTK arrays (`hairToPolyData(const HairMesh&)`, after a sweep into "
          "reused buffers), handing a new mesh's buffers over (`hairToPolyData(HairMesh&&)`, "
          "after a sweep into a new mesh) and writing into the arrays of the previous frame's "
          "polydata (`updateHairPolyData`, after a sweep into reused buffers). Each includes the "
          "validation of the mesh.")
    r.add("")
    r.add("| tufts | sweep + copy | sweep + hand-over | sweep + update | copy alone "
          "| hand-over alone | update alone | VTK spline+tube+append | **VTK / copy** "
          "| **VTK / hand-over** | **VTK / update** |")
    r.add("|" + "---|" * 11)
    for n in (100, 1000, 10000):
        copy, hand, upd = ("Sweep_ToPolyData/%d/1" % n, "Sweep_HandOverToPolyData/%d/1" % n,
                           "Sweep_UpdatePolyData/%d/1" % n)
        vtk = "VtkPipeline_Strips/%d" % n
        if not r.has(copy):
            continue
        r.add("| %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            n, r.cell(copy), r.cell(hand), r.cell(upd), r.cell("HairToPolyData/%d" % n),
            r.cell("HairToPolyData_HandOver/%d" % n), r.cell("UpdateHairPolyData/%d" % n),
            r.cell(vtk), fmt_ratio(r.ratio(vtk, copy)), fmt_ratio(r.ratio(vtk, hand)),
            fmt_ratio(r.ratio(vtk, upd))))
    r.add("")

    r.add("### Threads")
    r.add("")
    r.add("| case | 1 thread | 2 threads | speed-up (medians) | speed-up (fastest) |")
    r.add("|---|---|---|---|---|")
    for label, one, two in (
            ("sweep 1000, reused", "Sweep_Reuse/1000/1", "Sweep_Reuse/1000/2"),
            ("sweep 10000, reused", "Sweep_Reuse/10000/1", "Sweep_Reuse/10000/2"),
            ("sweep 1000, fresh", "Sweep_Fresh/1000/1", "Sweep_Fresh/1000/2"),
            ("sweep 10000, fresh", "Sweep_Fresh/10000/1", "Sweep_Fresh/10000/2"),
            ("fill generated + swept", "Fill_GenerateAndSweep/1", "Fill_GenerateAndSweep/2")):
        if r.has(one) and r.has(two):
            r.add("| %s | %s | %s | %s | %s |" % (label, r.cell(one), r.cell(two),
                                                 fmt_ratio(r.ratio(one, two)),
                                                 fmt_ratio(r.ratio(one, two, "min"))))
    r.add("")

    r.add("### Interactive work")
    r.add("")
    r.add("| case | time | notes |")
    r.add("|---|---|---|")
    if r.has("Fill_Generate"):
        r.add("| full-head fill, generated (generateFill) | %s | %.0f tufts (%.0f around, %.0f crown, "
              "%.0f neck) |" % (r.cell("Fill_Generate"), r.counter("Fill_Generate", "tufts"),
                                r.counter("Fill_Generate", "around"),
                                r.counter("Fill_Generate", "crown"),
                                r.counter("Fill_Generate", "neck")))
    for t in (1, 2):
        name = "Fill_GenerateAndSweep/%d" % t
        if r.has(name):
            r.add("| full-head fill, generated + swept, %d thread%s | %s | %.0f vertices |"
                  % (t, "s" if t > 1 else "", r.cell(name), r.counter(name, "vertices")))
    for name, label in (("Edit_ResweepInPlace", "edit of one tuft of 1000, same vertex count"),
                        ("Edit_ResweepResized", "edit of one tuft of 1000, vertex count changes"),
                        ("Edit_SweepOneTuft", "sweepTuft of that tuft alone")):
        if r.has(name):
            r.add("| %s | %s | resweepTuft |" % (label, r.cell(name)))
    if r.has("Sweep_Reuse/1000/1"):
        r.add("| the same edit by sweeping all 1000 again | %s | sweepHairstyle, reused |"
              % r.cell("Sweep_Reuse/1000/1"))
    for split in (1, 4):
        vtk, ours = "Pick_VtkCellPicker/%d" % split, "Pick_HeadSurfaceFirstHit/%d" % split
        if r.has(vtk):
            tris = r.counter(vtk, "triangles")
            r.add("| pick, vtkCellPicker + vtkStaticCellLocator, %.0f triangles | %s | |"
                  % (tris, r.cell(vtk)))
            r.add("| pick, HeadSurface::firstHit, %.0f triangles | %s | %s times faster |"
                  % (tris, r.cell(ours), fmt_ratio(r.ratio(vtk, ours))))
            r.add("| building the vtkStaticCellLocator, %.0f triangles | %s | once per head |"
                  % (tris, r.cell("Pick_BuildStaticCellLocator/%d" % split)))
            r.add("| building the HeadSurface (its BVH), %.0f triangles | %s | once per head |"
                  % (tris, r.cell("Pick_BuildHeadSurface/%d" % split)))
    r.add("")

    r.add("### Memory")
    r.add("")
    for t in (1, 2):
        name = "Sweep_PeakMemory/10000/%d" % t
        if r.has(name):
            r.add("- 10000 tufts, %d thread%s: peak heap %.0f MB for an output of %.0f MB "
                  "(%.3f times)." % (t, "s" if t > 1 else "", r.counter(name, "peak_bytes") / 1e6,
                                     r.counter(name, "output_bytes") / 1e6,
                                     r.counter(name, "peak_over_output")))
    r.add("")

    if document:
        r.add("### The modeler's rebuild after an edit (Document::change, 1000 tufts)")
        r.add("")
        r.add("`tuft_bench_modeler`: everything `Document::change` does before the view renders "
              "again (the fills, the sweep of what changed, the merged mesh, the hair "
              "vtkPolyData with its colours), on the project of the modeler test "
              "editOneTuftOfThousand. The parts are the document's own `RebuildTiming` of each "
              "repetition's last edit, medians over the repetitions.")
        r.add("")
        r.add("| edit | time | swept / cached | patched in place | sweep | merge | polydata |")
        r.add("|---|---|---|---|---|---|---|")
        for name, label in (("Modeler_EditOneTuft", "d of one tuft, a slider step (same layout)"),
                            ("Modeler_AddTuft", "a tuft added (new layout)")):
            if not document.has(name):
                continue
            c = lambda key: document.counter(name, key) or 0
            r.add("| %s | %s | %.0f / %.0f | %s | %s | %s | %s |" % (
                label, document.cell(name), c("swept"), c("reused"),
                "yes" if c("patched") else "no", fmt(c("sweep_ms")), fmt(c("merge_ms")),
                fmt(c("convert_ms"))))
        r.add("")

    if render or modeler:
        r.add("### The modeler's scene under Mesa llvmpipe (Xvfb)")
        r.add("")
    if modeler:
        r.add("Start-up of the real `tuft-modeler` (`--quit-after-first-frame --timing "
              "--no-recovery`), %d runs each after one untimed run; load average %s at the start, "
              "%s at the end. *First frame*: the modeler's own figure, from the start of `main` "
              "to the end of the first frame with the head or hair in it; *process*: exec to exit "
              "(loading the libraries and quitting included), wall clock; *CPU*: the process's "
              "user + system time, all its threads. Medians (fastest in brackets)." % (
                  modeler["repeats"], ", ".join("%.2f" % x for x in modeler["load_avg_start"]),
                  ", ".join("%.2f" % x for x in modeler["load_avg_end"])))
        r.add("")
        r.add("| project | first frame | process | CPU |")
        r.add("|---|---|---|---|")
        for case in modeler["cases"]:
            r.add("| %s | %s (%s) | %s (%s) | %s |" % (
                case["name"], fmt(statistics.median(case["first_frame_ms"])),
                fmt(min(case["first_frame_ms"])), fmt(statistics.median(case["process_ms"])),
                fmt(min(case["process_ms"])), fmt(statistics.median(case["cpu_ms"]))))
        r.add("")
    if render:
        r.add("`tuft_bench_render`: the head and the full-head fill (%.0f triangles in all) in a "
              "%s offscreen window, no multisampling; the hair as one merged actor coloured per "
              "vertex (the modeler's way) or one actor per tuft. *First frame*: a new window's "
              "first Render (context, shaders, buffers, drawing), waited for; *frame*: each "
              "later Render, the camera turned by 2 degrees." % (
                  render.counter("Render_Frame/0", "triangles") or 0, "1024 x 768"))
        r.add("")
        r.add("| case | merged hair (1 actor) | one actor per tuft | per tuft / merged |")
        r.add("|---|---|---|---|")
        for label, name in (("first frame", "Render_FirstFrame"), ("frame", "Render_Frame")):
            a, b = name + "/0", name + "/1"
            r.add("| %s | %s | %s | %s |" % (label, render.cell(a), render.cell(b),
                                             fmt_ratio(render.ratio(b, a))))
        if render.has("Render_Frame/1"):
            r.add("")
            r.add("Actors in the per-tuft scene: %.0f (the head included); share of the view "
                  "covered: %.2f (merged), %.2f (per tuft)." % (
                      render.counter("Render_Frame/1", "actors"),
                      render.counter("Render_Frame/0", "covered") or 0,
                      render.counter("Render_Frame/1", "covered") or 0))
        r.add("")

    r.add("### Targets (issue 6)")
    r.add("")
    r.add("| target | measured (wall-clock medians) | | from CPU times instead |")
    r.add("|---|---|---|---|")

    def target(label, value, ok, cpu=None):
        r.add("| %s | %s | %s | %s |" % (label, value, verdict(ok), cpu or "-"))

    def cpu_ratio(a, b):
        if not (r.has(a) and r.has(b)):
            return None
        return fmt_ratio(r.ms(a, "median", "cpu") / r.ms(b, "median", "cpu")) + "x"

    def cpu_ms(a):
        return fmt(r.ms(a, "median", "cpu")) + " ms" if r.has(a) else None

    v = r.ratio("VtkPipeline_Strips/1000", "Sweep_ToPolyData/1000/1")
    target("sweep + merge >= 10x faster than VTK (1000 tufts, to vtkPolyData), the mesh copied "
           "(hairToPolyData(const HairMesh&))",
           fmt_ratio(v) + "x", None if v is None else v >= 10,
           cpu_ratio("VtkPipeline_Strips/1000", "Sweep_ToPolyData/1000/1"))
    v = r.ratio("VtkPipeline_Strips/1000", "Sweep_HandOverToPolyData/1000/1")
    target("the same, the new mesh handed over (hairToPolyData(HairMesh&&))", fmt_ratio(v) + "x",
           None if v is None else v >= 10,
           cpu_ratio("VtkPipeline_Strips/1000", "Sweep_HandOverToPolyData/1000/1"))
    v = r.ratio("VtkPipeline_Strips/1000", "Sweep_UpdatePolyData/1000/1")
    target("the same, into the previous frame's arrays (updateHairPolyData)", fmt_ratio(v) + "x",
           None if v is None else v >= 10,
           cpu_ratio("VtkPipeline_Strips/1000", "Sweep_UpdatePolyData/1000/1"))
    v = r.ratio("VtkPipeline_Strips/1000", "Sweep_Reuse/1000/1")
    target("the same, sweep + merge into the HairMesh only", fmt_ratio(v) + "x",
           None if v is None else v >= 10, cpu_ratio("VtkPipeline_Strips/1000", "Sweep_Reuse/1000/1"))
    if r.has("Sweep_Reuse/1000/1"):
        t1 = r.ms("Sweep_Reuse/1000/1")
        target("1000 tufts <= 15 ms on one thread (reused buffers)", fmt(t1) + " ms", t1 <= 15,
               cpu_ms("Sweep_Reuse/1000/1"))
    v = r.ratio("Sweep_Reuse/1000/1", "Memcpy_Warm/1000")
    target("1000 tufts <= 3x memcpy, warm buffers", fmt_ratio(v) + "x",
           None if v is None else v <= 3, cpu_ratio("Sweep_Reuse/1000/1", "Memcpy_Warm/1000"))
    v = r.ratio("Sweep_Fresh/1000/1", "Memcpy_Fresh/1000")
    target("1000 tufts <= 3x memcpy, fresh buffers", fmt_ratio(v) + "x",
           None if v is None else v <= 3, cpu_ratio("Sweep_Fresh/1000/1", "Memcpy_Fresh/1000"))
    v = r.ratio("Sweep_Reuse/10000/1", "Sweep_Reuse/1000/1")
    target("10000 tufts <= 10.5x the 1000-tuft time", fmt_ratio(v) + "x",
           None if v is None else v <= 10.5, cpu_ratio("Sweep_Reuse/10000/1", "Sweep_Reuse/1000/1"))
    v = r.ratio("Sweep_Reuse/10000/1", "Sweep_Reuse/10000/2")
    target("2 threads >= 1.7x faster (10000 tufts, reused)", fmt_ratio(v) + "x",
           None if v is None else v >= 1.7)
    v = r.ratio("Sweep_Reuse/1000/1", "Sweep_Reuse/1000/2")
    target("2 threads >= 1.7x faster (1000 tufts, reused)", fmt_ratio(v) + "x",
           None if v is None else v >= 1.7)
    for name, label, limit in (("Edit_ResweepInPlace", "incremental edit <= 2 ms (same count)", 2),
                               ("Edit_ResweepResized", "incremental edit <= 2 ms (count changes)", 2),
                               ("Pick_VtkCellPicker/4", "pick <= 1 ms, 152k triangles, VTK", 1),
                               ("Pick_HeadSurfaceFirstHit/4", "pick <= 1 ms, 152k triangles, ours", 1),
                               ("Fill_Generate", "fill of ~1000 tufts generated <= 2 ms", 2),
                               ("Fill_GenerateAndSweep/1", "fill generated + swept <= 20 ms", 20)):
        if r.has(name):
            target(label, fmt(r.ms(name)) + " ms", r.ms(name) <= limit, cpu_ms(name))
    name = "Sweep_PeakMemory/10000/1"
    if r.has(name):
        v = r.counter(name, "peak_over_output")
        target("peak memory, 10000 tufts <= 1.5x the output", "%.3fx" % v, v <= 1.5)
    for case in (modeler or {}).get("cases", []):
        first = statistics.median(case["first_frame_ms"])
        target("modeler start to first frame <= 1.5 s (%s)" % case["name"], fmt(first) + " ms",
               first <= 1500, "process %s ms, CPU %s ms" % (
                   fmt(statistics.median(case["process_ms"])),
                   fmt(statistics.median(case["cpu_ms"]))))
    return "\n".join(r.lines) + "\n"


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    context, stats = load(sys.argv[1])
    folder = os.path.dirname(os.path.abspath(sys.argv[1]))
    render = modeler = document = None
    if os.path.exists(os.path.join(folder, "render.json")):
        render = Report(load(os.path.join(folder, "render.json"))[1])
    if os.path.exists(os.path.join(folder, "document.json")):
        document = Report(load(os.path.join(folder, "document.json"))[1])
    if os.path.exists(os.path.join(folder, "modeler.json")):
        with open(os.path.join(folder, "modeler.json")) as f:
            modeler = json.load(f)
    text = build(context, stats, render, modeler, document)
    if len(sys.argv) > 2:
        with open(sys.argv[2], "w") as f:
            f.write(text)
        print("wrote " + os.path.abspath(sys.argv[2]))
    print(text)


if __name__ == "__main__":
    main()
