// What a report folder records about how it was made (for notebooks_export/ and for anyone
// re-running an analysis): the campelo version, the command line, and each input's SHA-256.
#pragma once

#include <string>
#include <vector>

#include "core/version.h"

namespace campelo {

// SHA-256 of a file's bytes, lower-case hex. Throws InputError when unreadable.
std::string Sha256OfFile(const std::string& path);
std::string Sha256(const std::string& bytes);

// Writes DIR/provenance.json atomically.
void WriteProvenance(const std::string& dir, const std::string& command_line,
                     const std::vector<std::string>& inputs);

}  // namespace campelo
