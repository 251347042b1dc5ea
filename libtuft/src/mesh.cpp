#include "tuft/mesh.h"

namespace tuft {

std::size_t HairMesh::byteSize() const {
  return positions.size() * sizeof(glm::vec3) + normals.size() * sizeof(glm::vec3) +
         texCoords.size() * sizeof(glm::vec2) + radius.size() * sizeof(float) +
         arcFraction.size() * sizeof(float) + vertexTuft.size() * sizeof(std::int32_t) +
         triangles.size() * sizeof(std::uint32_t) + triangleTuft.size() * sizeof(std::int32_t);
}

Bounds HairMesh::bounds() const {
  Bounds b;
  for (const glm::vec3& p : positions) b.extend(Vec3(p));
  return b;
}

void HairMesh::clear() {
  positions.clear();
  normals.clear();
  texCoords.clear();
  radius.clear();
  arcFraction.clear();
  vertexTuft.clear();
  triangles.clear();
  triangleTuft.clear();
  tufts.clear();
}

} // namespace tuft
