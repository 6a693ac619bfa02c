// SHA-256 digests (FIPS 180-4) of files and strings, through OpenSSL's EVP interface: the
// fingerprints a batch index keeps of its inputs and outputs, so a resumed run can tell an
// unchanged job from a changed one.
#pragma once

#include <string>

namespace campelo {

// Lower-case hex, 64 characters.
std::string Sha256Hex(const std::string& bytes);
// The file read in blocks (any size); throws InputError naming a file that cannot be read.
std::string FileSha256Hex(const std::string& path);
// Whether two secrets (tokens, their digests) are equal, in time that depends on their lengths
// only, not on where they first differ (OpenSSL's CRYPTO_memcmp): a server comparing a token
// byte by byte tells a timing attacker how much of a guess was right.
bool SecretsEqual(const std::string& a, const std::string& b);

}  // namespace campelo
