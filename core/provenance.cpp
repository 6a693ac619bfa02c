#include "core/provenance.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "core/file_util.h"
#include "core/json_reader.h"
#include "core/sha256.h"

namespace campelo {

void WriteProvenance(const std::string& dir, const std::string& report_kind,
                     const std::string& command_line, const std::vector<std::string>& inputs) {
  nlohmann::json files = nlohmann::json::array();
  for (const std::string& input : inputs) {
    if (input.empty()) continue;
    // Also the path from the report folder (its temporary twin is a sibling, so the relative
    // path is the same): a notebook beside the report finds its inputs from wherever it runs.
    std::error_code ec;
    const std::filesystem::path from_report = std::filesystem::relative(
        std::filesystem::absolute(input, ec), std::filesystem::absolute(dir, ec), ec);
    nlohmann::json entry{{"path", input}, {"sha256", FileSha256Hex(input)}};
    if (!ec && !from_report.empty()) entry["from_report"] = from_report.generic_string();
    files.push_back(entry);
  }
  const nlohmann::json j{{"campelo_version", kCampeloVersion},
                         {"report", report_kind},
                         {"command_line", command_line},
                         {"inputs", files}};
  std::filesystem::create_directories(dir);
  WriteTextAtomically((std::filesystem::path(dir) / "provenance.json").string(),
                      j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

std::string ReportKindOf(const std::string& dir) {
  const std::filesystem::path path = std::filesystem::path(dir) / "provenance.json";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return "";
  std::ifstream in(path);
  // A provenance file is small; anything past 1 MB is not one of ours.
  std::string text(1 << 20, '\0');
  in.read(text.data(), std::streamsize(text.size()));
  text.resize(size_t(in.gcount()));
  nlohmann::json j;
  try {
    j = ParseJson(text, path.string());
  } catch (const InputError&) {
    return "";  // not a provenance file of ours
  }
  if (!j.is_object() || !j.contains("campelo_version")) return "";
  if (j.contains("report") && j["report"].is_string()) return j["report"].get<std::string>();
  if (!j.contains("command_line") || !j["command_line"].is_string()) return "";
  // Earlier reports: the subcommand words of "campelo [global flags] WORD [WORD] ...".
  std::istringstream words(j["command_line"].get<std::string>());
  std::string word, kind;
  words >> word;  // the executable
  while (words >> word) {
    if (word.starts_with("--max-")) {
      words >> word;
      continue;
    }
    if (word.starts_with("-")) break;
    if (word == "evaluate") return "evaluate";
    if (!kind.empty()) return kind + " " + word;
    if (word != "survey" && word != "calibrate" && word != "study") return "";
    kind = word;
  }
  return "";
}

}  // namespace campelo
