#include "render/style.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "render/error.h"
#include "render/file_util.h"

namespace campelo {
namespace {

using nlohmann::json;

// Reads one JSON object, remembering which keys were read so that a typo is an error
// (pbrt-v4's "unused parameter" check).
class Section {
 public:
  Section(const json& object, std::string path, std::string source)
      : object_(object), path_(std::move(path)), source_(std::move(source)) {
    if (!object_.is_object()) Fail("must be an object");
  }

  void Number(const char* key, float* value, float lo, float hi) {
    const json* v = Find(key);
    if (!v) return;
    if (!v->is_number()) Fail(key, "must be a number");
    const double d = v->get<double>();
    if (!std::isfinite(d) || d < lo || d > hi) {
      Fail(key, "is " + v->dump() + ", outside [" + Format(lo) + ", " + Format(hi) + "]");
    }
    *value = float(d);
  }
  void Integer(const char* key, int* value, int lo, int hi) {
    const json* v = Find(key);
    if (!v) return;
    if (!v->is_number_integer()) Fail(key, "must be an integer");
    const long long i = v->get<long long>();
    if (i < lo || i > hi)
      Fail(key, "is " + v->dump() + ", outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
                    "]");
    *value = int(i);
  }
  void Bool(const char* key, bool* value) {
    const json* v = Find(key);
    if (!v) return;
    if (!v->is_boolean()) Fail(key, "must be true or false");
    *value = v->get<bool>();
  }
  void Vec3(const char* key, glm::vec3* value, float lo, float hi, bool normalise = false) {
    const json* v = Find(key);
    if (!v) return;
    if (!v->is_array() || v->size() != 3) Fail(key, "must be an array of three numbers");
    glm::vec3 out;
    for (int k = 0; k < 3; ++k) {
      if (!(*v)[k].is_number()) Fail(key, "must be an array of three numbers");
      out[k] = (*v)[k].get<float>();
      if (!std::isfinite(out[k]) || out[k] < lo || out[k] > hi) {
        Fail(key, "has a component outside [" + Format(lo) + ", " + Format(hi) + "]");
      }
    }
    if (normalise) {
      if (glm::length(out) < 1e-6f) Fail(key, "must not be the zero vector");
      out = glm::normalize(out);
    }
    *value = out;
  }
  void Model(const char* key, ShadingModel* value) {
    const json* v = Find(key);
    if (!v) return;
    const std::string s = v->is_string() ? v->get<std::string>() : "";
    if (s == "campelo")
      *value = ShadingModel::kCampelo;
    else if (s == "phong")
      *value = ShadingModel::kPhong;
    else if (s == "toon")
      *value = ShadingModel::kToon;
    else if (s == "flat")
      *value = ShadingModel::kFlat;
    else
      Fail(key, "must be one of \"campelo\", \"phong\", \"toon\", \"flat\"");
  }
  Section Child(const char* key) {
    const json* v = Find(key);
    static const json kEmpty = json::object();
    return Section(v ? *v : kEmpty, Join(key), source_);
  }
  bool Has(const char* key) const { return object_.contains(key); }
  void MarkUsed(const char* key) { used_.insert(key); }

  void CheckAllUsed() const {
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      if (!used_.count(it.key())) {
        throw FileError(source_, "unknown style key '" + Join(it.key().c_str()) + "'");
      }
    }
  }

