#include "app/cli_parse.h"

#include <utility>

#include "core/error.h"
#include "core/parse.h"
#include "render/camera.h"

namespace campelo::cli {

std::optional<glm::vec3> ParseOptionalVec3(const std::string& flag, const std::string& text) {
  if (text.empty()) return std::nullopt;
  return ParseVec3(flag, text);
}

glm::vec3 ParseModelUp(const std::string& text) {
  glm::vec3 axis;
  if (!ParseAxis(text, &axis))
    throw InputError("--model-up: '" + text + "' is not an axis (+x, -y, +z, ...)");
  return axis;
}

std::string NameFlags(const std::string& message) {
  static const std::pair<const char*, const char*> kFlags[] = {
      {"view.size", "--size"},
      {"view.fov_deg", "--fov"},
      {"view.ortho_height", "--ortho"},
      {"view.azimuth_deg", "--azimuth"},
      {"view.elevation_deg", "--elevation"},
      {"view.eye and view.target", "--eye and --target"},
      {"view.eye", "--eye"},
      {"view.target", "--target"},
      {"view.up", "--up"},
      {"light_direction", "--light"},
      {"svg_path", "--svg"},
      {"seed", "--seed"},
      {"bench.frames", "--frames"},
      {"bench.subdivide", "--subdivide"},
      {"bench.orbit_deg", "--orbit"},
      {"profile.height_px", "--height"},
      {"survey.thresholds", "--thresholds"},
      {"survey.bootstrap_resamples", "--bootstrap"},
  };
  for (const auto& [field, flag] : kFlags) {
    const std::string f = field;
    // Library messages start with the field they are about.
    const size_t at = message.rfind(f, 0) == 0 ? 0 : std::string::npos;
    if (at != std::string::npos && (at + f.size() == message.size() ||
                                    message[at + f.size()] == ' ' || message[at + f.size()] == ':'))
      return message.substr(0, at) + flag + message.substr(at + f.size());
  }
  return message;
}

}  // namespace campelo::cli
