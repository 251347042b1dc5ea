#include "tuft/head.h"

#include "tuft/error.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace tuft {

// ---------------------------------------------------------------------------------------------
// Validation, bounds, axes, orientation
// ---------------------------------------------------------------------------------------------

void validateHead(const HeadMesh& head, const std::string& source) {
  if (head.triangles.empty()) throw InvalidInput(source + ": no triangles");
  for (std::size_t i = 0; i < head.vertices.size(); ++i) {
    const Vec3& v = head.vertices[i];
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
      throw InvalidInput(source + ": vertex " + std::to_string(i) + " is not finite");
  }
  const std::size_t n = head.vertices.size();
  for (std::size_t i = 0; i < head.triangles.size(); ++i) {
    for (std::uint32_t index : head.triangles[i]) {
      if (index >= n)
        throw InvalidInput(source + ": triangle " + std::to_string(i) + " refers to vertex " +
                           std::to_string(index) + " of " + std::to_string(n));
    }
  }
  // Degenerate faces are skipped by the ray queries, so a head of nothing else has no surface
  // to grow hair on: the generator would keep its interpolated roots in the air.
  const bool anyArea =
      std::any_of(head.triangles.begin(), head.triangles.end(), [&](const auto& t) {
        const Vec3 normal = glm::cross(head.vertices[t[1]] - head.vertices[t[0]],
                                       head.vertices[t[2]] - head.vertices[t[0]]);
        return normal.x != 0 || normal.y != 0 || normal.z != 0;
      });
  if (!anyArea)
    throw InvalidInput(source + ": no triangle with a non-zero area: all " +
                       std::to_string(head.triangles.size()) + " are degenerate");
  if (!std::isfinite(head.center.x) || !std::isfinite(head.center.y) ||
      !std::isfinite(head.center.z))
    throw InvalidInput(source + ": the centre H is not finite");
}

Bounds headBounds(const HeadMesh& head) {
  Bounds b;
  for (const Vec3& v : head.vertices) b.extend(v);
  return b;
}

Axis parseAxis(const std::string& text, const std::string& what) {
  std::string t;
  for (char c : text) {
    if (c != ' ' && c != '\t') t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  bool negative = false;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) {
    negative = t[0] == '-';
    t.erase(0, 1);
  }
  if (t == "x") return negative ? Axis::NegX : Axis::PosX;
  if (t == "y") return negative ? Axis::NegY : Axis::PosY;
  if (t == "z") return negative ? Axis::NegZ : Axis::PosZ;
  throw InvalidInput(what + ": \"" + text + "\" is not an axis (expected one of +x, -x, +y, -y, " +
                     "+z, -z)");
}

std::string axisName(Axis axis) {
  switch (axis) {
  case Axis::PosX:
    return "+x";
  case Axis::NegX:
    return "-x";
  case Axis::PosY:
    return "+y";
  case Axis::NegY:
    return "-y";
  case Axis::PosZ:
    return "+z";
  case Axis::NegZ:
    return "-z";
  }
  return "?";
}

namespace {

Vec3 axisVector(Axis axis) {
  switch (axis) {
  case Axis::PosX:
    return {1, 0, 0};
  case Axis::NegX:
    return {-1, 0, 0};
  case Axis::PosY:
    return {0, 1, 0};
  case Axis::NegY:
    return {0, -1, 0};
  case Axis::PosZ:
    return {0, 0, 1};
  case Axis::NegZ:
    return {0, 0, -1};
  }
  return {0, 0, 1};
}

} // namespace

