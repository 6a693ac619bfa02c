#include "app/cli_parse.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

#include "render/error.h"

namespace campelo::cli {

glm::vec3 ParseVec3(const std::string& flag, const std::string& text) {
  std::vector<float> values;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    float v = 0.0f;
    auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (ec != std::errc() || ptr != part.data() + part.size() || !std::isfinite(v)) {
      throw InputError(flag + ": '" + text + "' is not x,y,z (three numbers)");
    }
    values.push_back(v);
  }
  if (values.size() != 3) throw InputError(flag + ": '" + text + "' is not x,y,z (three numbers)");
  return {values[0], values[1], values[2]};
}

std::optional<glm::vec3> ParseOptionalVec3(const std::string& flag, const std::string& text) {
  if (text.empty()) return std::nullopt;
  return ParseVec3(flag, text);
}

void ParseSize(const std::string& flag, const std::string& text, int* width, int* height) {
  const size_t x = text.find('x');
  auto parse = [&](const std::string& s, int* out) {
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
    return ec == std::errc() && ptr == s.data() + s.size() && *out > 0;
  };
  if (x == std::string::npos || !parse(text.substr(0, x), width) ||
      !parse(text.substr(x + 1), height)) {
    throw InputError(flag + ": '" + text + "' is not WIDTHxHEIGHT (e.g. 1024x1024)");
  }
}

}  // namespace campelo::cli
