// Process memory as the kernel counts it (Linux /proc/self/status), for the benchmark's
// per-stage peaks: pbrt-v4's stats, reduced to what a 2-core machine can measure honestly.
#pragma once

#include <cstddef>

namespace campelo {

// Resident set now, and its high-water mark since the start or the last ResetPeakRss(); bytes,
// 0 where /proc is not readable.
size_t CurrentRssBytes();
size_t PeakRssBytes();
// Sets the high-water mark back to the current resident set (writes 5 to /proc/self/clear_refs),
// so that the next PeakRssBytes() is the peak of what follows. False where the kernel refuses.
bool ResetPeakRss();

}  // namespace campelo
