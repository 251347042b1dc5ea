//! \file make_head.cpp
//! tuft-make-head OUTDIR: makes the bundled mannequin head and writes OUTDIR/mannequin.ply
//! (binary PLY, triangles only) and OUTDIR/mannequin.json (its metadata, H included).
//!
//! The head is the zero set of a signed distance field: smooth-min blended primitives
//! (cranium, face, jaw, chin, brow, eyes, nose, lips, ears, neck) with carved eye sockets,
//! mouth line and ear bowls, cut flat under the neck. The field is sampled on a regular grid,
//! contoured (vtkFlyingEdges3D), relaxed (vtkWindowedSincPolyDataFilter), given one consistent
//! winding, and every vertex is then moved onto the exact zero set by Newton steps. The grid
//! step sets the triangle count (no decimation: decimating leaves long slivers on the neck,
//! which are bad for picking and ray queries). Every step is deterministic, so the committed
//! files can be checked against a fresh run (tests/heads).
//!
//! Frame: Z up, the face looks towards -Y, centimetres, H (the centre of the cranium) at the
//! origin.

#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/vtk/head_io.h"

#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataConnectivityFilter.h>
#include <vtkPolyDataNormals.h>
#include <vtkTriangleFilter.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

namespace {

using tuft::Vec3;

//! How the head is made.
struct MannequinOptions {
  double spacing = 0.34;        //!< grid step of the sampled field (cm): about 38k triangles
  int smoothingIterations = 30; //!< windowed-sinc iterations after contouring
  double passBand = 0.05;       //!< windowed-sinc pass band (smaller = smoother)
  int projectionSteps = 3;      //!< Newton steps putting each vertex on the zero set
};

// --- signed distance primitives (negative inside) --------------------------------------------
// The ellipsoid and blend formulas are the usual ones of implicit modelling (I. Quilez,
// "distance functions"); the ellipsoid is a bound, not an exact distance, which is all that
// contouring and blending need.

double ellipsoid(const Vec3& p, const Vec3& radii) {
  const double k0 = glm::length(p / radii);
  const double k1 = glm::length(p / (radii * radii));
  return k1 > 0 ? k0 * (k0 - 1.0) / k1 : -std::min(radii.x, std::min(radii.y, radii.z));
}

// A cone with rounded ends: sphere of radius ra at a, rb at b, and the tangent cone between.
double roundCone(const Vec3& p, const Vec3& a, const Vec3& b, double ra, double rb) {
  const Vec3 ba = b - a;
  const double l2 = glm::dot(ba, ba);
  const double rr = ra - rb;
  const double a2 = l2 - rr * rr;
  const double il2 = 1.0 / l2;
  const Vec3 pa = p - a;
  const double y = glm::dot(pa, ba);
  const double z = y - l2;
  const Vec3 w = pa * l2 - ba * y;
  const double x2 = glm::dot(w, w);
  const double y2 = y * y * l2;
  const double z2 = z * z * l2;
  const double k = (rr > 0 ? 1.0 : rr < 0 ? -1.0 : 0.0) * rr * rr * x2;
  if ((z > 0 ? 1.0 : z < 0 ? -1.0 : 0.0) * a2 * z2 > k) return std::sqrt(x2 + z2) * il2 - rb;
  if ((y > 0 ? 1.0 : y < 0 ? -1.0 : 0.0) * a2 * y2 < k) return std::sqrt(x2 + y2) * il2 - ra;
  return (std::sqrt(x2 * a2 * il2) + y * rr) * il2 - ra;
}

// Polynomial smooth minimum: the union of a and b with a fillet of about k.
double smin(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}
// Smooth maximum: the intersection (or, with -b, the subtraction) with a fillet of about k.
double smax(double a, double b, double k) {
  return -smin(-a, -b, k);
}

// Rotation about X by `angle` (radians), for the tilt of the ears.
Vec3 rotateX(const Vec3& p, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {p.x, c * p.y - s * p.z, s * p.y + c * p.z};
}

//! The mannequin's signed distance at p (cm).
double mannequin(const Vec3& q) {
  // The head is left-right symmetric: model the +X side of paired parts only.
  const Vec3 m(std::abs(q.x), q.y, q.z);

  // Cranium: H, the origin, is its centre.
  double d = ellipsoid(q - Vec3(0, 0.3, 0), Vec3(7.6, 9.3, 9.2));
  // Face mass below the forehead, narrower than the cranium.
  d = smin(d, ellipsoid(q - Vec3(0, -3.2, -5.6), Vec3(6.1, 6.1, 7.0)), 3.0);
  // Jaw line from below the ear to the chin, and the chin.
  d = smin(d, roundCone(m, Vec3(4.8, -0.3, -6.6), Vec3(1.8, -5.8, -10.8), 1.5, 1.1), 2.5);
  d = smin(d, ellipsoid(q - Vec3(0, -7.0, -11.4), Vec3(2.5, 2.0, 1.8)), 1.5);
  // Brow, then the eye sockets carved under it, with the eyeballs in them.
  d = smin(d, ellipsoid(q - Vec3(0, -8.2, -1.0), Vec3(4.6, 1.2, 1.1)), 2.4);
  d = smax(d, -ellipsoid(m - Vec3(3.0, -9.7, -2.8), Vec3(1.8, 1.3, 1.2)), 2.0);
  d = smin(d, ellipsoid(m - Vec3(3.0, -8.0, -2.8), Vec3(1.4, 1.0, 1.0)), 0.8);
  // Nose: bridge to tip, and the wings around the nostrils.
  d = smin(d, roundCone(q, Vec3(0, -9.0, -1.9), Vec3(0, -11.0, -5.4), 0.7, 1.0), 0.8);
  d = smin(d, ellipsoid(q - Vec3(0, -9.9, -5.7), Vec3(1.7, 0.9, 0.8)), 0.9);
  // Lips: one soft pad with the line of the mouth carved across it.
  d = smin(d, ellipsoid(q - Vec3(0, -8.3, -8.5), Vec3(2.1, 1.1, 1.3)), 1.2);
  d = smax(d, -ellipsoid(q - Vec3(0, -9.75, -8.45), Vec3(1.7, 0.6, 0.2)), 0.3);
  // Ears: flat ovals tilted back, with a bowl carved on their outer side.
  const Vec3 ear = rotateX(m - Vec3(7.4, 1.0, -3.4), -0.25);
  d = smin(d, ellipsoid(ear, Vec3(1.0, 2.1, 3.1)), 0.8);
  d = smax(d, -ellipsoid(ear - Vec3(0.9, -0.1, -0.2), Vec3(0.55, 1.3, 2.1)), 0.4);
  // Neck (an elliptic cylinder, scaled to about a distance, closed inside the cranium), cut
  // flat at z = -22 with a rounded rim.
  double neck = glm::length(Vec3(q.x / 5.0, (q.y - 1.6) / 5.4, 0.0)) * 5.0 - 5.0;
  neck = smax(neck, q.z - 1.0, 1.0);
  d = smin(d, neck, 2.5);
  d = smax(d, -22.0 - q.z, 0.6);
  return d;
}

// Central-difference gradient of the field.
Vec3 gradient(const Vec3& p) {
  const double e = 1e-4;
  return Vec3(mannequin(p + Vec3(e, 0, 0)) - mannequin(p - Vec3(e, 0, 0)),
              mannequin(p + Vec3(0, e, 0)) - mannequin(p - Vec3(0, e, 0)),
              mannequin(p + Vec3(0, 0, e)) - mannequin(p - Vec3(0, 0, e))) /
         (2 * e);
}

// --- mesh making -----------------------------------------------------------------------------

vtkSmartPointer<vtkPolyData> makeMannequin(const MannequinOptions& options) {
  // The grid must enclose the head with a margin so that the contour closes; it is symmetric
  // about x = 0 so that the mesh is as left-right symmetric as the field.
  const double h = options.spacing;
  const double halfWidth = std::ceil(10.5 / h) * h;
  const Vec3 lo(-halfWidth, -13.5, -23.5);
  const Vec3 hi(halfWidth, 11.5, 11.0);
  const int nx = static_cast<int>(std::lround((hi.x - lo.x) / h)) + 1;
  const int ny = static_cast<int>(std::ceil((hi.y - lo.y) / h)) + 1;
  const int nz = static_cast<int>(std::ceil((hi.z - lo.z) / h)) + 1;
  vtkNew<vtkImageData> grid;
  grid->SetDimensions(nx, ny, nz);
  grid->SetOrigin(lo.x, lo.y, lo.z);
  grid->SetSpacing(h, h, h);
  vtkNew<vtkFloatArray> field;
  field->SetName("distance");
  field->SetNumberOfTuples(static_cast<vtkIdType>(nx) * ny * nz);
  vtkIdType index = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        field->SetValue(index++, static_cast<float>(mannequin(lo + h * Vec3(i, j, k))));
  grid->GetPointData()->SetScalars(field);

  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(grid);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();

  // Only the head itself: no stray bits from the field's far corners.
  vtkNew<vtkPolyDataConnectivityFilter> largest;
  largest->SetInputConnection(contour->GetOutputPort());
  largest->SetExtractionModeToLargestRegion();

  vtkNew<vtkWindowedSincPolyDataFilter> smooth;
  smooth->SetInputConnection(largest->GetOutputPort());
  smooth->SetNumberOfIterations(options.smoothingIterations);
  smooth->SetPassBand(options.passBand);
  smooth->NormalizeCoordinatesOn();
  smooth->FeatureEdgeSmoothingOff();
  smooth->BoundarySmoothingOff();

  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(smooth->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);

  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clean->GetOutputPort());
  triangles->PassVertsOff();
  triangles->PassLinesOff();

