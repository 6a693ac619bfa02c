// UTF-8 validity (RFC 3629): text read from users' files ends up in JSON reports, and JSON
// cannot carry bytes that are not UTF-8. Checking on reading names the file and the line,
// instead of failing later while the report is being written.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace campelo {

// The byte offset of the first byte that does not begin or continue a well-formed UTF-8
// sequence (overlong forms, surrogates and code points above U+10FFFF are invalid), or npos.
size_t FirstInvalidUtf8(std::string_view text);

// Throws InputError "WHAT: ... not UTF-8 ..." naming the line when `text` is not valid UTF-8.
void CheckUtf8(std::string_view text, const std::string& what);

}  // namespace campelo
