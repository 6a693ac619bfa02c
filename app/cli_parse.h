// What the subcommands share between their flags and the libraries: optional vectors, the
// model-up axis, and the map from the libraries' field names to the flags that set them
// (libraries name fields such as "view.fov_deg"; users typed "--fov").
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string>

#include "evaluate/style_profile.h"

namespace campelo::cli {

// Empty text: no value. Otherwise three finite numbers "x,y,z", else InputError naming the flag.
std::optional<glm::vec3> ParseOptionalVec3(const std::string& flag, const std::string& text);
// "+y", "-z", … else InputError naming --model-up.
glm::vec3 ParseModelUp(const std::string& text);
// A profile region from the flags --rect x,y,w,h, --polygon x,y,…, --polygon-frac (fractions of
// the crop) and --paper (x,y,w,h or a luma); empty texts are absent. InputError names the flag.
ProfileRegion ParseProfileRegion(const std::string& rect, const std::string& polygon,
                                 const std::string& polygon_frac, const std::string& paper);
// A library message that starts with a field name, rewritten to start with its flag.
std::string NameFlags(const std::string& message);

}  // namespace campelo::cli
