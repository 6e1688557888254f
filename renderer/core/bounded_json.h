#pragma once
// JSON parsed with its nesting bounded while it is read. nlohmann's parser is iterative, but
// what consumes the tree recurses (tinygltf's Value conversion, valijson), so 20,000 nested
// '[' in a glTF's extras must be refused before a tree exists, not after.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace lucent {

// Throws InputError at `where`: malformed JSON (with nlohmann's byte position), a number out
// of double's range, or nesting deeper than `maxDepth` (TooLarge).
nlohmann::json parseBoundedJson(std::string_view text, int maxDepth, const std::string& where);

}  // namespace lucent
