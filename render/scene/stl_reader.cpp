// STL reader, ascii and binary. STL stores each triangle's corners separately; corners at the
// same position are welded so that edge adjacency (silhouettes, borders) is meaningful.
#include <charconv>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <unordered_map>

#include "core/error.h"
#include "core/file_util.h"
#include "core/mapped_file.h"
#include "render/scene/mesh_builder.h"
#include "render/scene/mesh_readers.h"

namespace campelo {
namespace {

class Welder {
 public:
  explicit Welder(MeshBuilder* builder) : builder_(builder) {}
  uint32_t Index(glm::vec3 p) {
    // Keyed by the bits, with -0 made +0 first: the two are the same corner.
    for (int k = 0; k < 3; ++k)
      if (p[k] == 0.0f) p[k] = 0.0f;
    std::string key(reinterpret_cast<const char*>(&p), sizeof(p));
    auto [it, inserted] = index_.try_emplace(key, uint32_t(builder_->VertexCount()));
    if (inserted) builder_->AddVertex(p);
    return it->second;
  }

 private:
  MeshBuilder* builder_;
  std::unordered_map<std::string, uint32_t> index_;
};

void CheckFinite(const std::string& path, const glm::vec3& p, const std::string& where) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
    throw FileError(path, where + ": non-finite coordinate (NaN or inf)");
  }
}

}  // namespace

Mesh ReadStl(const std::string& path) {
  const MappedFile file(path);
  const std::string_view data = file.bytes();
  MeshBuilder builder(path);
  Welder welder(&builder);
  uint32_t declared = 0;
  if (data.size() >= 84) std::memcpy(&declared, data.data() + 80, 4);
  const bool binary = data.size() >= 84 && data.size() == 84 + size_t(declared) * 50;
  const bool looks_ascii =
      data.substr(0, 5) == "solid" && data.find("facet") != std::string_view::npos;
  if (binary) {
    for (uint32_t f = 0; f < declared; ++f) {
      const char* record = data.data() + 84 + size_t(f) * 50;
      uint32_t corner[3];
      for (int k = 0; k < 3; ++k) {
        glm::vec3 p;
        std::memcpy(&p, record + 12 + 12 * k, 12);
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
          CheckFinite(path, p,
                      "triangle " + std::to_string(f) + " (byte " +
                          std::to_string(84 + size_t(f) * 50) + ")");
        corner[k] = welder.Index(p);
      }
      builder.AddTriangle(corner[0], corner[1], corner[2]);
    }
    return builder.Finish();
  }
  if (!looks_ascii) {
    if (data.size() >= 84) {
      throw FileError(path, "binary STL header declares " + std::to_string(declared) +
                                " triangles (" + std::to_string(84 + size_t(declared) * 50) +
                                " bytes) but the file has " + std::to_string(data.size()) +
                                " bytes");
    }
    throw FileError(path, "not an STL file (too short for binary, no 'solid ... facet' for ascii)");
  }
  std::istringstream in{std::string(data)};
  std::string line;
  size_t line_no = 0;
  uint32_t corner[3];
  int corners = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "vertex") {
      std::string token[3];
      words >> token[0] >> token[1] >> token[2];
      glm::vec3 p;
      for (int k = 0; k < 3; ++k) {
        // Decimal only and locale-free: std::stof would read "0x10" as 16.
        const std::string& t = token[k];
        const size_t start = !t.empty() && t[0] == '+' ? 1 : 0;
        const auto [end, ec] = std::from_chars(t.data() + start, t.data() + t.size(), p[k]);
        if (ec == std::errc::result_out_of_range && end == t.data() + t.size())
          throw FileError(path, "line " + std::to_string(line_no) + ": '" + t +
                                    "' is beyond a float's range (±3.4e38)");
        if (t.empty() || ec != std::errc() || end != t.data() + t.size())
          throw FileError(path,
                          "line " + std::to_string(line_no) + ": '" + t + "' is not a number");
      }
      CheckFinite(path, p, "line " + std::to_string(line_no));
      if (corners == 3)
        throw FileError(path,
                        "line " + std::to_string(line_no) + ": a facet has more than 3 vertices");
      corner[corners++] = welder.Index(p);
    } else if (keyword == "endloop") {
      if (corners != 3)
        throw FileError(path, "line " + std::to_string(line_no) + ": a facet needs 3 vertices");
      builder.AddTriangle(corner[0], corner[1], corner[2]);
      corners = 0;
    }
  }
  if (corners != 0) throw FileError(path, "the file ends inside a facet (truncated)");
  return builder.Finish();
}

}  // namespace campelo