 private:
  const json* Find(const char* key) {
    used_.insert(key);
    auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
  }
  std::string Join(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  static std::string Format(float x) {
    std::string s = std::to_string(x);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }
  [[noreturn]] void Fail(const char* key, const std::string& why) const {
    throw FileError(source_, "style key '" + Join(key) + "' " + why);
  }
  [[noreturn]] void Fail(const std::string& why) const {
    throw FileError(source_, "style section '" + (path_.empty() ? "(top)" : path_) + "' " + why);
  }

  const json& object_;
  std::string path_, source_;
  std::set<std::string> used_;
};

const char* ModelName(ShadingModel m) {
  switch (m) {
    case ShadingModel::kCampelo:
      return "campelo";
    case ShadingModel::kPhong:
      return "phong";
    case ShadingModel::kToon:
      return "toon";
    case ShadingModel::kFlat:
      return "flat";
  }
  return "campelo";
}

json Vec(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }

}  // namespace

Style PresetStyle(const std::string& name) {
  Style style;
  style.name = name;
  if (name == "campelo") return style;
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
    return style;
  }
  if (name == "toon") {
    style.shading.model = ShadingModel::kToon;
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
    style.lines.ink_color = glm::vec3(1.0f);
    return style;
  }
  throw InputError("unknown preset '" + name + "' (use campelo, phong, toon or lines)");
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
  return true;
}

Style StyleFromJson(const json& root, const std::string& source) {
  Section top(root, "", source);
  Style style;
  if (top.Has("preset")) {
    top.MarkUsed("preset");
    if (!root["preset"].is_string()) throw FileError(source, "style key 'preset' must be a string");
    try {
      style = PresetStyle(root["preset"].get<std::string>());
    } catch (const InputError& e) {
      throw FileError(source, std::string("style key 'preset': ") + e.what());
    }
  }
  if (top.Has("name")) {
    top.MarkUsed("name");
    if (!root["name"].is_string()) throw FileError(source, "style key 'name' must be a string");
    style.name = root["name"].get<std::string>();
  }
  top.MarkUsed("$schema");
  top.MarkUsed("comment");

  Section lines = top.Child("lines");
  LineStyle& l = style.lines;
  lines.Bool("enabled", &l.enabled);
  lines.Bool("silhouettes", &l.silhouettes);
  lines.Bool("borders", &l.borders);
  lines.Bool("creases", &l.creases);
  lines.Number("crease_angle_deg", &l.crease_angle_deg, 0.0f, 180.0f);
  lines.Number("visibility_tolerance_px", &l.visibility_tolerance_px, 0.0f, 100.0f);
  lines.Number("depth_gain", &l.depth_gain, 0.0f, 1e4f);
  lines.Number("normal_gain", &l.normal_gain, 0.0f, 100.0f);
  lines.Number("threshold", &l.threshold, 0.0f, 0.99f);
  lines.Number("depth_slope_compensation", &l.depth_slope_compensation, 0.0f, 100.0f);
  lines.Number("geometry_weight", &l.geometry_weight, 0.0f, 1.0f);
  lines.Number("normal_depth_weight", &l.normal_depth_weight, 0.0f, 1.0f);
  lines.Number("geometry_blur_px", &l.geometry_blur_px, 0.0f, 20.0f);
  lines.Number("brightness_dark", &l.brightness_dark, 0.0f, 1.0f);
  lines.Number("brightness_light", &l.brightness_light, 0.0f, 1.0f);
  lines.Number("width_px", &l.width_px, 0.25f, 50.0f);
  lines.Number("reference_height_px", &l.reference_height_px, 16.0f, 65536.0f);
  lines.Vec3("ink_color", &l.ink_color, 0.0f, 1.0f);
  lines.CheckAllUsed();

  Section shading = top.Child("shading");
  ShadingStyle& s = style.shading;
  shading.Model("model", &s.model);
  shading.Number("ambient_brightness", &s.ambient_brightness, 0.0f, 1.0f);
  shading.Number("diffuse", &s.diffuse, 0.0f, 2.0f);
  shading.Number("diffuse_exponent", &s.diffuse_exponent, 0.1f, 16.0f);
  shading.Number("specular", &s.specular, 0.0f, 2.0f);
  shading.Number("shininess", &s.shininess, 1.0f, 10000.0f);
  shading.Number("toon_threshold", &s.toon_threshold, -1.0f, 1.0f);
  shading.Vec3("toon_wash_color", &s.toon_wash_color, 0.0f, 1.0f);
  shading.Vec3("object_color", &s.object_color, 0.0f, 1.0f);
  shading.Number("smooth_angle_deg", &s.smooth_angle_deg, 0.0f, 180.0f);
  shading.CheckAllUsed();

  Section shadows = top.Child("shadows");
  ShadowStyle& sh = style.shadows;
  shadows.Bool("enabled", &sh.enabled);
  shadows.Number("map_scale", &sh.map_scale, 0.25f, 8.0f);
  shadows.Number("bias_texels", &sh.bias_texels, 0.0f, 100.0f);
  shadows.Number("slope_bias", &sh.slope_bias, 0.0f, 100.0f);
  shadows.Integer("pcf_radius", &sh.pcf_radius, 0, 32);
  shadows.CheckAllUsed();

  Section paper = top.Child("paper");
  const bool background_given = paper.Has("background");
  paper.Vec3("color", &style.paper.color, 0.0f, 1.0f);
  if (!background_given) style.paper.background = style.paper.color;
  paper.Vec3("background", &style.paper.background, 0.0f, 1.0f);
  paper.Number("grain", &style.paper.grain, 0.0f, 0.5f);
  paper.Number("grain_scale_px", &style.paper.grain_scale_px, 0.25f, 100.0f);
  paper.CheckAllUsed();

  Section light = top.Child("light");
  light.Vec3("direction", &style.light.direction, -1e3f, 1e3f, /*normalise=*/true);
  light.CheckAllUsed();

  top.CheckAllUsed();
  std::string why;
  if (!style.IsValid(&why)) throw FileError(source, why);
  return style;
}

