#include <campelo/style.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file_util.h"
#include "core/format.h"
#include "core/json_reader.h"
#include "render/style/style_schema.h"

namespace campelo {
namespace {

using nlohmann::json;

// A float as the shortest decimal that reads back to it, so written files show 0.3.
json Number(float v) { return json(std::stod(ShortestDecimal(v))); }
json Vec(const glm::vec3& v) { return json::array({Number(v.x), Number(v.y), Number(v.z)}); }

ShadingModel ParseShadingModel(const std::string& name) {
  if (name == "campelo") return ShadingModel::kSection3;  // its name before 0.2
  for (ShadingModel m : {ShadingModel::kMedia, ShadingModel::kSection3, ShadingModel::kPhong,
                         ShadingModel::kToon, ShadingModel::kFlat})
    if (name == ShadingModelName(m)) return m;
  throw std::logic_error("unknown shading model " + name);
}

HeighteningMedium ParseHeighteningMedium(const std::string& name) {
  for (HeighteningMedium m : {HeighteningMedium::kGouache, HeighteningMedium::kChalk})
    if (name == HeighteningMediumName(m)) return m;
  throw std::logic_error("unknown heightening medium " + name);
}

// Reads one schema key from its section.
void ReadKey(const StyleKey& key, JsonReader* section, Style* style) {
  const std::string name = key.Name();
  const char* n = name.c_str();
  const StyleField field = key.field(*style);
  switch (key.kind) {
    case StyleKeyKind::kNumber:
      section->Read(n, std::get<float*>(field), float(key.lo), float(key.hi));
      break;
    case StyleKeyKind::kInteger:
      section->Read(n, std::get<int*>(field), int(key.lo), int(key.hi));
      break;
    case StyleKeyKind::kBool:
      section->Read(n, std::get<bool*>(field));
      break;
    case StyleKeyKind::kColor:
      section->Read(n, std::get<glm::vec3*>(field), float(key.lo), float(key.hi));
      break;
    case StyleKeyKind::kDirection: {
      glm::vec3 v;
      if (section->Read(n, &v, float(key.lo), float(key.hi))) {
        if (glm::length(v) < 1e-6f) section->Fail(n, "must not be the zero vector");
        *std::get<glm::vec3*>(field) = glm::normalize(v);
      }
      break;
    }
    case StyleKeyKind::kShadingModel: {
      std::string s;
      if (section->ReadChoice(n, &s, {"media", "section3", "phong", "toon", "flat", "campelo"}))
        *std::get<ShadingModel*>(field) = ParseShadingModel(s);
      break;
    }
    case StyleKeyKind::kHeighteningMedium: {
      std::string s;
      if (section->ReadChoice(n, &s, {"gouache", "chalk"}))
        *std::get<HeighteningMedium*>(field) = ParseHeighteningMedium(s);
      break;
    }
  }
}

}  // namespace

const char* ShadingModelName(ShadingModel m) {
  switch (m) {
    case ShadingModel::kMedia:
      return "media";
    case ShadingModel::kSection3:
      return "section3";
    case ShadingModel::kPhong:
      return "phong";
    case ShadingModel::kToon:
      return "toon";
    case ShadingModel::kFlat:
      return "flat";
  }
  return "campelo";
}

const char* HeighteningMediumName(HeighteningMedium m) {
  return m == HeighteningMedium::kChalk ? "chalk" : "gouache";
}

std::string CanonicalPresetName(const std::string& name) {
  for (const PresetAlias& alias : kPresetAliases)
    if (name == alias.old_name) return alias.name;
  return name;
}

Style PresetStyle(const std::string& requested) {
  const std::string name = CanonicalPresetName(requested);
  Style style;
  style.name = name;
  if (name == "campelo") {
    // A drawing's conventions (../shared/scans): an aged sheet, the head brought down into a
    // mid-dark envelope, and the light from the upper front-left, so the face's planes are lit.
    style.paper.age = 0.7f;
    style.wash.envelope = 0.8f;
    // The darkest darks as small accents in the features, below the wash and the line.
    style.wash.accent = 0.85f;
    // The wash pools along the contour in the shade, not at the edge of each of its passes.
    style.wash.contour_pool = 0.4f;
    style.wash.edge_darkening = 0.0f;
    // Its ground laid unevenly, as a brush lays it, on a sheet with a little more tooth.
    style.wash.pigment_variation = 0.4f;
    style.wash.granulation = 0.45f;
    style.paper.grain = 0.085f;
    style.paper.fibre = 0.0f;
    // The pen's shade hatching begins below the envelope's ground tone, in the true shade.
    style.hatching.threshold = 0.62f;
    style.hatching.softness = 0.3f;
    // The white laid as hatching on the broad lit planes, few isophote strokes among it: fine
    // long strokes 5 px apart, 2 px wide (the drawings' are 1-2 px at a 560 px head; finer ones
    // thin to nothing at 512² and take the white tail below the drawings' range), in sets about
    // a fifth of a head across that run around the form, seldom crossed.
    style.heightening.threshold = 0.68f;
    style.heightening.softness = 0.3f;
    style.heightening.density = 0.35f;
    style.heightening.width_px = 2.5f;
    style.heightening.hatch_opacity = 1.0f;
    style.heightening.hatch_spacing_px = 5.0f;
    style.heightening.hatch_width_px = 2.0f;
    style.heightening.hatch_length_px = 60.0f;
    style.heightening.hatch_cross = 0.1f;
    style.heightening.hatch_patch_px = 110.0f;
    style.heightening.hatch_form = 1.0f;
    style.heightening.hatch_patch_jitter_deg = 6.0f;
    // The pen's shade hatching in sets that follow the form, as the white.
    style.hatching.patch_px = 110.0f;
    style.hatching.form = 1.0f;
    // Interior features drawn: suggestive contours (eyelids, the wings of the nose), weighted by
    // the light as the pen's other lines are.
    style.lines.suggestive = true;
    // The contour lost where the light is strong, found in the shade.
    style.pen.lost_light = 0.75f;
    style.pen.light_weight = 0.0f;
    style.light.direction = glm::normalize(glm::vec3(-0.45f, 0.55f, 0.70f));
    return style;
  }
  if (name == "section3") {
    style.shading.model = ShadingModel::kSection3;
    style.pen.enabled = false;
    style.paper.seed = 0;  // the first release's sheet, exactly
    style.paper.grain = 0.035f;
    style.paper.grain_scale_px = 2.5f;
    style.paper.mottle = 0.0f;
    return style;
  }
  if (name == "phong") {
    style.lines.enabled = false;
    style.shadows.enabled = false;
    style.shading.model = ShadingModel::kPhong;
    style.shading.ambient_brightness = 0.1f;
    style.shading.diffuse = 0.8f;
    style.shading.specular = 0.3f;
    style.shading.shininess = 32.0f;
    style.paper.color = glm::vec3(1.0f);
    style.paper.background = glm::vec3(0.0f);
    style.paper.grain = 0.0f;
    style.paper.mottle = 0.0f;
    return style;
  }
  if (name == "toon") {
    style.shading.model = ShadingModel::kToon;
    style.paper.seed = 0;
    style.paper.grain = 0.035f;  // toon keeps the sheet it had
    style.paper.grain_scale_px = 2.5f;
    style.paper.mottle = 0.0f;
    style.paper.color = glm::vec3(0.87f, 0.80f, 0.66f);  // buff paper under sepia wash
    style.paper.background = style.paper.color;
    return style;
  }
  if (name == "lines") {
    style.shading.model = ShadingModel::kFlat;
    style.shadows.enabled = false;
    style.paper.color = glm::vec3(1.0f);
    style.paper.background = glm::vec3(1.0f);
    style.paper.grain = 0.0f;
    style.paper.mottle = 0.0f;
    style.lines.ink_color = glm::vec3(1.0f);
    return style;
  }
  throw InputError("unknown preset '" + requested +
                   "' (use campelo, section3, phong, toon or lines)");
}

bool Style::IsValid(std::string* why) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  if (lines.brightness_dark > lines.brightness_light) {
    return fail("lines.brightness_dark must not exceed lines.brightness_light");
  }
  if (lines.geometry_weight + lines.normal_depth_weight <= 0.0f && lines.enabled) {
    return fail("lines.geometry_weight + lines.normal_depth_weight must be positive");
  }
  if (glm::length(light.direction) < 1e-6f) return fail("light.direction must not be zero");
  // Every key in its schema range (a Style built in code, not read from a file, is checked too).
  Style copy = *this;
  for (const StyleKey& key : StyleKeys()) {
    if (key.IsScalar()) {
      // Compared as floats, the values' type: 0.99 as a float lies just above the double 0.99.
      const float v = float(GetStyleScalar(copy, key));
      if (!(v >= float(key.lo) && v <= float(key.hi)))
        return fail(std::string(key.key) + " = " + ShortestDecimal(v) + " is outside " +
                    ShortestDecimal(key.lo) + "..." + ShortestDecimal(key.hi));
    } else if (key.kind == StyleKeyKind::kColor) {
      const glm::vec3 c = *std::get<glm::vec3*>(key.field(copy));
      for (int i = 0; i < 3; ++i)
        if (!(c[i] >= float(key.lo) && c[i] <= float(key.hi)))
          return fail(std::string(key.key) + " component " + std::to_string(i) + " = " +
                      ShortestDecimal(c[i]) + " is outside " + ShortestDecimal(key.lo) + "..." +
                      ShortestDecimal(key.hi));
    }
  }
  return true;
}

