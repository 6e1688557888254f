#include "environment/equirect_image.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lucent {
namespace {}

EquirectImage makeEquirect(int width, int height) {
  EquirectImage image{width, height, {}};
  image.texels.assign(size_t(width) * height, glm::vec3(0));
  return image;
}

glm::dvec3 equirectDirection(glm::dvec2 uv) {
  const double phi = 2 * std::numbers::pi * (uv.x - 0.5), theta = std::numbers::pi * uv.y;
  return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

glm::dvec2 equirectCoordinates(const glm::dvec3& d) {
  const double u = std::atan2(d.x, -d.z) / (2 * std::numbers::pi) + 0.5;
  const double v = std::acos(std::clamp(d.y / std::max(glm::length(d), 1e-300), -1.0, 1.0)) / std::numbers::pi;
  return {u >= 1.0 ? 0.0 : u, v};
}

glm::dvec3 texelDirection(const EquirectImage& image, int x, int y) {
  return equirectDirection({(x + 0.5) / image.width, (y + 0.5) / image.height});
}

glm::vec3 sampleBilinear(const EquirectImage& image, glm::dvec2 uv) {
  const double x = uv.x * image.width - 0.5, y = std::clamp(uv.y * image.height - 0.5, 0.0, image.height - 1.0);
  const double x0 = std::floor(x), y0 = std::floor(y);
  const float fx = float(x - x0), fy = float(y - y0);
  const int xa = ((int(x0) % image.width) + image.width) % image.width, xb = (xa + 1) % image.width;
  const int ya = int(y0), yb = std::min(ya + 1, image.height - 1);
  const glm::vec3 top = glm::mix(image.at(xa, ya), image.at(xb, ya), fx);
  const glm::vec3 bottom = glm::mix(image.at(xa, yb), image.at(xb, yb), fx);
  return glm::mix(top, bottom, fy);
}

EquirectImage halved(const EquirectImage& image) {
  EquirectImage out = makeEquirect(std::max(1, image.width / 2), std::max(1, image.height / 2));
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const int x0 = std::min(2 * x, image.width - 1), x1 = std::min(2 * x + 1, image.width - 1);
      const int y0 = std::min(2 * y, image.height - 1), y1 = std::min(2 * y + 1, image.height - 1);
      out.at(x, y) = 0.25f * (image.at(x0, y0) + image.at(x1, y0) + image.at(x0, y1) + image.at(x1, y1));
    }
  return out;
}

}  // namespace lucent
