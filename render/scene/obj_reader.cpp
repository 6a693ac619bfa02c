// Wavefront OBJ reader: `v` positions, `f` polygons in the `i`, `i/t`, `i//n` and `i/t/n` forms,
// negative (relative) indices; polygons fan-triangulated; other statements ignored.
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/file_util.h"
#include "render/scene/mesh_builder.h"
#include "render/scene/mesh_readers.h"

namespace campelo {
namespace {

bool ParseFloat(std::string_view token, float* value) {
  auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), *value);
  if (ec == std::errc() && ptr == token.data() + token.size()) return true;
  if (token == "nan" || token == "-nan" || token == "NaN") return *value = std::nanf(""), true;
  if (token == "inf" || token == "-inf")
    return *value = token[0] == '-' ? -INFINITY : INFINITY, true;
  return false;
}

std::vector<std::string_view> SplitWords(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) words.push_back(line.substr(i, j - i));
    i = j;
  }
  return words;
}

}  // namespace

Mesh ReadObj(const std::string& path) {
  const std::string data = ReadWholeFile(path);
  MeshBuilder builder(path);
  std::vector<uint32_t> polygon;
  size_t line_no = 0;
  for (size_t start = 0; start < data.size();) {
    size_t end = data.find('\n', start);
    if (end == std::string::npos) end = data.size();
    std::string_view line(data.data() + start, end - start);
    start = end + 1;
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    auto fail = [&](const std::string& why) {
      return FileError(path, "line " + std::to_string(line_no) + ": " + why);
    };
    const std::vector<std::string_view> words = SplitWords(line);
    if (words.empty()) continue;
    if (words[0] == "v") {
      if (words.size() < 4) throw fail("a vertex needs three coordinates");
      glm::vec3 p;
      for (int k = 0; k < 3; ++k) {
        if (!ParseFloat(words[1 + k], &p[k]))
          throw fail("'" + std::string(words[1 + k]) + "' is not a number");
      }
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        throw fail("vertex " + std::to_string(builder.VertexCount() + 1) +
                   " has a non-finite coordinate (NaN or inf)");
      }
      builder.AddVertex(p);
    } else if (words[0] == "f") {
      if (words.size() < 4) throw fail("a face needs at least three vertices");
      polygon.clear();
      for (size_t k = 1; k < words.size(); ++k) {
        std::string_view ref = words[k].substr(0, words[k].find('/'));
        long long index = 0;
        auto [ptr, ec] = std::from_chars(ref.data(), ref.data() + ref.size(), index);
        if (ec != std::errc() || ptr != ref.data() + ref.size() || index == 0) {
          throw fail("'" + std::string(words[k]) + "' is not a vertex reference");
        }
        const long long count = (long long)builder.VertexCount();
        const long long resolved = index > 0 ? index - 1 : count + index;
        if (resolved < 0 || resolved >= count) {
          throw fail("vertex index " + std::to_string(index) + " is out of range (" +
                     std::to_string(count) + " vertices defined so far)");
        }
        polygon.push_back(uint32_t(resolved));
      }
      builder.AddPolygon(polygon.data(), polygon.size());
    }
  }
  return builder.Finish();
}

}  // namespace campelo
