#pragma once
//! \file inside.h
//! How much of a swept hairstyle lies inside the head (docs/method.md, "Hair inside the
//! head"). A tube that lies on the scalp has the lower half of its rings in the head, and the
//! root is buried on purpose (P_0, paper 3.1); what is wrong is a tube whose centre line is
//! inside. So a swept vertex counts as inside when it lies deeper in the head than its
//! tube's radius (its ring's centre is then inside the head, exactly so on a flat scalp for
//! the ring vertex facing the head), past the root: from the arc fraction `rootFraction` on,
//! or, given each tuft's (rootArcFractions), past the buried part of each.

#include "tuft/head.h"
#include "tuft/mesh.h"
#include "tuft/sweep.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tuft {

//! Which swept vertices the measure looks at.
struct InsideOptions {
  double rootFraction = 0.05; //!< vertices of a smaller arc fraction s are the planted root
  //! Per tuft of the mesh, in its order (or empty): the arc fraction up to which it is buried
  //! on purpose; its vertices count from the larger of this and rootFraction on.
  std::vector<double> tuftRootFractions;
  int threads = 0; //!< worker threads; 0 = all hardware threads
};

//! The part of one tuft that lies inside the head.
struct TuftInside {
  std::int32_t tuftId = 0;    //!< the tuft's id
  std::size_t inside = 0;     //!< its vertices inside (deeper than their radius, past the root)
  double worstDepth = 0;      //!< the largest depth beyond the radius, world units
  float worstArcFraction = 0; //!< the arc fraction s of the vertex of worstDepth
};

//! The part of a hairstyle that lies inside the head.
struct InsideReport {
  std::size_t vertices = 0;      //!< swept vertices in all
  std::size_t inside = 0;        //!< of them, inside the head (see the file comment)
  double worstDepth = 0;         //!< the largest depth beyond the radius, world units; 0: none
  std::vector<TuftInside> tufts; //!< the tufts with a vertex inside, in the mesh's order
  //! inside / vertices, 0 for an empty mesh.
  double fraction() const { return vertices ? double(inside) / double(vertices) : 0.0; }
};

//! The arc fraction s of S_1 on the stroke of each tuft (P_0 to S_n, buried towards
//! `headCenter` by `f`, paper 3.1): the part of the tuft before it lies in the head on purpose.
//! Throws like makeStroke.
std::vector<double> rootArcFractions(const std::vector<TuftGeometry>& tufts, const Vec3& headCenter,
                                     double f);

//! Measures `hair` against `head`: one signed distance per swept vertex (HeadSurface::nearest).
//! Throws InvalidInput when rootFraction is outside [0, 1], or when tuftRootFractions is given
//! with another count than the mesh's tufts.
InsideReport measureInside(const HairMesh& hair, const HeadSurface& head,
                           const InsideOptions& options = {});

//! A piece of a stroke that goes into the head.
struct StrokeEntry {
  std::size_t segment = 0; //!< the curve from points[segment] to points[segment + 1]
  double depth = 0;        //!< how deep its centre line goes, world units (> 0)
};

//! The pieces of the stroke through `points` (S_1..S_n, buried towards H by `f`, paper 3.1)
//! whose centre line goes into the head past the root, by the signed distance of
//! `samplesPerSegment` samples of each piece; what an editor marks as entering the head.
//! Depths up to `tolerance` are left out (the root lies on a tessellated surface). Throws
//! like makeStroke.
std::vector<StrokeEntry> strokeEntries(const std::vector<Vec3>& points, const HeadSurface& head,
                                       double f, double tolerance = 1e-6,
                                       int samplesPerSegment = 24);

} // namespace tuft
