#pragma once
// EquirectImage: radiance over the sphere of directions as a latitude-longitude map, linear RGB
// float, row 0 at the zenith. docs/shading.md "Environment" fixes the directions: the column
// u = (x + 0.5) / width is the azimuth phi = 2 pi (u - 1/2), measured from -Z towards +X about
// +Y, and the row v = (y + 0.5) / height the polar angle theta = pi v from +Y, so
//   d(u, v) = (sin theta sin phi, cos theta, -sin theta cos phi)
// and the image's centre is seen looking along -Z, glTF's forward.
#include <vector>

#include <glm/glm.hpp>

namespace lucent {

struct EquirectImage {
  int width = 0, height = 0;
  std::vector<glm::vec3> texels;  // row-major, width x height

  glm::vec3& at(int x, int y) { return texels[size_t(y) * width + x]; }
  const glm::vec3& at(int x, int y) const { return texels[size_t(y) * width + x]; }
};

EquirectImage makeEquirect(int width, int height);

glm::dvec3 equirectDirection(glm::dvec2 uv);
glm::dvec2 equirectCoordinates(const glm::dvec3& direction);  // u in [0, 1), v in [0, 1]
glm::dvec3 texelDirection(const EquirectImage& image, int x, int y);

// Bilinear, wrapping in u and clamping in v, texel centres at (x + 0.5) / width.
glm::vec3 sampleBilinear(const EquirectImage& image, glm::dvec2 uv);

// Half the size (at least 1 a side), each texel the mean of the 2x2 above it.
EquirectImage halved(const EquirectImage& image);

}  // namespace lucent
