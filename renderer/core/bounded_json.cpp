#include "core/bounded_json.h"

#include "core/error.h"

namespace lucent {
namespace {

// Whether the brackets of `text` nest deeper than `maxDepth`, outside strings. One pass, no
// tree: nlohmann's parse callback could say the same, but its DOM builder then rescans the
// enclosing array after every object it closes, which is quadratic in an array of objects.
bool nestsDeeperThan(std::string_view text, int maxDepth) {
  int depth = 0;
  bool inString = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > maxDepth) return true;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return false;
}

}  // namespace

nlohmann::json parseBoundedJson(std::string_view text, int maxDepth, const std::string& where) {
  if (nestsDeeperThan(text, maxDepth))
    throw InputError(where, "JSON nested deeper than " + std::to_string(maxDepth) + " levels", InputErrorKind::TooLarge);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(where, std::string("malformed JSON: ") + e.what());
  } catch (const nlohmann::json::out_of_range& e) {  // a number beyond double's range, such as 1e999
    throw InputError(where, std::string("number out of range (not finite): ") + e.what());
  }
}

}  // namespace lucent
