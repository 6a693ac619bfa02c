#include "app/cli_parse.h"

#include <campelo/style.h>

#include <charconv>
#include <filesystem>
#include <iostream>
#include <utility>

#include "core/error.h"
#include "core/file_util.h"
#include "core/parse.h"
#include "render/view/camera.h"
#include "render/view/view.h"

namespace campelo::cli {

CLI::Option* AddPresetOption(CLI::App* sub, std::string* preset, const std::string& what) {
  std::vector<std::string> names(std::begin(kPresetNames), std::end(kPresetNames));
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : " | ") + n;
  // Old names stay accepted (and say which preset they are now).
  for (const PresetAlias& alias : kPresetAliases) {
    names.push_back(alias.old_name);
    list += std::string(" (") + alias.old_name + ": " + alias.name + ")";
  }
  return sub->add_option("--preset", *preset, what + ": " + list)->check(CLI::IsMember(names));
}

CLI::Option* AddReportOption(CLI::App* sub, std::string* dir, const std::string& what) {
  return sub->add_option("--report,--out", *dir, "folder for " + what);
}

void CheckMainOutputFile(const std::string& path) {
  std::error_code ec;
  if (path.ends_with('/') || std::filesystem::is_directory(path, ec))
    throw InputError("-o: '" + path +
                     "' is a folder; -o names a file (a report folder is --report DIR)");
  CheckOutputFile(path);
}

void PrintOrWrite(const std::string& output, const std::string& text, const std::string& format) {
  if (output.empty()) {
    std::cout << text;
    return;
  }
  WriteTextAtomically(output, text);
  std::cout << "wrote " << output << " (" << format << ")\n";
}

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

namespace {

cv::Rect2d ParseRect(const std::string& flag, const std::string& text) {
  const std::vector<double> q = ParseNumberList(flag, text, 4);
  if (q[2] <= 0 || q[3] <= 0) throw InputError(flag + ": '" + text + "' has no area");
  return {q[0], q[1], q[2], q[3]};
}

std::vector<glm::dvec2> ParsePoints(const std::string& flag, const std::string& text) {
  const std::vector<double> v = ParseNumberList(flag, text, 0);
  if (v.size() < 6 || v.size() % 2) throw InputError(flag + ": needs three or more x,y points");
  std::vector<glm::dvec2> out;
  for (size_t i = 0; i + 1 < v.size(); i += 2) out.emplace_back(v[i], v[i + 1]);
  return out;
}

}  // namespace

ProfileRegion ParseProfileRegion(const std::string& rect, const std::string& polygon,
                                 const std::string& polygon_frac, const std::string& paper) {
  ProfileRegion region;
  if (!rect.empty()) region.rect = ParseRect("--rect", rect);
  if (!polygon.empty()) region.polygon = ParsePoints("--polygon", polygon);
  if (!polygon_frac.empty()) {
    if (rect.empty()) throw InputError("--polygon-frac needs --rect");
    for (const glm::dvec2& q : ParsePoints("--polygon-frac", polygon_frac))
      region.polygon.emplace_back(region.rect.x + q.x * region.rect.width,
                                  region.rect.y + q.y * region.rect.height);
  }
  if (!paper.empty()) {
    if (paper.find(',') == std::string::npos)
      region.paper_tone = ParseNumber("--paper", paper, 0, 1);
    else
      region.paper_rect = ParseRect("--paper", paper);
  }
  return region;
}

void AddExemplarOptions(CLI::App* sub, ExemplarFlags* f) {
  sub->add_option("--exemplar", f->scan,
                  "draw by example: the render's marks made of this drawing scan's (its crop: "
                  "--rect, --polygon or --polygon-frac, --paper; keys exemplar.*)");
  sub->add_option("--rect", f->rect, "the exemplar's crop x,y,w,h in scan pixels (default: all)");
  sub->add_option("--polygon", f->polygon, "the exemplar's figure x1,y1,x2,y2,... in scan pixels");
  sub->add_option("--polygon-frac", f->polygon_frac,
                  "the exemplar's figure as fractions of the crop x1,y1,x2,y2,...");
  sub->add_option("--paper", f->paper, "blank paper on the exemplar's scan x,y,w,h");
}

std::optional<ExemplarCrop> ExemplarFlags::Parse() const {
  if (scan.empty()) {
    if (!rect.empty() || !polygon.empty() || !polygon_frac.empty() || !paper.empty())
      throw InputError("--rect, --polygon and --paper describe an exemplar: give --exemplar SCAN");
    return std::nullopt;
  }
  const ProfileRegion region = ParseProfileRegion(rect, polygon, polygon_frac, paper);
  if (region.paper_tone)
    throw InputError(
        "--paper: drawing by example needs a patch of blank paper x,y,w,h, not a "
        "luma");
  auto pixels = [](const cv::Rect2d& r) {
    return PixelRect{int(std::lround(r.x)), int(std::lround(r.y)), int(std::lround(r.x + r.width)),
                     int(std::lround(r.y + r.height))};
  };
  ExemplarCrop crop;
  crop.path = scan;
  if (!rect.empty()) crop.rect = pixels(region.rect);
  crop.polygon = region.polygon;
  if (region.paper_rect) crop.paper_rect = pixels(*region.paper_rect);
  return crop;
}

void OneValuePerUse(CLI::App* app) {
  for (CLI::Option* option : app->get_options())
    if (!option->get_positional() && option->get_items_expected_max() > 1)
      option->allow_extra_args(false);
  for (CLI::App* sub : app->get_subcommands([](CLI::App*) { return true; })) OneValuePerUse(sub);
}

CLI::Validator SeedRange(uint64_t max) {
  return CLI::Validator(
      [max](std::string& text) -> std::string {
        uint64_t value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || ec != std::errc() || end != text.data() + text.size() || value > max)
          return "a seed is a whole number from 0 to " + std::to_string(max) + ", not '" + text +
                 "'";
        return "";
      },
      "0.." + std::to_string(max));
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