void orientHead(HeadMesh& head, Axis up, Axis front) {
  const Vec3 u = axisVector(up);
  const Vec3 f = axisVector(front);
  if (std::abs(glm::dot(u, f)) > 0.5)
    throw InvalidInput("head orientation: up " + axisName(up) + " and front " + axisName(front) +
                       " are parallel");
  // The modelling frame's axes expressed in the file's frame: +Z is the file's up, -Y its
  // front, and +X completes a right-handed frame, so the map is a proper rotation (a signed
  // permutation, hence exact in floating point).
  const Vec3 ez = u;
  const Vec3 ey = -f;
  const Vec3 ex = glm::cross(ey, ez);
  auto map = [&](const Vec3& p) { return Vec3(glm::dot(p, ex), glm::dot(p, ey), glm::dot(p, ez)); };
  for (Vec3& v : head.vertices) v = map(v);
  head.center = map(head.center);
}

// ---------------------------------------------------------------------------------------------
// Sphere fit
// ---------------------------------------------------------------------------------------------

namespace {

// Solves the 4x4 system a x = b by Gaussian elimination with partial pivoting; false when the
// matrix is (numerically) singular: a pivot not above 1e-12 times the scale of its column.
// The columns of the sphere fit have different units (lengths squared for the centre, 1 for
// the constant), so each has its own scale: one scale for all called a sphere of radius 1e6
// or 1e-7 flat.
bool solve4(double a[4][4], double b[4], double x[4], const double columnScale[4]) {
  for (int col = 0; col < 4; ++col) {
    int pivot = col;
    for (int r = col + 1; r < 4; ++r)
      if (std::abs(a[r][col]) > std::abs(a[pivot][col])) pivot = r;
    if (!(std::abs(a[pivot][col]) > 1e-12 * columnScale[col])) return false;
    if (pivot != col) {
      for (int c = 0; c < 4; ++c) std::swap(a[col][c], a[pivot][c]);
      std::swap(b[col], b[pivot]);
    }
    for (int r = col + 1; r < 4; ++r) {
      const double factor = a[r][col] / a[col][col];
      for (int c = col; c < 4; ++c) a[r][c] -= factor * a[col][c];
      b[r] -= factor * b[col];
    }
  }
  for (int r = 3; r >= 0; --r) {
    double s = b[r];
    for (int c = r + 1; c < 4; ++c) s -= a[r][c] * x[c];
    x[r] = s / a[r][r];
  }
  return true;
}

} // namespace

Vec3 fitCraniumCenter(const HeadMesh& head) {
  const Bounds b = headBounds(head);
  if (b.empty()) throw InvalidInput(head.name + ": cannot fit the cranium: no vertices");
  const double middle = 0.5 * (b.min.z + b.max.z);
  std::vector<Vec3> upper;
  for (const Vec3& v : head.vertices)
    if (v.z > middle) upper.push_back(v);
  if (upper.size() < 4)
    throw InvalidInput(head.name + ": cannot fit the cranium: fewer than 4 vertices above z = " +
                       std::to_string(middle));
  // The algebraic fit |p|^2 = 2 c.p + k is linear in (c, k). Points are taken relative to
  // their mean so that the normal equations stay well conditioned far from the origin.
  Vec3 mean(0.0);
  for (const Vec3& p : upper) mean += p;
  mean /= static_cast<double>(upper.size());
  double ata[4][4] = {};
  double atb[4] = {};
  double spread = 0;
  for (const Vec3& v : upper) {
    const Vec3 p = v - mean;
    const double row[4] = {2 * p.x, 2 * p.y, 2 * p.z, 1.0};
    const double rhs = glm::dot(p, p);
    spread += rhs;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) ata[i][j] += row[i] * row[j];
      atb[i] += row[i] * rhs;
    }
  }
  double x[4] = {};
  // Coplanar or collinear points leave the centre undetermined.
  // The scales of the columns: sum |2 p|^2 for the centre's (a plane of points leaves one of
  // them at rounding noise of that), the count for the constant's.
  const double scales[4] = {4 * spread, 4 * spread, 4 * spread, double(upper.size())};
  if (!solve4(ata, atb, x, scales))
    throw InvalidInput(head.name + ": cannot fit the cranium: the upper vertices lie in a plane");
  return mean + Vec3(x[0], x[1], x[2]);
}

