#pragma once
// The glTF properties lucent reads, each with the JSON type and range the glTF 2.0 schema (and
// the extension's schema) gives it, checked on the document before tinygltf reads it.
//
// Why before: tinygltf keeps many of these as `int` and converts what it finds without a word,
// so a `sparse.count` of 2^62 arrives as 0 and a mesh index of 2^32 + 1 as 1; and it replaces a
// value of the wrong type by the default, so `"emissiveStrength": "9"` drew as 1. Checked here,
// every integer the file states fits the width tinygltf keeps it at, and every value has the
// type the loader expects, or the file is refused naming the property.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "core/cancellation.h"

namespace lucent {

// InputError at "name: /pointer" for the first property outside its type or range, and for an
// image's bufferView past its buffer's declared byteLength (tinygltf takes the address of the
// view's first byte before lucent's image callback can check it). Cancelled when `cancel` fires.
void checkGltfProperties(const nlohmann::json& doc, const std::string& name, const Cancellation& cancel);

}  // namespace lucent
