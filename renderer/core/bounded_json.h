#pragma once
// JSON parsed with its nesting bounded while it is read. nlohmann's parser is iterative, but
// what consumes the tree recurses (tinygltf's Value conversion, valijson), so 20,000 nested
// '[' in a glTF's extras must be refused before a tree exists, not after.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace lucent {

// Throws InputError at `where`: nesting deeper than `maxDepth` (TooLarge); malformed JSON, or
// a number out of double's range (1e999), at `where` and the JSON pointer of the value being
// read (`/lights/0/intensity`), with its line and column.
nlohmann::json parseBoundedJson(std::string_view text, int maxDepth, const std::string& where);

}  // namespace lucent