// ---------------------------------------------------------------------------------------------
// HeadSurface: a bounding volume hierarchy over the triangles
// ---------------------------------------------------------------------------------------------

namespace {

// One BVH node. An interior node's children are nodes[first] and nodes[first + 1]; a leaf
// (count > 0) holds the triangles tris[first .. first + count).
struct Node {
  double lo[3];
  double hi[3];
  std::uint32_t first = 0;
  std::uint32_t count = 0;
};

// A triangle as Moller-Trumbore uses it: a corner and the two edges from it.
struct PackedTriangle {
  Vec3 v0;
  Vec3 e1;
  Vec3 e2;
  std::uint32_t index = 0; //!< index in HeadMesh::triangles
};

constexpr int kBins = 16;               // SAH bins per axis
constexpr std::uint32_t kLeafSize = 4;  // a node with this many triangles or fewer is a leaf
constexpr std::uint32_t kSahDepth = 40; // from this depth on, median splits bound the depth
constexpr int kStackSize = 96;          // more than the deepest tree the build makes (40 + 32 + 1)

struct Box {
  Vec3 lo{std::numeric_limits<double>::max()};
  Vec3 hi{-std::numeric_limits<double>::max()};
  void grow(const Vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void grow(const Box& o) {
    lo = glm::min(lo, o.lo);
    hi = glm::max(hi, o.hi);
  }
  double area() const {
    if (lo.x > hi.x) return 0;
    const Vec3 d = hi - lo;
    return d.x * d.y + d.y * d.z + d.z * d.x;
  }
};

// Ray with its direction's reciprocal for the slab test. Zero components are replaced by a
// tiny value there so that a ray lying in a slab's plane gives +-inf rather than NaN.
struct Ray {
  Vec3 origin;
  Vec3 dir;
  Vec3 inv;
};

Ray makeRay(const Vec3& origin, const Vec3& dir) {
  Ray r;
  r.origin = origin;
  r.dir = dir;
  for (int i = 0; i < 3; ++i) {
    const double d = std::abs(dir[i]) < 1e-30 ? std::copysign(1e-30, dir[i]) : dir[i];
    r.inv[i] = 1.0 / d;
  }
  return r;
}

// Entry and exit parameters of the ray in the node's box; false when it misses (or the box
// lies behind the origin).
inline bool slab(const Ray& r, const Node& n, double& tEnter, double& tExit) {
  double t0 = 0.0;
  double t1 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    double a = (n.lo[i] - r.origin[i]) * r.inv[i];
    double b = (n.hi[i] - r.origin[i]) * r.inv[i];
    if (a > b) std::swap(a, b);
    t0 = a > t0 ? a : t0;
    t1 = b < t1 ? b : t1;
  }
  tEnter = t0;
  tExit = t1;
  return t0 <= t1;
}

// Moller-Trumbore. The barycentric test is widened by a relative 1e-9 so that a ray through
// a shared edge or vertex hits at least one of the triangles there.
inline bool intersect(const Ray& r, const PackedTriangle& tri, double& t) {
  constexpr double kEdgeSlack = 1e-9;
  const Vec3 p = glm::cross(r.dir, tri.e2);
  const double det = glm::dot(tri.e1, p);
  if (det == 0.0 || !std::isfinite(det)) return false;
  const double invDet = 1.0 / det;
  const Vec3 s = r.origin - tri.v0;
  const double u = glm::dot(s, p) * invDet;
  if (u < -kEdgeSlack || u > 1.0 + kEdgeSlack) return false;
  const Vec3 q = glm::cross(s, tri.e1);
  const double v = glm::dot(r.dir, q) * invDet;
  if (v < -kEdgeSlack || u + v > 1.0 + kEdgeSlack) return false;
  t = glm::dot(tri.e2, q) * invDet;
  return t > 0.0;
}

// The pseudo-normals of one packed triangle (Baerentzen and Aanaes 2005): the sign of a
// signed distance is that of (p - q).n with n the pseudo-normal of the feature q lies on.
struct TrianglePseudoNormals {
  Vec3 face{0.0};             //!< unit face normal
  std::array<Vec3, 3> edge{}; //!< edges v0v1, v1v2, v2v0: sum of the adjacent face normals
  std::array<std::uint32_t, 3> vertex{}; //!< corners, for the vertex pseudo-normals
};

// The feature of a triangle that a closest point lies on.
enum class Feature { Face, Vertex0, Vertex1, Vertex2, Edge01, Edge12, Edge20 };

// The point of triangle (a, b, c) nearest to p, and its feature (Ericson, Real-Time Collision
// Detection, 5.1.5: Voronoi regions tested in turn).
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                       Feature& feature) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) {
    feature = Feature::Vertex0;
    return a;
  }
  const Vec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) {
    feature = Feature::Vertex1;
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    feature = Feature::Edge01;
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Vec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) {
    feature = Feature::Vertex2;
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    feature = Feature::Edge20;
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    feature = Feature::Edge12;
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  feature = Feature::Face;
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Squared distance from p to a node's box (0 inside it).
inline double boxDistance2(const Vec3& p, const Node& n) {
  double d2 = 0;
  for (int i = 0; i < 3; ++i) {
    const double d = p[i] < n.lo[i] ? n.lo[i] - p[i] : p[i] > n.hi[i] ? p[i] - n.hi[i] : 0.0;
    d2 += d * d;
  }
  return d2;
}

} // namespace

