#include "dilation.h"

namespace lucent::bake {

void dilate(std::vector<float>& map, std::vector<uint8_t>& filled, int resolution, int passes) {
  const int n = resolution;
  std::vector<float> next;
  std::vector<uint8_t> nextFilled;
  for (int pass = 0; pass < passes; ++pass) {
    next = map;
    nextFilled = filled;
    bool grew = false;
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const size_t i = static_cast<size_t>(y) * n + x;
        if (filled[i]) continue;
        double sum = 0;
        int count = 0;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const size_t j = static_cast<size_t>((y + dy + n) % n) * n + (x + dx + n) % n;
            if (filled[j]) {
              sum += map[j];
              ++count;
            }
          }
        }
        if (count) {
          next[i] = static_cast<float>(sum / count);
          nextFilled[i] = 1;
          grew = true;
        }
      }
    }
    map.swap(next);
    filled.swap(nextFilled);
    if (!grew) break;
  }
}

}  // namespace lucent::bake
