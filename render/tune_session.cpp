#include "render/tune_session.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "render/error.h"
#include "render/mesh_io.h"
#include "render/procedural.h"

namespace campelo {

TuneSession::TuneSession(const std::string& mesh_path, const Style& style, const TuneView& view)
    : mesh_path_(mesh_path),
      style_(style),
      initial_style_(style),
      view_(view),
      initial_view_(view) {
  mesh_ = std::make_unique<Mesh>(mesh_path.empty() ? MakeDefaultScene() : LoadMesh(mesh_path));
  renderer_ = std::make_unique<Renderer>(*mesh_);
  if (mesh_path.empty() && view.elevation_deg == 0)
    view_.elevation_deg = initial_view_.elevation_deg = kDefaultSceneElevationDeg;
}

const Image& TuneSession::Render(float scale) {
  const int w = std::max(16, int(std::lround(view_.width * scale))),
            h = std::max(16, int(std::lround(view_.height * scale)));
  const Camera camera = FrameModel(renderer_->bounds(), view_.azimuth_deg, view_.elevation_deg, w,
                                   h, view_.fov_deg, view_.model_up);
  const Camera reference =
      FrameModel(renderer_->bounds(), 0, 0, w, h, view_.fov_deg, view_.model_up);
  last_ = renderer_->Render(camera, LightToWorld(style_, reference), style_).final_image;
  return last_;
}

std::string TuneSession::RenderFlags() const {
  std::ostringstream flags;
  flags << (mesh_path_.empty() ? "" : mesh_path_ + " ") << "--size " << view_.width << "x"
        << view_.height << " --azimuth " << view_.azimuth_deg << " --elevation "
        << view_.elevation_deg << " --fov " << view_.fov_deg << " --model-up "
        << (view_.model_up.z != 0   ? (view_.model_up.z > 0 ? "+z" : "-z")
            : view_.model_up.x != 0 ? (view_.model_up.x > 0 ? "+x" : "-x")
                                    : (view_.model_up.y > 0 ? "+y" : "-y"));
  return flags.str();
}

std::vector<std::pair<std::string, double>> TuneSession::NumericKeys() const {
  std::vector<std::pair<std::string, double>> keys;
  const nlohmann::json j = StyleToJson(style_);
  for (const char* section : {"lines", "shading", "shadows", "paper"}) {
    for (auto it = j[section].begin(); it != j[section].end(); ++it) {
      if (it->is_number())
        keys.emplace_back(std::string(section) + "." + it.key(), it->get<double>());
    }
  }
  return keys;
}

void TuneSession::SetKey(const std::string& key, double value) {
  nlohmann::json j = StyleToJson(style_);
  const size_t dot = key.find('.');
  if (dot == std::string::npos || !j.contains(key.substr(0, dot)))
    throw InputError("set: unknown style key '" + key + "'");
  nlohmann::json& section = j[key.substr(0, dot)];
  const std::string name = key.substr(dot + 1);
  if (!section.contains(name)) throw InputError("set: unknown style key '" + key + "'");
  if (section[name].is_number_integer())
    section[name] = int(std::lround(value));
  else if (section[name].is_boolean())
    section[name] = value != 0.0;
  else
    section[name] = value;
  style_ = StyleFromJson(j, "set " + key);  // range checks name the key
}

void TuneSession::Execute(const std::string& line) {
  std::istringstream in(line);
  std::string verb;
  in >> verb;
  auto fail = [&](const std::string& why) {
    return InputError("tune command '" + line + "': " + why);
  };
  if (verb.empty() || verb[0] == '#') return;
  if (verb == "orbit") {
    float da, de;
    if (!(in >> da >> de)) throw fail("needs two angles");
    view_.azimuth_deg += da;
    view_.elevation_deg = std::clamp(view_.elevation_deg + de, -89.0f, 89.0f);
  } else if (verb == "zoom") {
    float factor;
    if (!(in >> factor) || factor <= 0) throw fail("needs a positive factor");
    view_.fov_deg = std::clamp(view_.fov_deg / factor, 2.0f, 120.0f);
  } else if (verb == "light") {
    float az, el;
    if (!(in >> az >> el)) throw fail("needs azimuth and elevation in degrees");
    const float a = glm::radians(az), e = glm::radians(el);
    style_.light.direction =
        glm::vec3(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
  } else if (verb == "set") {
    std::string key;
    double value;
    if (!(in >> key >> value)) throw fail("needs KEY VALUE");
    SetKey(key, value);
  } else if (verb == "size") {
    std::string size;
    in >> size;
    const size_t x = size.find('x');
    if (x == std::string::npos) throw fail("needs WxH");
    view_.width = std::stoi(size.substr(0, x));
    view_.height = std::stoi(size.substr(x + 1));
    if (view_.width < 16 || view_.height < 16 || view_.width > 8192 || view_.height > 8192)
      throw fail("size out of range");
  } else if (verb == "save") {
    std::string path;
    if (!(in >> path)) throw fail("needs a file name");
    SaveStyle(style_, path);
  } else if (verb == "screenshot") {
    std::string path;
    if (!(in >> path)) throw fail("needs a file name");
    WriteImage(Render(1.0f), path);
  } else if (verb == "reset") {
    style_ = initial_style_;
    view_ = initial_view_;
  } else if (verb == "quit") {
    quit_ = true;
  } else {
    throw fail("unknown command (orbit, zoom, light, set, size, save, screenshot, reset, quit)");
  }
}

}  // namespace campelo