struct HeadSurface::Impl {
  HeadMesh mesh;
  std::vector<Node> nodes;
  std::vector<PackedTriangle> tris;
  std::vector<TrianglePseudoNormals> pseudo; //!< one per entry of tris, in its order
  std::vector<Vec3> vertexNormals;           //!< angle-weighted, one per mesh vertex

  void build();
  void buildPseudoNormals();
  std::optional<SurfaceHit> query(const Vec3& origin, const Vec3& dir, bool farthest) const;
  NearestSurfacePoint nearest(const Vec3& p) const;
};

void HeadSurface::Impl::build() {
  // Degenerate triangles (zero area: repeated or collinear corners) can never be hit in a
  // meaningful way, so they stay out of the tree.
  std::vector<PackedTriangle> packed;
  packed.reserve(mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    PackedTriangle p;
    p.v0 = mesh.vertices[t[0]];
    p.e1 = mesh.vertices[t[1]] - p.v0;
    p.e2 = mesh.vertices[t[2]] - p.v0;
    p.index = static_cast<std::uint32_t>(i);
    const Vec3 n = glm::cross(p.e1, p.e2);
    if (!(glm::dot(n, n) > 0.0)) continue;
    packed.push_back(p);
  }
  tris = std::move(packed);
  nodes.clear();
  if (tris.empty()) return;

  const std::size_t count = tris.size();
  std::vector<Box> boxes(count);
  std::vector<Vec3> centroids(count);
  for (std::size_t i = 0; i < count; ++i) {
    const PackedTriangle& t = tris[i];
    boxes[i].grow(t.v0);
    boxes[i].grow(t.v0 + t.e1);
    boxes[i].grow(t.v0 + t.e2);
    centroids[i] = t.v0 + (t.e1 + t.e2) / 3.0;
  }
  std::vector<std::uint32_t> order(count);
  std::iota(order.begin(), order.end(), 0u);

  // Boxes are widened by a hair so that a triangle lying in a box face is still inside after
  // rounding in the slab test.
  Box all;
  for (const Box& b : boxes) all.grow(b);
  const double slack = 1e-9 * std::max(1.0, glm::length(all.hi - all.lo));

  nodes.reserve(2 * count / kLeafSize + 1);
  nodes.emplace_back();
  struct Task {
    std::uint32_t node, first, count, depth;
  };
  std::vector<Task> tasks{{0, 0, static_cast<std::uint32_t>(count), 0}};
  while (!tasks.empty()) {
    const Task task = tasks.back();
    tasks.pop_back();
    Box bounds, centroidBounds;
    for (std::uint32_t i = task.first; i < task.first + task.count; ++i) {
      bounds.grow(boxes[order[i]]);
      centroidBounds.grow(centroids[order[i]]);
    }
    Node& node = nodes[task.node];
    for (int a = 0; a < 3; ++a) {
      node.lo[a] = bounds.lo[a] - slack;
      node.hi[a] = bounds.hi[a] + slack;
    }
    node.first = task.first;
    node.count = task.count;
    if (task.count <= kLeafSize) continue;

    // Binned surface area heuristic (Wald 2007): the split plane among kBins - 1 candidates
    // per axis with the least sum of area x count over the two sides.
    int bestAxis = -1;
    int bestSplit = 0;
    double bestCost = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 3 && task.depth < kSahDepth; ++axis) {
      const double lo = centroidBounds.lo[axis];
      const double extent = centroidBounds.hi[axis] - lo;
      if (!(extent > 0)) continue;
      const double scale = kBins / extent;
      Box binBox[kBins];
      std::uint32_t binCount[kBins] = {};
      for (std::uint32_t i = task.first; i < task.first + task.count; ++i) {
        const std::uint32_t k = order[i];
        const int bin = std::min(kBins - 1, static_cast<int>((centroids[k][axis] - lo) * scale));
        ++binCount[bin];
        binBox[bin].grow(boxes[k]);
      }
      double leftArea[kBins - 1];
      std::uint32_t leftCount[kBins - 1];
      Box acc;
      std::uint32_t n = 0;
      for (int i = 0; i < kBins - 1; ++i) {
        acc.grow(binBox[i]);
        n += binCount[i];
        leftArea[i] = acc.area();
        leftCount[i] = n;
      }
      acc = Box();
      n = 0;
      for (int i = kBins - 1; i > 0; --i) {
        acc.grow(binBox[i]);
        n += binCount[i];
        const std::uint32_t left = leftCount[i - 1];
        if (left == 0 || n == 0) continue;
        const double cost = leftArea[i - 1] * left + acc.area() * n;
        if (cost < bestCost) {
          bestCost = cost;
          bestAxis = axis;
          bestSplit = i;
        }
      }
    }

    std::uint32_t mid;
    if (bestAxis >= 0) {
      const double lo = centroidBounds.lo[bestAxis];
      const double scale = kBins / (centroidBounds.hi[bestAxis] - lo);
      auto begin = order.begin() + task.first;
      auto split = std::partition(begin, begin + task.count, [&](std::uint32_t k) {
        const int bin =
            std::min(kBins - 1, static_cast<int>((centroids[k][bestAxis] - lo) * scale));
        return bin < bestSplit;
      });
      mid = static_cast<std::uint32_t>(split - order.begin());
    } else {
      // Deep in the tree (or all centroids equal): the median along the widest axis, which
      // halves the count and so bounds the depth whatever the input.
      const Vec3 extent = centroidBounds.hi - centroidBounds.lo;
      const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0
                       : extent.y >= extent.z                       ? 1
                                                                    : 2;
      mid = task.first + task.count / 2;
      auto begin = order.begin() + task.first;
      std::nth_element(begin, order.begin() + mid, begin + task.count,
                       [&](std::uint32_t a, std::uint32_t b) {
                         return centroids[a][axis] < centroids[b][axis];
                       });
    }
    if (mid == task.first || mid == task.first + task.count) mid = task.first + task.count / 2;

    const std::uint32_t left = static_cast<std::uint32_t>(nodes.size());
    nodes.emplace_back();
    nodes.emplace_back();
    nodes[task.node].first = left;
    nodes[task.node].count = 0;
    const Task l{left, task.first, mid - task.first, task.depth + 1};
    const Task r{left + 1, mid, task.first + task.count - mid, task.depth + 1};
    tasks.push_back(l);
    tasks.push_back(r);
  }

  std::vector<PackedTriangle> sorted(count);
  for (std::size_t i = 0; i < count; ++i) sorted[i] = tris[order[i]];
  tris = std::move(sorted);
}

