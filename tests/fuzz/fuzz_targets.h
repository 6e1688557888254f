#pragma once
// The fuzz targets: each feeds arbitrary bytes to one parser of untrusted input. An
// InputError (the input's fault, reported to the user) is the expected outcome; anything else
// escaping, and every sanitizer report, is a finding. libFuzzer runs them (fuzz_main.cpp,
// scripts/fuzz.sh); the normal tests replay every file under tests/fuzz/regressions/ through
// the same functions (replay_test.cpp).
#include <cstddef>
#include <cstdint>

namespace lucent::fuzz {

// A .glb or .gltf; any file it names reads as the input itself.
void gltfLoader(const uint8_t* data, size_t size);
// A scene JSON, parsed and validated against the schema.
void sceneParser(const uint8_t* data, size_t size);
// Raw bytes of an HTTP request, through cpp-httplib's request and multipart parsing and the
// service's request mapping.
void requestParser(const uint8_t* data, size_t size);
// An environment map (.hdr or .exr), through the OpenImageIO module.
void environmentDecoder(const uint8_t* data, size_t size);
// A bake cache entry as a shared cache may hold it: decoded, then checked against a mesh.
void bakeEntryParser(const uint8_t* data, size_t size);
// A line of a sweep manifest, and the scene it holds.
void manifestParser(const uint8_t* data, size_t size);
// A PNG or JPEG texture, decoded to RGBA8 (libspng, libjpeg-turbo).
void textureDecoder(const uint8_t* data, size_t size);

}  // namespace lucent::fuzz
