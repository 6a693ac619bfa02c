// Whether a JPEG file is whole: its marker segments walked from SOI to EOI (ITU-T T.81 Annex B;
// entropy-coded data runs to the next marker that is not a stuffed 0xFF00 or a restart RSTn).
// libjpeg only warns on a file cut short ("Premature end of JPEG file") and fills the missing
// rows with grey, which a scan's profile would then read as paper: a cut file is bad input.
#pragma once

#include <string_view>

namespace campelo {

// True for bytes that begin as a JPEG (FF D8 FF).
bool LooksLikeJpeg(std::string_view bytes);
// True when the walk reaches an EOI marker inside `bytes` (what follows it is not looked at:
// cameras and editors append data).
bool JpegReachesItsEnd(std::string_view bytes);

}  // namespace campelo
