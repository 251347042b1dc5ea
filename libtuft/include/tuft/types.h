#pragma once
//! \file types.h
//! Plain value types shared by the whole of libtuft. Double precision for geometry,
//! single precision only in the output mesh (see mesh.h).

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cstdint>

namespace tuft {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;

//! An sRGB colour, 8 bits per channel.
struct Color {
  std::uint8_t r = 0x4a; //!< red
  std::uint8_t g = 0x3b; //!< green
  std::uint8_t b = 0x8c; //!< blue
  bool operator==(const Color& o) const { return r == o.r && g == o.g && b == o.b; }
  bool operator!=(const Color& o) const { return !(*this == o); }
};

//! Axis-aligned bounding box; empty when min > max.
struct Bounds {
  Vec3 min{1e300, 1e300, 1e300};
  Vec3 max{-1e300, -1e300, -1e300};
  bool empty() const { return min.x > max.x; }
  void extend(const Vec3& p) {
    for (int i = 0; i < 3; ++i) {
      if (p[i] < min[i]) min[i] = p[i];
      if (p[i] > max[i]) max[i] = p[i];
    }
  }
};

} // namespace tuft
