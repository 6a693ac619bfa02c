#include "core/jpeg_markers.h"

#include <cstdint>
#include <cstring>

namespace campelo {

bool LooksLikeJpeg(std::string_view b) {
  return b.size() >= 3 && uint8_t(b[0]) == 0xFF && uint8_t(b[1]) == 0xD8 && uint8_t(b[2]) == 0xFF;
}

bool JpegReachesItsEnd(std::string_view b) {
  if (!LooksLikeJpeg(b)) return false;
  size_t at = 2;  // after SOI
  const size_t n = b.size();
  auto byte = [&](size_t i) { return uint8_t(b[i]); };
  while (at + 1 < n) {
    if (byte(at) != 0xFF) return false;  // not on a marker: the structure is broken
    uint8_t marker = byte(at + 1);
    while (marker == 0xFF && at + 2 < n) marker = byte(++at + 1);  // fill bytes
    at += 2;
    if (marker == 0xD9) return true;                                     // EOI
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;  // TEM, RSTn: no length
    if (at + 1 >= n) return false;
    const size_t length = size_t(byte(at)) << 8 | byte(at + 1);
    if (length < 2 || at + length > n) return false;
    at += length;
    if (marker != 0xDA) continue;  // SOS: entropy-coded data follows, up to the next marker
    for (;;) {
      const void* ff = std::memchr(b.data() + at, 0xFF, n - at);
      if (!ff) return false;
      at = size_t(static_cast<const char*>(ff) - b.data());
      if (at + 1 >= n) return false;
      const uint8_t next = byte(at + 1);
      if (next == 0x00 || (next >= 0xD0 && next <= 0xD7)) {
        at += 2;  // a stuffed 0xFF or a restart marker inside the scan
        continue;
      }
      if (next == 0xFF) {
        ++at;  // fill byte before a marker
        continue;
      }
      break;  // the marker that ends the scan
    }
  }
  return false;
}

}  // namespace campelo
