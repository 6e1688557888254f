#include "core/bounded_json.h"

#include <algorithm>
#include <vector>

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

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 2,
// column 1: " prefix: the id means nothing to a user, and the line and column are said already.
std::string plainMessage(const std::string& what) {
  const size_t colon = what.find(": ", what.find(']'));
  return colon == std::string::npos || what.front() != '[' ? what : what.substr(colon + 2);
}

// Where a parse failed: the JSON pointer of the value being read and its line and column. A
// SAX pass that tracks the path; run only after nlohmann's DOM parse has failed, so a valid
// document pays nothing for it.
class ErrorLocator : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::string pointer() const {
    std::string p;
    for (const Level& l : path_) p += "/" + (l.object ? escaped(l.key) : std::to_string(l.index));
    return p;
  }
  size_t offset = 0;  // of the first byte of the token the parser failed on
  std::string what;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(true); }
  bool key(string_t& k) override {
    path_.back().key = k;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(false); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& e) override {
    // nlohmann gives the bytes read up to the failing byte, included. A number it could read but
    // not represent (406, 1e999) has been read whole: the spot is its first byte.
    const size_t back = e.id == 406 ? token.size() : 1;
    offset = position > back ? position - back : 0;
    what = plainMessage(e.what());
    return false;
  }

 private:
  struct Level {
    bool object;
    std::string key;
    size_t index = 0;
  };
  static std::string escaped(const std::string& key) {  // RFC 6901
    std::string out;
    for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
    return out;
  }
  // A value done: the next in an array has the next index.
  bool value() {
    if (!path_.empty() && !path_.back().object) ++path_.back().index;
    return true;
  }
  bool open(bool object) {
    path_.push_back({object, "", 0});
    return true;
  }
  bool close() {
    path_.pop_back();
    return value();
  }
  std::vector<Level> path_;
};

// The line and column of byte `offset` of `text`, both 1-based.
std::pair<size_t, size_t> lineAndColumn(std::string_view text, size_t offset) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < std::min(offset, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

// The InputError of a document nlohmann's parser refused: at `where`, then the pointer of the
// value it was reading, and the line and column.
InputError locatedError(std::string_view text, const std::string& where, const std::string& reason) {
  ErrorLocator locator;
  nlohmann::json::sax_parse(text, &locator);
  const auto [line, column] = lineAndColumn(text, locator.offset);
  const std::string pointer = locator.pointer().empty() ? "/" : locator.pointer();
  return InputError(where.empty() ? pointer : where + ": " + pointer,
                    "line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + reason + ": " + locator.what);
}

}  // namespace

nlohmann::json parseBoundedJson(std::string_view text, int maxDepth, const std::string& where) {
  if (nestsDeeperThan(text, maxDepth))
    throw InputError(where, "JSON nested deeper than " + std::to_string(maxDepth) + " levels", InputErrorKind::TooLarge);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error&) {
    throw locatedError(text, where, "malformed JSON");
  } catch (const nlohmann::json::out_of_range&) {  // a number beyond double's range, such as 1e999
    throw locatedError(text, where, "number out of range (not finite)");
  }
}

}  // namespace lucent