Style LoadStyle(const std::string& path) {
  const std::string text = ReadWholeFile(path);
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw FileError(path, std::string("not valid JSON: ") + e.what());
  }
  return StyleFromJson(root, path);
}

json StyleToJson(const Style& style) {
  const LineStyle& l = style.lines;
  const ShadingStyle& s = style.shading;
  const ShadowStyle& sh = style.shadows;
  return json{
      {"name", style.name},
      {"lines",
       {{"enabled", l.enabled},
        {"silhouettes", l.silhouettes},
        {"borders", l.borders},
        {"creases", l.creases},
        {"crease_angle_deg", l.crease_angle_deg},
        {"visibility_tolerance_px", l.visibility_tolerance_px},
        {"depth_gain", l.depth_gain},
        {"normal_gain", l.normal_gain},
        {"threshold", l.threshold},
        {"depth_slope_compensation", l.depth_slope_compensation},
        {"geometry_weight", l.geometry_weight},
        {"normal_depth_weight", l.normal_depth_weight},
        {"geometry_blur_px", l.geometry_blur_px},
        {"brightness_dark", l.brightness_dark},
        {"brightness_light", l.brightness_light},
        {"width_px", l.width_px},
        {"reference_height_px", l.reference_height_px},
        {"ink_color", Vec(l.ink_color)}}},
      {"shading",
       {{"model", ModelName(s.model)},
        {"ambient_brightness", s.ambient_brightness},
        {"diffuse", s.diffuse},
        {"diffuse_exponent", s.diffuse_exponent},
        {"specular", s.specular},
        {"shininess", s.shininess},
        {"toon_threshold", s.toon_threshold},
        {"toon_wash_color", Vec(s.toon_wash_color)},
        {"object_color", Vec(s.object_color)},
        {"smooth_angle_deg", s.smooth_angle_deg}}},
      {"shadows",
       {{"enabled", sh.enabled},
        {"map_scale", sh.map_scale},
        {"bias_texels", sh.bias_texels},
        {"slope_bias", sh.slope_bias},
        {"pcf_radius", sh.pcf_radius}}},
      {"paper",
       {{"color", Vec(style.paper.color)},
        {"background", Vec(style.paper.background)},
        {"grain", style.paper.grain},
        {"grain_scale_px", style.paper.grain_scale_px}}},
      {"light", {{"direction", Vec(style.light.direction)}}},
  };
}

void SaveStyle(const Style& style, const std::string& path) {
  WriteTextAtomically(path, StyleToJson(style).dump(2) + "\n");
}

}  // namespace campelo
