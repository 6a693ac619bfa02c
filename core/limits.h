// The resource limits every reader and writer checks before it allocates from what an input
// claims (an image header's size, a plot's extent, a resampling count): exceeding one is bad
// input naming the limit and the flag that raises it. One process-wide set, raised from the
// command line (`campelo --max-image-mpx N …`) or by a library user.
#pragma once

#include <cstddef>
#include <string>

namespace campelo {

struct Limits {
  // An image's width × height, in millions of pixels: 150 Mpx (a 12000 × 12500 scan) holds
  // 1.8 GB as float RGB.
  double max_image_mpx = 150.0;
  // A render's width × height, in millions of pixels. An untiled frame holds about 180 bytes a
  // pixel of passes (G-buffer, shading, lines, media, the sheet): 36 Mpx (6000²) is about 6.5 GB.
  double max_render_mpx = 36.0;
  // A mesh's triangles, in millions, counted before they are built (a glTF scene graph can
  // instance a 12-triangle cube 10^9 times from 765 bytes): 100 M triangles hold about 10 GB
  // with their BVH.
  double max_mesh_mtri = 100.0;
  // A report figure's width and height in pixels.
  int max_plot_px = 8192;
  // Resamplings of a bootstrap.
  int max_bootstrap = 1000000;
};

const Limits& CurrentLimits();
void SetLimits(const Limits& limits);

// Throws InputError naming `source` when width × height exceeds max_image_mpx (or a side is
// not positive).
void CheckImageSize(const std::string& source, long long width, long long height);
// Throws InputError naming `source` when `triangles` exceeds max_mesh_mtri million.
void CheckTriangleCount(const std::string& source, double triangles);
// What a header claims in bytes, before anything is allocated: the decoded floats within the
// pixel limit's worth of RGBA (so 16 channels do not pass as 1), and no more raw bytes than
// 4096 times the file's size: past any real compression (deflate stops at 1032:1, LZW at about
// 2730:1), so only a cut or forged file claims it. file_bytes 0: unknown, not checked.
void CheckImageBytes(const std::string& source, long long width, long long height, int channels,
                     unsigned long long file_bytes);

}  // namespace campelo