void HeadSurface::Impl::buildPseudoNormals() {
  // Angle-weighted vertex normals and, per edge, the sum of the unit normals of the faces
  // that share it; both over the triangles of the tree (those of non-zero area).
  vertexNormals.assign(mesh.vertices.size(), Vec3(0.0));
  pseudo.assign(tris.size(), TrianglePseudoNormals());
  std::unordered_map<std::uint64_t, Vec3> edgeSums;
  edgeSums.reserve(tris.size() * 2);
  const auto edgeKey = [](std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
  };
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const auto& t = mesh.triangles[tris[i].index];
    TrianglePseudoNormals& n = pseudo[i];
    n.vertex = t;
    n.face = glm::normalize(glm::cross(tris[i].e1, tris[i].e2));
    for (int k = 0; k < 3; ++k) {
      const Vec3& corner = mesh.vertices[t[k]];
      const Vec3 u = mesh.vertices[t[(k + 1) % 3]] - corner;
      const Vec3 w = mesh.vertices[t[(k + 2) % 3]] - corner;
      const double lu = glm::length(u), lw = glm::length(w);
      if (lu > 0 && lw > 0)
        vertexNormals[t[k]] +=
            std::acos(std::clamp(glm::dot(u, w) / (lu * lw), -1.0, 1.0)) * n.face;
      edgeSums[edgeKey(t[k], t[(k + 1) % 3])] += n.face;
    }
  }
  for (std::size_t i = 0; i < tris.size(); ++i)
    for (int k = 0; k < 3; ++k)
      pseudo[i].edge[k] = edgeSums[edgeKey(pseudo[i].vertex[k], pseudo[i].vertex[(k + 1) % 3])];
}

