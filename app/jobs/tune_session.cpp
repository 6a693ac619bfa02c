#include "app/jobs/tune_session.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "core/file_util.h"
#include "core/light_angles.h"
#include "core/parse.h"
#include "render/style/style_schema.h"

namespace campelo {

TuneSession::TuneSession(const std::string& mesh_path, const Style& style, const View& view)
    : mesh_path_(mesh_path), style_(style), initial_style_(style), view_(view) {
  mesh_ = std::make_unique<Mesh>(LoadMeshForView(mesh_path, &view_));
  renderer_ = std::make_unique<Renderer>(*mesh_);
  view_.azimuth_deg = view_.azimuth_deg.value_or(0.0f);
  view_.elevation_deg = view_.elevation_deg.value_or(view_.default_elevation_deg);
  std::string why;
  if (!view_.IsValid(&why)) throw InputError(why);
  initial_view_ = view_;
}

const Image& TuneSession::Render(float scale) {
  last_ = renderer_->Render(view_.Scaled(scale), style_).final_image;
  return last_;
}

std::string TuneSession::RenderFlags() const {
  std::ostringstream flags;
  flags << (mesh_path_.empty() ? "" : mesh_path_ + " ") << "--size " << view_.width << "x"
        << view_.height << " --azimuth " << *view_.azimuth_deg << " --elevation "
        << *view_.elevation_deg << " --fov " << view_.fov_deg << " --model-up "
        << (view_.model_up.z != 0   ? (view_.model_up.z > 0 ? "+z" : "-z")
            : view_.model_up.x != 0 ? (view_.model_up.x > 0 ? "+x" : "-x")
                                    : (view_.model_up.y > 0 ? "+y" : "-y"));
  return flags.str();
}

std::string TuneSession::SavedStyleFile(const std::string& start_style_file) const {
  const std::string now = StyleToJson(style_).dump();
  if (!saved_file_.empty() && now == saved_json_) return saved_file_;
  if (!start_style_file.empty() && now == StyleToJson(initial_style_).dump())
    return start_style_file;
  return "";
}

void TuneSession::SetKey(const std::string& key, double value) {
  const StyleKey* k = FindStyleKey(key);
  if (!k || !k->IsScalar()) throw InputError("set: unknown style key '" + key + "'");
  Style next = style_;
  SetStyleScalar(&next, *k, value, "set " + key);
  std::string why;
  if (!next.IsValid(&why)) throw InputError("set " + key + ": " + why);
  style_ = next;
}

void TuneSession::CheckScript(const std::vector<std::string>& script) {
  const Style style = style_;
  const View view = view_;
  const bool quit = quit_;
  dry_run_ = true;
  try {
    for (const std::string& line : script) Execute(line);
  } catch (...) {
    style_ = style, view_ = view, quit_ = quit, dry_run_ = false;
    throw;
  }
  style_ = style, view_ = view, quit_ = quit, dry_run_ = false;
}

void TuneSession::Execute(const std::string& line) {
  std::istringstream in(line);
  std::string verb;
  in >> verb;
  const std::string what = "tune command '" + line + "'";
  auto fail = [&](const std::string& why) { return InputError(what + ": " + why); };
  // The command's words after the verb, each checked as a number by core/parse.h.
  auto words = [&](size_t count, const char* usage) {
    std::vector<std::string> w;
    for (std::string word; in >> word;) w.push_back(word);
    if (w.size() != count) throw fail(std::string("needs ") + usage);
    return w;
  };
  if (verb.empty() || verb[0] == '#') return;
  if (verb == "orbit") {
    const auto w = words(2, "two angles");
    const double da = ParseNumber(what, w[0], -1e4, 1e4), de = ParseNumber(what, w[1], -1e4, 1e4);
    view_.azimuth_deg = float(std::fmod(double(*view_.azimuth_deg) + da, 360.0));
    view_.elevation_deg = std::clamp(float(*view_.elevation_deg + de), -89.0f, 89.0f);
  } else if (verb == "zoom") {
    const double factor = ParseNumber(what, words(1, "a positive factor")[0], 1e-3, 1e3);
    view_.fov_deg = std::clamp(float(view_.fov_deg / factor), 2.0f, 120.0f);
  } else if (verb == "light") {
    const auto w = words(2, "azimuth and elevation in degrees");
    style_.light.direction = glm::vec3(LightDirectionFromAngles(ParseNumber(what, w[0], -1e4, 1e4),
                                                                ParseNumber(what, w[1], -90, 90)));
  } else if (verb == "set") {
    const auto w = words(2, "KEY VALUE");
    SetKey(w[0], ParseNumber(what, w[1], -1e300, 1e300));
  } else if (verb == "size") {
    const ImageSize size = ParseSize(what, words(1, "WxH")[0], 16, 8192);
    View sized = view_;
    sized.width = size.width, sized.height = size.height;
    // The render limit holds for a script's size as for --size (8192² ran past it).
    std::string why;
    if (!sized.IsValid(&why)) throw InputError(what + ": " + why);
    view_ = sized;
  } else if (verb == "save") {
    const std::string file = words(1, "a file name")[0];
    CheckOutputFile(file);
    if (!dry_run_) {
      SaveStyle(style_, file);
      saved_file_ = file;
      saved_json_ = StyleToJson(style_).dump();
    }
  } else if (verb == "screenshot") {
    const std::string file = words(1, "a file name")[0];
    CheckOutputFile(file);
    if (!dry_run_) WriteImage(Render(1.0f), file);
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
