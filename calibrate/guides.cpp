#include "calibrate/guides.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/csv.h"
#include "core/error.h"
#include "core/file_util.h"
#include "core/json_reader.h"
#include "core/parse.h"

namespace campelo {
namespace {

using nlohmann::json;

GuideSet ReadJson(const std::string& path) {
  const json root = ReadJsonFile(path);
  JsonReader top(root, path);
  GuideSet set;
  set.source = path;
  if (top.Has("image")) {
    JsonReader image = top.Object("image");
    set.image_width = image.Integer("width", 1, 1 << 20);
    set.image_height = image.Integer("height", 1, 1 << 20);
    image.Finish();
  }
  for (JsonReader& g : top.Objects("guides", /*required=*/true)) {
    set.guides.push_back({g.Point("shadow"), g.Point("object")});
    g.Finish();
  }
  for (JsonReader& s : top.Objects("sizes", /*required=*/false)) {
    const std::vector<glm::dvec2> object = s.Points("object", 2), shadow = s.Points("shadow", 2);
    if (object.size() != 2 || shadow.size() != 2)
      s.FailHere("needs \"object\": [[x0,y0],[x1,y1]] and \"shadow\": [[x0,y0],[x1,y1]]");
    set.sizes.push_back({object[0], object[1], shadow[0], shadow[1]});
    s.Finish();
  }
  top.Finish();
  return set;
}

// Columns shadow_x,shadow_y,object_x,object_y: one guide per row. With a `kind` column, a row of
// kind "size" is a size pair instead: the object from (object_x,object_y) to
// (object_x2,object_y2) and its shadow from (shadow_x,shadow_y) to (shadow_x2,shadow_y2).
GuideSet ReadCsvGuides(const std::string& path) {
  const CsvTable t = ReadCsv(path);
  const int sx = t.RequireColumn("shadow_x"), sy = t.RequireColumn("shadow_y"),
            ox = t.RequireColumn("object_x"), oy = t.RequireColumn("object_y"),
            kind = t.Column("kind");
  GuideSet set;
  set.source = path;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const std::string where = path + ": line " + std::to_string(t.lines[r]);
    auto number = [&](int c) {
      return ParseNumber(where + ", column '" + t.header[c] + "'", t.rows[r][c], -1e15, 1e15);
    };
    const std::string k = kind >= 0 ? t.rows[r][kind] : "guide";
    if (k == "guide" || k.empty()) {
      set.guides.push_back({{number(sx), number(sy)}, {number(ox), number(oy)}});
    } else if (k == "size") {
      const int sx2 = t.RequireColumn("shadow_x2"), sy2 = t.RequireColumn("shadow_y2"),
                ox2 = t.RequireColumn("object_x2"), oy2 = t.RequireColumn("object_y2");
      set.sizes.push_back({{number(ox), number(oy)},
                           {number(ox2), number(oy2)},
                           {number(sx), number(sy)},
                           {number(sx2), number(sy2)}});
    } else {
      throw InputError(where + ", column 'kind': '" + k + "' is not guide or size");
    }
  }
  return set;
}

// Guide points are image pixels: beyond a million pixels from the origin no scan has them, and
// their differences stay far from overflow in the fit.
constexpr double kMaxGuideCoordinate = 1e6;

bool Finite(const glm::dvec2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.x) <= kMaxGuideCoordinate &&
         std::abs(p.y) <= kMaxGuideCoordinate;
}

}  // namespace

void ValidateGuides(const GuideSet& set) {
  for (size_t i = 0; i < set.guides.size(); ++i) {
    const Guide& g = set.guides[i];
    if (!Finite(g.shadow) || !Finite(g.object)) {
      throw FileError(set.source,
                      "guide " + std::to_string(i) +
                          " has a NaN, infinite or out-of-range coordinate (|x|, |y| <= 1e6 px)");
    }
    if (glm::length(g.object - g.shadow) < 1e-3) {
      throw FileError(set.source, "guide " + std::to_string(i) +
                                      " has zero length (shadow and object points coincide)");
    }
  }
  for (size_t i = 0; i < set.sizes.size(); ++i) {
    const SizePair& s = set.sizes[i];
    if (!Finite(s.object_a) || !Finite(s.object_b) || !Finite(s.shadow_a) || !Finite(s.shadow_b)) {
      throw FileError(set.source,
                      "size pair " + std::to_string(i) +
                          " has a NaN, infinite or out-of-range coordinate (|x|, |y| <= 1e6 px)");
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
