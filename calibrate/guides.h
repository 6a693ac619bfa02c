// Light-direction guides (paper §3.4.1, Figs. 12–13): lines drawn from a shadow point to the
// part of the object that casts it, and pairs of an object part with the length of its shadow.
// Pixels, origin top-left, y down, as drawn over the scan.
#pragma once

#include <campelo/fit.h>  // Guide, SizePair, GuideSet

#include <string>

namespace campelo {

// .json, .csv or .svg (Inkscape layers "guides" and "sizes", transforms applied). Throws
// InputError naming the file: fewer than 2 guides, a zero-length line, NaN or inf coordinates.
GuideSet LoadGuides(const std::string& path);

// The checks LoadGuides applies, for sets built in code.
void ValidateGuides(const GuideSet& set);

GuideSet ReadGuidesSvg(const std::string& path);

}  // namespace campelo