Style StyleFromJson(const json& root, const std::string& source,
                    const std::string& default_preset) {
  JsonReader top(root, source, "", "style key");
  std::string preset = default_preset;
  top.Read("preset", &preset);
  Style style;
  try {
    style = PresetStyle(preset);
  } catch (const InputError& e) {
    throw FileError(source, std::string("style key 'preset': ") + e.what());
  }
  top.Read("name", &style.name);
  top.Skip("$schema");
  top.Skip("comment");

  const bool background_given = root.is_object() && root.contains("paper") &&
                                root["paper"].is_object() && root["paper"].contains("background");
  std::map<std::string, JsonReader> sections;
  for (const StyleKey& key : StyleKeys()) {
    const std::string name = key.Section();
    auto it = sections.find(name);
    if (it == sections.end()) it = sections.emplace(name, top.Object(name.c_str())).first;
    ReadKey(key, &it->second, &style);
    // A sheet without its own background colour is the paper all over.
    if (std::string(key.key) == "paper.color" && !background_given)
      style.paper.background = style.paper.color;
  }
  for (const auto& [name, section] : sections) section.Finish();
  top.Finish();
  std::string why;
  if (!style.IsValid(&why)) throw FileError(source, why);
  return style;
}

Style StyleFromJsonText(const std::string& text, const std::string& source,
                        const std::string& default_preset) {
  return StyleFromJson(ParseJson(text, source), source, default_preset);
}

