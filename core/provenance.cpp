#include "core/provenance.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/file_util.h"
#include "core/sha256.h"

namespace campelo {

void WriteProvenance(const std::string& dir, const std::string& command_line,
                     const std::vector<std::string>& inputs) {
  nlohmann::json files = nlohmann::json::array();
  for (const std::string& input : inputs) {
    if (input.empty()) continue;
    files.push_back({{"path", input}, {"sha256", FileSha256Hex(input)}});
  }
  const nlohmann::json j{
      {"campelo_version", kCampeloVersion}, {"command_line", command_line}, {"inputs", files}};
  std::filesystem::create_directories(dir);
  WriteTextAtomically((std::filesystem::path(dir) / "provenance.json").string(),
                      j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace campelo
