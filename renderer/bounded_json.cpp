#include "bounded_json.h"

#include "error.h"

namespace lucent {

nlohmann::json parseBoundedJson(std::string_view text, int maxDepth, const std::string& where) {
  try {
    return nlohmann::json::parse(text, [&](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
      if (depth > maxDepth)
        throw InputError(where, "JSON nested deeper than " + std::to_string(maxDepth) + " levels", InputErrorKind::TooLarge);
      return true;
    });
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(where, std::string("malformed JSON: ") + e.what());
  } catch (const nlohmann::json::out_of_range& e) {  // a number beyond double's range, such as 1e999
    throw InputError(where, std::string("number out of range (not finite): ") + e.what());
  }
}

}  // namespace lucent
