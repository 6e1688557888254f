#pragma once
// The material preview page `lucent serve` answers at GET / (server/service/preview/index.html,
// compiled in), and the sample models it offers at GET /samples/NAME, from tests/assets.
#include <cstdint>
#include <string>
#include <string_view>

namespace lucent {

const std::string& previewPage();

// The bytes of a bundled sample model (bunny.glb, LeePerrySmith.glb); empty if there is none.
std::string_view previewSample(const std::string& name);

}  // namespace lucent
