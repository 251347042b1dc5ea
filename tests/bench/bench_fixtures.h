#pragma once
//! \file bench_fixtures.h
//! Inputs shared by the benchmarks: a synthetic hairstyle of any size, the builtin head, and
//! a counter of the bytes the program holds on the heap (for peak-memory figures).

#include "tuft/head.h"
#include "tuft/project.h"
#include "tuft/sweep.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace tuft::bench {

//! What every benchmark shares: wall-clock time (the sweep runs its own threads), the CPU
//! time of the whole process beside it, milliseconds, and the fastest repetition beside the
//! median (on a shared machine the fastest is the one least disturbed).
inline void common(benchmark::internal::Benchmark* b) {
  b->UseRealTime()->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
  b->ComputeStatistics(
      "min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}

//! H of the synthetic hairstyle and the burying distance f (the project default).
inline const Vec3 kHeadCenter{0.0, 0.0, 0.0};
constexpr double kBurying = 1.0;

//! `count` tufts of 5 control points each, rooted evenly (a Fibonacci spiral) on a 9 cm
//! sphere around H between the crown and the nape, each lying on the scalp for three
//! segments, then hanging and flicking out at the tip, like the bundled samples. Diameters
//! 1.5..3.5 cm (d = 30..70 at the default diameter scale), peaks 0.3..0.6, smooth profiles.
//! Deterministic: the same count always gives the same tufts.
std::vector<TuftGeometry> syntheticHairstyle(std::size_t count);

//! Default sweep options on one thread (or `threads`).
SweepOptions sweepOptions(int threads = 1);

//! The builtin head "mannequin" when it can be loaded; otherwise a 9 cm icosphere of 20480
//! triangles, so that the benchmarks still run. `source` receives which one it is.
const HeadMesh& benchHead(std::string* source = nullptr);

//! One tuft at the back of the builtin head, filled once around the whole head (start = end)
//! with crown and neck columns (m_W = 100, m_U = m_D = 90, k = 2.05): about a thousand tufts
//! on the mannequin, the project of the "full-head fill" figures and of the render
//! benchmarks. `surface` is the head the fill is generated on.
struct FillCase {
  std::unique_ptr<HeadSurface> surface;
  Project project;
};
const FillCase& fullHeadFill();

//! `head` with every triangle split into four (midpoints of the edges, not moved): four times
//! the triangles on the same surface.
HeadMesh splitTriangles(const HeadMesh& head);

//! Bytes currently allocated through operator new, and the most since the last
//! resetHeapPeak(). Counted by the replaced global operator new/delete of the benchmark
//! program (VTK's own arrays use malloc and are not counted).
std::size_t heapBytes();
std::size_t heapPeak();
void resetHeapPeak();

} // namespace tuft::bench
