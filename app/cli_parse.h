// What the subcommands share between their flags and the libraries: optional vectors, the
// model-up axis, and the map from the libraries' field names to the flags that set them
// (libraries name fields such as "view.fov_deg"; users typed "--fov").
#pragma once

#include <CLI/CLI.hpp>
#include <glm/glm.hpp>
#include <optional>
#include <string>

#include "evaluate/style_profile.h"
#include "render/exemplar/by_example.h"

namespace campelo::cli {

// Empty text: no value. Otherwise three finite numbers "x,y,z", else InputError naming the flag.
std::optional<glm::vec3> ParseOptionalVec3(const std::string& flag, const std::string& text);
// "+y", "-z", … else InputError naming --model-up.
glm::vec3 ParseModelUp(const std::string& text);
// A profile region from the flags --rect x,y,w,h, --polygon x,y,…, --polygon-frac (fractions of
// the crop) and --paper (x,y,w,h or a luma); empty texts are absent. InputError names the flag.
ProfileRegion ParseProfileRegion(const std::string& rect, const std::string& polygon,
                                 const std::string& polygon_frac, const std::string& paper);
// `--exemplar SCAN` and its crop flags (--rect, --polygon, --polygon-frac, --paper as x,y,w,h),
// shared by render and bench. Parse() gives no crop without --exemplar, and refuses crop flags
// given without it.
struct ExemplarFlags {
  std::string scan, rect, polygon, polygon_frac, paper;
  std::optional<ExemplarCrop> Parse() const;
};
void AddExemplarOptions(CLI::App* sub, ExemplarFlags* flags);
// The flag conventions every subcommand shares (README "Command line"):
//   --preset NAME   one of the presets, listed in the help and checked;
//   --report DIR    a report folder (--out is kept as an alias);
//   -o, --output F  the one main output file;
//   --size WxH      an image size, or N for N×N.
CLI::Option* AddPresetOption(CLI::App* sub, std::string* preset, const std::string& what);
CLI::Option* AddReportOption(CLI::App* sub, std::string* dir, const std::string& what);
// -o's path checked before any work: a file, not a folder (that is --report).
void CheckMainOutputFile(const std::string& path);
// A command's text result: printed when `output` is empty, else written whole to it and the
// summary says "wrote OUTPUT (FORMAT)".
void PrintOrWrite(const std::string& output, const std::string& text, const std::string& format);

// Every repeatable option of `app` and its subcommands takes one value per use, so that
// `--rect 1,2,3,4 mesh.ply` leaves the mesh to its positional (CLI11's vector options otherwise
// swallow every argument up to the next flag). Positionals keep taking many.
void OneValuePerUse(CLI::App* app);

// A random seed: a whole number 0..max written as digits (CLI11 alone wraps "-5" and saturates
// 2^64 into an unsigned seed without a word).
CLI::Validator SeedRange(uint64_t max);

// A library message that starts with a field name, rewritten to start with its flag.
std::string NameFlags(const std::string& message);

}  // namespace campelo::cli
