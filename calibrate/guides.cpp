#include "calibrate/guides.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "render/csv.h"
#include "render/error.h"
#include "render/file_util.h"

namespace campelo {
namespace {

using nlohmann::json;

glm::dvec2 Point(const json& j, const std::string& path, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
    throw FileError(path, where + " must be [x, y]");
  }
  return {j[0].get<double>(), j[1].get<double>()};
}

void CheckKeys(const json& object, const std::vector<std::string>& allowed, const std::string& path,
               const std::string& where) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end()) {
      throw FileError(path, "unknown key '" + it.key() + "' in " + where);
    }
  }
}

GuideSet ReadJson(const std::string& path) {
  json root = json::parse(ReadWholeFile(path), nullptr, false);
  if (root.is_discarded() || !root.is_object()) throw FileError(path, "not a JSON object");
  CheckKeys(root, {"image", "guides", "sizes"}, path, "the top level");
  GuideSet set;
  set.source = path;
  if (root.contains("image")) {
    const json& image = root["image"];
    if (!image.is_object() || !image.contains("width") || !image.contains("height")) {
      throw FileError(path, "'image' must be {\"width\": W, \"height\": H}");
    }
    set.image_width = image["width"].get<int>();
    set.image_height = image["height"].get<int>();
  }
  if (!root.contains("guides") || !root["guides"].is_array())
    throw FileError(path, "needs a 'guides' array");
  for (size_t i = 0; i < root["guides"].size(); ++i) {
    const json& g = root["guides"][i];
    const std::string where = "guides[" + std::to_string(i) + "]";
    if (!g.is_object() || !g.contains("shadow") || !g.contains("object")) {
      throw FileError(path, where + " needs \"shadow\" and \"object\" points");
    }
    CheckKeys(g, {"shadow", "object"}, path, where);
    set.guides.push_back(
        {Point(g["shadow"], path, where + ".shadow"), Point(g["object"], path, where + ".object")});
  }
  if (root.contains("sizes")) {
    for (size_t i = 0; i < root["sizes"].size(); ++i) {
      const json& s = root["sizes"][i];
      const std::string where = "sizes[" + std::to_string(i) + "]";
      if (!s.is_object() || !s.contains("object") || !s.contains("shadow") ||
          s["object"].size() != 2 || s["shadow"].size() != 2) {
        throw FileError(
            path, where + " needs \"object\": [[x0,y0],[x1,y1]] and \"shadow\": [[x0,y0],[x1,y1]]");
      }
      CheckKeys(s, {"object", "shadow"}, path, where);
      set.sizes.push_back({Point(s["object"][0], path, where), Point(s["object"][1], path, where),
                           Point(s["shadow"][0], path, where), Point(s["shadow"][1], path, where)});
    }
  }
  return set;
}

GuideSet ReadCsvGuides(const std::string& path) {
  const CsvTable t = ReadCsv(path);
  const int sx = t.RequireColumn("shadow_x"), sy = t.RequireColumn("shadow_y"),
            ox = t.RequireColumn("object_x"), oy = t.RequireColumn("object_y");
  GuideSet set;
  set.source = path;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    auto number = [&](int c) {
      try {
        size_t used = 0;
        const double v = std::stod(t.rows[r][c], &used);
        if (used != t.rows[r][c].size()) throw std::invalid_argument("trailing");
        return v;
      } catch (const std::exception&) {
        throw FileError(path, "line " + std::to_string(t.lines[r]) + ", column '" + t.header[c] +
                                  "': '" + t.rows[r][c] + "' is not a number");
      }
    };
    set.guides.push_back({{number(sx), number(sy)}, {number(ox), number(oy)}});
  }
  return set;
}

bool Finite(const glm::dvec2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

void ValidateGuides(const GuideSet& set) {
  for (size_t i = 0; i < set.guides.size(); ++i) {
    const Guide& g = set.guides[i];
    if (!Finite(g.shadow) || !Finite(g.object)) {
      throw FileError(set.source,
                      "guide " + std::to_string(i) + " has a NaN or infinite coordinate");
    }
    if (glm::length(g.object - g.shadow) < 1e-6) {
      throw FileError(set.source, "guide " + std::to_string(i) +
                                      " has zero length (shadow and object points coincide)");
    }
  }
  for (size_t i = 0; i < set.sizes.size(); ++i) {
    const SizePair& s = set.sizes[i];
    if (!Finite(s.object_a) || !Finite(s.object_b) || !Finite(s.shadow_a) || !Finite(s.shadow_b)) {
      throw FileError(set.source,
                      "size pair " + std::to_string(i) + " has a NaN or infinite coordinate");
    }
    if (glm::length(s.object_b - s.object_a) < 1e-6 ||
        glm::length(s.shadow_b - s.shadow_a) < 1e-6) {
      throw FileError(set.source,
                      "size pair " + std::to_string(i) + " has a zero-length object or shadow");
    }
  }
  if (set.guides.size() < 2) {
    throw FileError(set.source, "needs at least 2 guides to fit a light direction (has " +
                                    std::to_string(set.guides.size()) + ")");
  }
}

GuideSet LoadGuides(const std::string& path) {
  const std::string ext = LowerExtension(path);
  GuideSet set;
  if (ext == ".json")
    set = ReadJson(path);
  else if (ext == ".csv")
    set = ReadCsvGuides(path);
  else if (ext == ".svg")
    set = ReadGuidesSvg(path);
  else
    throw FileError(path, "guides must be .json, .csv or .svg");
  ValidateGuides(set);
  return set;
}

}  // namespace campelo
