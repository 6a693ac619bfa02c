// What the subcommands share between their flags and the libraries: optional vectors, the
// model-up axis, and the map from the libraries' field names to the flags that set them
// (libraries name fields such as "view.fov_deg"; users typed "--fov").
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string>

namespace campelo::cli {

// Empty text: no value. Otherwise three finite numbers "x,y,z", else InputError naming the flag.
std::optional<glm::vec3> ParseOptionalVec3(const std::string& flag, const std::string& text);
// "+y", "-z", … else InputError naming --model-up.
glm::vec3 ParseModelUp(const std::string& text);
// A library message that starts with a field name, rewritten to start with its flag.
std::string NameFlags(const std::string& message);

}  // namespace campelo::cli
