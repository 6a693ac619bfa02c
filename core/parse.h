// Checked text → value conversions for command lines and scripts: the whole text must be the
// value, finite, in range. Each throws InputError that starts with `what` (a flag such as
// "--size" or a script command) and quotes the text, so no caller needs std::stoi's exceptions.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace campelo {

double ParseNumber(const std::string& what, const std::string& text, double lo, double hi);
long long ParseInteger(const std::string& what, const std::string& text, long long lo,
                       long long hi);
// "x,y,z".
glm::vec3 ParseVec3(const std::string& what, const std::string& text);
// "a,b,…" with exactly `count` numbers (count 0: any number of them, at least one).
std::vector<double> ParseNumberList(const std::string& what, const std::string& text, size_t count);

// The text without the white space (std::isspace) at its ends.
std::string Trimmed(std::string text);
// ASCII letters lowered (headers, keywords; other bytes kept).
std::string Lowercase(std::string text);

// "a,b,…" as words, spaces around each trimmed; an empty word is an InputError.
std::vector<std::string> SplitList(const std::string& what, const std::string& text);

struct ImageSize {
  int width = 0, height = 0;
};
// "WIDTHxHEIGHT", each within [lo, hi]; "N" alone means NxN when square_ok.
ImageSize ParseSize(const std::string& what, const std::string& text, int lo, int hi,
                    bool square_ok = true);

}  // namespace campelo
