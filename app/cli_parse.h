// Flag value parsers shared by the subcommands ("x,y,z", "WxH").
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string>

namespace campelo::cli {

// Throws InputError naming the flag when the text is not three finite numbers.
glm::vec3 ParseVec3(const std::string& flag, const std::string& text);
std::optional<glm::vec3> ParseOptionalVec3(const std::string& flag, const std::string& text);
// "1024x768" → (1024, 768). Throws InputError naming the flag.
void ParseSize(const std::string& flag, const std::string& text, int* width, int* height);

}  // namespace campelo::cli
