#include "core/thinning.h"

#include <array>

namespace campelo {
namespace {

// For each 8-neighbourhood code (bit k = neighbour p(k+2), clockwise from north: p2 = N,
// p3 = NE, p4 = E, p5 = SE, p6 = S, p7 = SW, p8 = W, p9 = NW), whether sub-iteration `pass`
// deletes the centre: one 0→1 transition around it, 2 to 6 set neighbours, and the pass's two
// products zero.
std::array<bool, 256> DeletionTable(int pass) {
  std::array<bool, 256> table{};
  for (int code = 0; code < 256; ++code) {
    int p[10];
    for (int k = 0; k < 8; ++k) p[k + 2] = (code >> k) & 1;
    int transitions = 0, set = 0;
    for (int k = 2; k <= 9; ++k) {
      transitions += p[k] == 0 && p[k == 9 ? 2 : k + 1] == 1;
      set += p[k];
    }
    const int m1 = pass == 0 ? p[2] * p[4] * p[6] : p[2] * p[4] * p[8];
    const int m2 = pass == 0 ? p[4] * p[6] * p[8] : p[2] * p[6] * p[8];
    table[code] = transitions == 1 && set >= 2 && set <= 6 && m1 == 0 && m2 == 0;
  }
  return table;
}

// One sub-iteration: marks from the unchanged image, then deletes. Returns whether any changed.
bool Pass(const std::array<bool, 256>& table, cv::Mat* image, std::vector<cv::Point>* marked) {
  marked->clear();
  const cv::Mat& img = *image;
  for (int y = 1; y + 1 < img.rows; ++y) {
    const uchar *up = img.ptr<uchar>(y - 1), *row = img.ptr<uchar>(y),
                *down = img.ptr<uchar>(y + 1);
    for (int x = 1; x + 1 < img.cols; ++x) {
      if (!row[x]) continue;
      const int code = up[x] | up[x + 1] << 1 | row[x + 1] << 2 | down[x + 1] << 3 | down[x] << 4 |
                       down[x - 1] << 5 | row[x - 1] << 6 | up[x - 1] << 7;
      if (table[code]) marked->emplace_back(x, y);
    }
  }
  for (const cv::Point& p : *marked) image->at<uchar>(p) = 0;
  return !marked->empty();
}

}  // namespace

cv::Mat ZhangSuenThinning(const cv::Mat& mask) {
  CV_Assert(mask.type() == CV_8UC1);
  static const std::array<bool, 256> kFirst = DeletionTable(0), kSecond = DeletionTable(1);
  cv::Mat image = mask >= 128;
  image /= 255;
  std::vector<cv::Point> marked;
  for (;;) {
    const bool first = Pass(kFirst, &image, &marked);
    const bool second = Pass(kSecond, &image, &marked);
    if (!first && !second) break;
  }
  return image * 255;
}

}  // namespace campelo
