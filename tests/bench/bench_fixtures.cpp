#include "bench_fixtures.h"

#include "tuft/error.h"
#include "tuft/vtk/head_io.h"

#include <glm/geometric.hpp>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <malloc.h>
#include <map>
#include <new>
#include <utility>

namespace tuft::bench {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;
constexpr double kScalpRadius = 9.0;

Vec3 direction(double theta, double phi) {
  return {std::cos(phi) * std::cos(theta), std::cos(phi) * std::sin(theta), std::sin(phi)};
}

// A point `lift` above the sphere at azimuth theta and elevation phi (radians).
Vec3 onScalp(double theta, double phi, double lift) {
  return kHeadCenter + (kScalpRadius + lift) * direction(theta, phi);
}

// A reproducible value in [0, 1) for tuft i and channel c (a 32-bit integer hash).
double unitHash(std::size_t i, std::uint32_t c) {
  std::uint32_t x = std::uint32_t(i) * 0x9e3779b9u + c * 0x85ebca6bu + 0x632be59bu;
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x / 4294967296.0;
}

Vec3 directionDegrees(double thetaDegrees, double phiDegrees) {
  return direction(thetaDegrees * kDegree, phiDegrees * kDegree);
}

HeadMesh icosphere(int subdivisions, double radius) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> unit = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                            {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                            {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (Vec3& v : unit) v = glm::normalize(v);
  HeadMesh mesh;
  mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  mesh.vertices = unit;
  for (int s = 0; s < subdivisions; ++s) mesh = splitTriangles(mesh);
  for (Vec3& v : mesh.vertices) v = radius * glm::normalize(v);
  mesh.name = "icosphere";
  mesh.center = Vec3(0.0);
  return mesh;
}

// Large arrays are new pages from the kernel, given back when freed: glibc's adaptive
// threshold would otherwise recycle freed arrays below 32 MiB without returning them, and
// whether a "fresh" buffer needs page faults would depend on which benchmarks ran before
// (the benchmarks of fresh outputs also call malloc_trim between iterations, which catches
// the large blocks glibc still serves from free heap memory).
// Small blocks, on the other hand, stay in the heap once freed, as they do in a long-running
// program where glibc's adaptive thresholds have grown (fixing the mmap threshold above would
// otherwise also fix the trim threshold at 128 KiB, and the sweep's per-tuft sample lists would
// come back as new pages on every sweep).
const bool gFixedMmapThreshold =
    mallopt(M_MMAP_THRESHOLD, 1 << 20) == 1 && mallopt(M_TRIM_THRESHOLD, 512 << 20) == 1;

// Heap accounting for the replaced operator new/delete below.
std::atomic<std::size_t> gHeapBytes{0};
std::atomic<std::size_t> gHeapPeak{0};

void* countedAllocate(std::size_t size) {
  void* p = std::malloc(size == 0 ? 1 : size);
  if (!p) throw std::bad_alloc();
  const std::size_t now = gHeapBytes.fetch_add(malloc_usable_size(p)) + malloc_usable_size(p);
  std::size_t peak = gHeapPeak.load();
  while (now > peak && !gHeapPeak.compare_exchange_weak(peak, now)) {
  }
  return p;
}

void countedFree(void* p) {
  if (!p) return;
  gHeapBytes.fetch_sub(malloc_usable_size(p));
  std::free(p);
}

} // namespace

std::vector<TuftGeometry> syntheticHairstyle(std::size_t count) {
  std::vector<TuftGeometry> tufts(count);
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  // Roots between 20 degrees below the equator (the nape) and 75 above (near the crown),
  // evenly spread over that band of the sphere.
  const double zLow = std::sin(-20 * kDegree), zHigh = std::sin(75 * kDegree);
  for (std::size_t i = 0; i < count; ++i) {
    const double theta = golden * double(i);
    const double phi = std::asin(zLow + (zHigh - zLow) * (double(i) + 0.5) / double(count));
    const double step = (17.0 + 6.0 * unitHash(i, 0)) * kDegree; // along the scalp
    const double twist = (unitHash(i, 1) - 0.5) * 8.0 * kDegree; // sideways drift
    TuftGeometry& t = tufts[i];
    t.id = std::int32_t(i + 1);
    t.controlPoints = {onScalp(theta, phi, 0.0), onScalp(theta + twist, phi - step, 1.0),
                       onScalp(theta + 2 * twist, phi - 2 * step, 1.3),
                       onScalp(theta + 3 * twist, phi - 3 * step, 1.5)};
    // The flick: out from the head and down, 2.5 cm.
    const Vec3 out = glm::normalize(t.controlPoints[3] - kHeadCenter);
    t.controlPoints.push_back(t.controlPoints[3] +
                              2.5 * glm::normalize(0.8 * out + Vec3(0, 0, -0.6)));
    t.maxDiameter = 0.05 * (30.0 + 40.0 * unitHash(i, 2));
    t.peak = 0.3 + 0.3 * unitHash(i, 3);
    t.profile = ProfileShape::Smooth;
    t.color = {std::uint8_t(60 + i % 40), 0x3b, 0x8c};
  }
  return tufts;
}

SweepOptions sweepOptions(int threads) {
  SweepOptions options;
  options.threads = threads;
  return options;
}

const HeadMesh& benchHead(std::string* source) {
  static std::string from;
  static const HeadMesh head = [] {
    try {
      HeadMesh h = tuft::vtk::loadBuiltinHead("mannequin");
      from = "mannequin";
      return h;
    } catch (const tuft::Error& e) {
      from = std::string("icosphere (no builtin mannequin: ") + e.what() + ")";
      return icosphere(5, kScalpRadius);
    }
  }();
  if (source) *source = from;
  return head;
}

HeadMesh splitTriangles(const HeadMesh& head) {
  HeadMesh out = head;
  out.triangles.clear();
  out.triangles.reserve(4 * head.triangles.size());
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
  auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const std::pair<std::uint32_t, std::uint32_t> key(std::min(a, b), std::max(a, b));
    const auto it = midpoints.find(key);
    if (it != midpoints.end()) return it->second;
    out.vertices.push_back(0.5 * (head.vertices[a] + head.vertices[b]));
    const auto index = static_cast<std::uint32_t>(out.vertices.size() - 1);
    midpoints.emplace(key, index);
    return index;
  };
  for (const auto& t : head.triangles) {
    const std::uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]),
                        ca = midpoint(t[2], t[0]);
    out.triangles.push_back({t[0], ab, ca});
    out.triangles.push_back({t[1], bc, ab});
    out.triangles.push_back({t[2], ca, bc});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