  // One consistent winding over the whole surface; which of the two it is gets settled by the
  // signed volume in toHead.
  vtkNew<vtkPolyDataNormals> orient;
  orient->SetInputConnection(triangles->GetOutputPort());
  orient->ConsistencyOn();
  orient->SplittingOff();
  orient->ComputeCellNormalsOff();
  orient->ComputePointNormalsOff();
  orient->Update();

  // Contouring interpolates the field linearly along grid edges, which leaves faint terraces;
  // Newton steps along the gradient put every vertex on the smooth zero set itself.
  vtkNew<vtkPoints> points;
  points->DeepCopy(orient->GetOutput()->GetPoints());
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
    double x[3];
    points->GetPoint(i, x);
    Vec3 p(x[0], x[1], x[2]);
    for (int step = 0; step < options.projectionSteps; ++step) {
      const double f = mannequin(p);
      const Vec3 g = gradient(p);
      const double g2 = glm::dot(g, g);
      if (!(g2 > 1e-12)) break;
      p -= (f / g2) * g;
    }
    points->SetPoint(i, p.x, p.y, p.z);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(orient->GetOutput()->GetPolys());
  return out;
}

// Six times the enclosed volume: positive when the triangles face outward.
double signedVolume6(const tuft::HeadMesh& head) {
  double volume6 = 0;
  for (const auto& t : head.triangles)
    volume6 += glm::dot(head.vertices[t[0]], glm::cross(head.vertices[t[1]], head.vertices[t[2]]));
  return volume6;
}

