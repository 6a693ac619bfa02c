// What a report folder records about how it was made (for notebooks_export/ and for anyone
// re-running an analysis): the campelo version, the command line, and each input's SHA-256
// (core/sha256.h).
#pragma once

#include <string>
#include <vector>

#include "core/version.h"

namespace campelo {

// Writes DIR/provenance.json atomically.
void WriteProvenance(const std::string& dir, const std::string& command_line,
                     const std::vector<std::string>& inputs);

}  // namespace campelo