Style LoadStyle(const std::string& path, const std::string& default_preset) {
  return StyleFromJson(ReadJsonFile(path), path, default_preset);
}

Style ResolveStyle(const std::string& style_path, const std::string& preset) {
  const std::string base = preset.empty() ? "campelo" : preset;
  return style_path.empty() ? PresetStyle(base) : LoadStyle(style_path, base);
}

json StyleToJson(const Style& style) {
  Style copy = style;
  json j{{"name", style.name}};
  for (const StyleKey& key : StyleKeys()) {
    json& slot = j[key.Section()][key.Name()];
    std::visit(
        [&](auto* p) {
          using T = std::remove_pointer_t<decltype(p)>;
          if constexpr (std::is_same_v<T, float>)
            slot = Number(*p);
          else if constexpr (std::is_same_v<T, glm::vec3>)
            slot = Vec(*p);
          else if constexpr (std::is_same_v<T, ShadingModel>)
            slot = ShadingModelName(*p);
          else if constexpr (std::is_same_v<T, HeighteningMedium>)
            slot = HeighteningMediumName(*p);
          else
            slot = *p;
        },
        key.field(copy));
  }
  return j;
}

void SaveStyle(const Style& style, const std::string& path) {
  WriteTextAtomically(path, StyleToJson(style).dump(2) + "\n");
}

}  // namespace campelo