tuft::HeadMesh toHead(vtkPolyData* data) {
  tuft::HeadMesh head;
  head.name = "mannequin";
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
    double p[3];
    data->GetPoint(i, p);
    head.vertices.push_back(Vec3(p[0], p[1], p[2]));
  }
  vtkNew<vtkIdList> cell;
  vtkCellArray* polys = data->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(cell);)
    head.triangles.push_back({static_cast<std::uint32_t>(cell->GetId(0)),
                              static_cast<std::uint32_t>(cell->GetId(1)),
                              static_cast<std::uint32_t>(cell->GetId(2))});
  if (signedVolume6(head) < 0)
    for (auto& t : head.triangles) std::swap(t[1], t[2]);
  return head;
}

// Refuses a head with a triangle folded over: one whose normal points against the field's
// gradient (outward) at its centroid.
void checkNoFolds(const tuft::HeadMesh& head) {
  for (std::size_t i = 0; i < head.triangles.size(); ++i) {
    const auto& t = head.triangles[i];
    const Vec3 a = head.vertices[t[0]], b = head.vertices[t[1]], c = head.vertices[t[2]];
    if (!(glm::dot(glm::cross(b - a, c - a), gradient((a + b + c) / 3.0)) > 0))
      throw tuft::Error("mannequin: triangle " + std::to_string(i) + " is folded over");
  }
}