NearestSurfacePoint HeadSurface::Impl::nearest(const Vec3& p) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    throw InvalidInput("head distance: point (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                       ", " + std::to_string(p.z) + ") is not finite");
  NearestSurfacePoint best;
  if (nodes.empty()) return best; // validateHead leaves at least one triangle of some area
  double bestD2 = std::numeric_limits<double>::infinity();
  std::size_t bestTri = 0;
  Feature bestFeature = Feature::Face;
  // Depth first, the nearer child first, skipping every box farther than the best so far.
  std::uint32_t stack[kStackSize];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes[stack[--top]];
    if (boxDistance2(p, node) >= bestD2) continue;
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        const PackedTriangle& t = tris[i];
        Feature feature;
        const Vec3 q = closestOnTriangle(p, t.v0, t.v0 + t.e1, t.v0 + t.e2, feature);
        const Vec3 d = p - q;
        const double d2 = glm::dot(d, d);
        if (d2 < bestD2) {
          bestD2 = d2;
          bestTri = i;
          bestFeature = feature;
          best.point = q;
        }
      }
      continue;
    }
    std::uint32_t a = node.first, b = node.first + 1;
    if (boxDistance2(p, nodes[b]) < boxDistance2(p, nodes[a])) std::swap(a, b);
    stack[top++] = b; // popped after the nearer one
    stack[top++] = a;
  }
  const TrianglePseudoNormals& n = pseudo[bestTri];
  Vec3 normal = n.face;
  switch (bestFeature) {
  case Feature::Face:
    normal = n.face;
    break;
  case Feature::Vertex0:
  case Feature::Vertex1:
  case Feature::Vertex2:
    normal = vertexNormals[n.vertex[static_cast<int>(bestFeature) - 1]];
    break;
  case Feature::Edge01:
    normal = n.edge[0];
    break;
  case Feature::Edge12:
    normal = n.edge[1];
    break;
  case Feature::Edge20:
    normal = n.edge[2];
    break;
  }
  const double length = glm::length(normal);
  best.normal = length > 0 ? normal / length : n.face;
  const double distance = std::sqrt(bestD2);
  best.signedDistance = glm::dot(p - best.point, best.normal) < 0 ? -distance : distance;
  best.triangle = tris[bestTri].index;
  return best;
}

