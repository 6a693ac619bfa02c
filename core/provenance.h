// What a report folder records about how it was made (for notebooks_export/ and for anyone
// re-running an analysis): the campelo version, the command line, and each input's SHA-256
// (core/sha256.h).
#pragma once

#include <campelo/version.h>

#include <string>
#include <vector>

namespace campelo {

// Writes DIR/provenance.json atomically. `report_kind` names the command that made the folder
// ("evaluate", "survey report", "calibrate lines", "study build"): a later run of that command
// may replace the folder, nothing else may (core/file_util.h, FolderTransaction).
void WriteProvenance(const std::string& dir, const std::string& report_kind,
                     const std::string& command_line, const std::vector<std::string>& inputs);

// The report kind DIR/provenance.json records, "" when there is none or it cannot be read. A
// report written before the kind was recorded is known by its command line.
std::string ReportKindOf(const std::string& dir);

}  // namespace campelo