// Refuses a head that is not closed, 2-manifold at its edges and outward-oriented: each
// directed edge must appear once and its reverse once, and the signed volume be positive.
void checkClosedOutward(const tuft::HeadMesh& head) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : head.triangles)
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1)
      throw tuft::Error("mannequin: edge " + std::to_string(edge.first) + "-" +
                        std::to_string(edge.second) + " is open or not 2-manifold");
  }
  if (!(signedVolume6(head) > 0)) throw tuft::Error("mannequin: the triangles face inward");
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", std::abs(v) < 5e-7 ? 0.0 : v);
  return text;
}

void writeJson(const std::string& path, const tuft::HeadMesh& head) {
  const tuft::Bounds b = tuft::headBounds(head);
  std::ofstream out(path);
  out << "{\n"
      << "  \"name\": \"mannequin\",\n"
      << "  \"center\": [" << number(head.center.x) << ", " << number(head.center.y) << ", "
      << number(head.center.z) << "],\n"
      << "  \"up\": \"+z\",\n"
      << "  \"front\": \"-y\",\n"
      << "  \"units\": \"cm\",\n"
      << "  \"triangles\": " << head.triangles.size() << ",\n"
      << "  \"vertices\": " << head.vertices.size() << ",\n"
      << "  \"bounds\": [[" << number(b.min.x) << ", " << number(b.min.y) << ", " << number(b.min.z)
      << "], [" << number(b.max.x) << ", " << number(b.max.y) << ", " << number(b.max.z) << "]],\n"
      << "  \"description\": \"A smooth, stylised mannequin head with neck, ears, nose and chin, "
         "made by tuft-make-head. Z up, the face looks towards -Y, centimetres; center is H, the "
         "centre of the cranium.\"\n"
      << "}\n";
  if (!out) throw tuft::IoError(path + ": cannot be written");
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: tuft-make-head OUTDIR\n"
                 "Writes OUTDIR/mannequin.ply and OUTDIR/mannequin.json.\n";
    return 2;
  }
  try {
    const std::filesystem::path dir(argv[1]);
    std::filesystem::create_directories(dir);
    const MannequinOptions options;
    vtkSmartPointer<vtkPolyData> data = makeMannequin(options);
    tuft::HeadMesh head = toHead(data);
    head.center = Vec3(0.0);
    tuft::validateHead(head, "mannequin");
    checkClosedOutward(head);
    checkNoFolds(head);

    const std::string plyPath = (dir / "mannequin.ply").string();
    vtkNew<vtkPLYWriter> writer;
    writer->SetInputData(tuft::vtk::headToPolyData(head));
    writer->SetFileName(plyPath.c_str());
    writer->SetFileTypeToBinary();
    if (!writer->Write()) throw tuft::IoError(plyPath + ": cannot be written");

    // Describe what was written (float coordinates), read back as every user will read it.
    tuft::HeadMesh written = tuft::vtk::readHeadFile(plyPath);
    written.center = head.center;
    writeJson((dir / "mannequin.json").string(), written);
    const tuft::Bounds b = tuft::headBounds(written);
    std::cout << plyPath << ": " << written.triangles.size() << " triangles, "
              << written.vertices.size() << " vertices, bounds [" << b.min.x << ", " << b.min.y
              << ", " << b.min.z << "] .. [" << b.max.x << ", " << b.max.y << ", " << b.max.z
              << "]\n";
  } catch (const tuft::Error& e) {
    std::cerr << "tuft-make-head: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
