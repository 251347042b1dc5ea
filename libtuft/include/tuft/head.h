#pragma once
//! \file head.h
//! The head model that tufts grow on: a triangle mesh in the modelling frame (Z up, face
//! towards -Y: docs/method.md, "Frame and units") with its reference point H, and the queries
//! the generator needs (rays from H to the scalp). Reading head files is the VTK bridge's job
//! (tuft/vtk/head_io.h); this file is VTK-free.

#include "tuft/types.h"

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tuft {

//! A triangle mesh with its reference point.
struct HeadMesh {
  std::string name;           //!< where it came from (builtin name or file)
  std::vector<Vec3> vertices; //!< positions
  std::vector<std::array<std::uint32_t, 3>> triangles; //!< vertex indices
  Vec3 center{0.0};                                    //!< H, the head reference point
};

//! Throws InvalidInput (naming `source`) when the mesh has no triangles, a non-finite vertex,
//! or an index out of range. Degenerate triangles are allowed (and ignored by queries).
void validateHead(const HeadMesh& head, const std::string& source);

//! Bounds of the vertices.
Bounds headBounds(const HeadMesh& head);

//! A signed axis, as used for import orientation: "+x", "-x", "+y", "-y", "+z", "-z".
enum class Axis { PosX, NegX, PosY, NegY, PosZ, NegZ };

//! Parses "+x".."-z" (also "x", "y", "z" as positive); throws InvalidInput naming `what`.
Axis parseAxis(const std::string& text, const std::string& what);
//! The text form of an axis, e.g. "-y".
std::string axisName(Axis axis);

//! Rotates a mesh given with `up` and `front` (the direction the face looks) into the
//! modelling frame (up = +Z, front = -Y). Throws InvalidInput when the axes are parallel.
void orientHead(HeadMesh& head, Axis up, Axis front);

//! Centre of the sphere that best fits (least squares) the vertices of the upper half of the
//! mesh (above the middle of its Z extent): the default H of an imported head.
Vec3 fitCraniumCenter(const HeadMesh& head);

//! A ray hit on the head surface.
struct SurfaceHit {
  Vec3 point{0.0}; //!< where the ray meets the surface
  Vec3 normal{
      0.0}; //!< unit normal of the triangle hit (facing the ray's origin side is not implied)
  double distance = 0;        //!< ray parameter (the direction is unit)
  std::uint32_t triangle = 0; //!< index of the triangle hit
};

//! The point of the head surface nearest to a point, and the side of the surface it lies on.
struct NearestSurfacePoint {
  Vec3 point{0.0}; //!< the nearest point of the surface
  //! Unit outward normal there: the angle-weighted pseudo-normal of the face, edge or corner
  //! the point lies on (Baerentzen and Aanaes 2005), whose side is right on edges and corners
  //! too.
  Vec3 normal{0.0};
  double signedDistance = 0;  //!< distance to `point`: negative inside the head, positive outside
  std::uint32_t triangle = 0; //!< index of the triangle it lies on
};

//! Ray queries on a head, accelerated by a bounding volume hierarchy built once. The queries
//! keep no state, so one HeadSurface may be queried from several threads at once.
class HeadSurface {
public:
  explicit HeadSurface(const HeadMesh& head);
  ~HeadSurface();
  HeadSurface(HeadSurface&&) noexcept;
  HeadSurface& operator=(HeadSurface&&) noexcept;

  //! The first hit along origin + t dir, t > 0 (dir need not be unit).
  std::optional<SurfaceHit> firstHit(const Vec3& origin, const Vec3& dir) const;
  //! The farthest hit along origin + t dir, t > 0: from H, the outermost layer of the scalp.
  std::optional<SurfaceHit> lastHit(const Vec3& origin, const Vec3& dir) const;
  //! The point where the ray from H through `direction` leaves the head (lastHit from H).
  std::optional<SurfaceHit> scalpPoint(const Vec3& direction) const;
  //! The surface point nearest to `p` (of the triangles of non-zero area) and the signed
  //! distance: the sign is exact for a closed, outward-oriented mesh such as the bundled heads;
  //! on an open mesh it is the side of the nearest face. Throws InvalidInput for a point that
  //! is not finite.
  NearestSurfacePoint nearest(const Vec3& p) const;

  const Vec3& center() const;
  const HeadMesh& mesh() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace tuft