std::optional<SurfaceHit> HeadSurface::Impl::query(const Vec3& origin, const Vec3& dir,
                                                   bool farthest) const {
  const double length = glm::length(dir);
  if (!(length > 0) || !std::isfinite(length))
    throw InvalidInput("head ray: direction (" + std::to_string(dir.x) + ", " +
                       std::to_string(dir.y) + ", " + std::to_string(dir.z) +
                       ") is zero or not finite");
  if (nodes.empty()) return std::nullopt;
  const Ray ray = makeRay(origin, dir / length);

  // The search keeps the best hit so far and skips every box that cannot improve it: for the
  // first hit, boxes entered beyond it; for the last hit, boxes left before it.
  double bestT = farthest ? 0.0 : std::numeric_limits<double>::infinity();
  std::int64_t bestTri = -1;
  std::uint32_t stack[kStackSize];
  int top = 0;
  double tEnter, tExit;
  if (!slab(ray, nodes[0], tEnter, tExit)) return std::nullopt;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes[stack[--top]];
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        double t;
        if (!intersect(ray, tris[i], t)) continue;
        if (farthest ? t > bestT : t < bestT) {
          bestT = t;
          bestTri = i;
        }
      }
      continue;
    }
    // Test both children here and visit the more promising one first.
    double enterA, exitA, enterB, exitB;
    bool hitA = slab(ray, nodes[node.first], enterA, exitA);
    bool hitB = slab(ray, nodes[node.first + 1], enterB, exitB);
    if (farthest) {
      hitA = hitA && exitA >= bestT;
      hitB = hitB && exitB >= bestT;
    } else {
      hitA = hitA && enterA <= bestT;
      hitB = hitB && enterB <= bestT;
    }
    std::uint32_t a = node.first, b = node.first + 1;
    const bool bFirst = farthest ? exitB > exitA : enterB < enterA;
    if (hitA && hitB) {
      // Pushed last is popped first.
      if (bFirst) std::swap(a, b);
      stack[top++] = b;
      stack[top++] = a;
    } else if (hitA) {
      stack[top++] = a;
    } else if (hitB) {
      stack[top++] = b;
    }
  }
  if (bestTri < 0) return std::nullopt;

  const PackedTriangle& tri = tris[static_cast<std::size_t>(bestTri)];
  SurfaceHit hit;
  hit.distance = bestT;
  hit.point = ray.origin + bestT * ray.dir;
  hit.normal = glm::normalize(glm::cross(tri.e1, tri.e2));
  hit.triangle = tri.index;
  return hit;
}

HeadSurface::HeadSurface(const HeadMesh& head) : impl_(std::make_unique<Impl>()) {
  validateHead(head, head.name.empty() ? "head" : head.name);
  impl_->mesh = head;
  impl_->build();
  impl_->buildPseudoNormals();
}

HeadSurface::~HeadSurface() = default;
HeadSurface::HeadSurface(HeadSurface&&) noexcept = default;
HeadSurface& HeadSurface::operator=(HeadSurface&&) noexcept = default;

std::optional<SurfaceHit> HeadSurface::firstHit(const Vec3& origin, const Vec3& dir) const {
  return impl_->query(origin, dir, false);
}

std::optional<SurfaceHit> HeadSurface::lastHit(const Vec3& origin, const Vec3& dir) const {
  return impl_->query(origin, dir, true);
}

std::optional<SurfaceHit> HeadSurface::scalpPoint(const Vec3& direction) const {
  return impl_->query(impl_->mesh.center, direction, true);
}

NearestSurfacePoint HeadSurface::nearest(const Vec3& p) const {
  return impl_->nearest(p);
}

const Vec3& HeadSurface::center() const {
  return impl_->mesh.center;
}

const HeadMesh& HeadSurface::mesh() const {
  return impl_->mesh;
}

} // namespace tuft