const FillCase& fullHeadFill() {
  static const FillCase c = [] {
    FillCase f;
    const HeadMesh& head = benchHead();
    f.surface = std::make_unique<HeadSurface>(head);
    const Vec3 h = head.center;
    Tuft base;
    base.id = 1;
    base.name = "back";
    const double theta = 90, phi = 20; // the back of the head (+Y), a little above H
    const auto hit = f.surface->scalpPoint(directionDegrees(theta, phi));
    const double r = hit ? glm::length(hit->point - h) : 9.0;
    base.points = {h + r * directionDegrees(theta, phi),
                   h + (r + 1.0) * directionDegrees(theta, phi - 18),
                   h + (r + 1.3) * directionDegrees(theta + 3, phi - 36),
                   h + (r + 1.5) * directionDegrees(theta + 6, phi - 54)};
    base.points.push_back(base.points.back() + Vec3(0, 2.0, -1.5)); // the flick
    base.d = 50;
    base.p = 40;
    Fill fill;
    fill.id = 1;
    fill.start = fill.end = 1;
    fill.mW = 100;
    fill.mU = 90;
    fill.mD = 90;
    f.project.name = "full-head fill";
    f.project.tufts = {base};
    f.project.fills = {fill};
    // k (eq. 3) chosen so that the fill makes about a thousand tufts on the mannequin.
    f.project.settings.k = 2.05;
    return f;
  }();
  return c;
}

std::size_t heapBytes() {
  return gHeapBytes.load();
}
std::size_t heapPeak() {
  return gHeapPeak.load();
}
void resetHeapPeak() {
  gHeapPeak.store(gHeapBytes.load());
}

} // namespace tuft::bench

// The whole program's operator new and delete, counted (see heapBytes).
void* operator new(std::size_t size) {
  return tuft::bench::countedAllocate(size);
}
void* operator new[](std::size_t size) {
  return tuft::bench::countedAllocate(size);
}
void operator delete(void* p) noexcept {
  tuft::bench::countedFree(p);
}
void operator delete[](void* p) noexcept {
  tuft::bench::countedFree(p);
}
void operator delete(void* p, std::size_t) noexcept {
  tuft::bench::countedFree(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  tuft::bench::countedFree(p);
}
