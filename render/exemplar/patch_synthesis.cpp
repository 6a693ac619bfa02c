#include "render/exemplar/patch_synthesis.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/error.h"
#include "core/noise.h"

namespace campelo {

bool PatchSynthesisOptions::IsValid(std::string* why) const {
  if (patch_px < 3 || patch_px > 15 || patch_px % 2 == 0) {
    *why = "exemplar.patch_px must be odd, 3 to 15";
    return false;
  }
  if (levels < 0 || levels > 8) {
    *why = "exemplar.levels must be 0 (automatic) to 8";
    return false;
  }
  if (iterations < 1 || iterations > 50 || finest_iterations < 0 || finest_iterations > 50) {
    *why = "exemplar.iterations must be 1 to 50";
    return false;
  }
  if (!(uniformity >= 0 && uniformity <= 100)) {
    *why = "exemplar.uniformity must be 0 to 100";
    return false;
  }
  return true;
}

namespace {

// A fixed stripe count keeps the result independent of the machine's thread count.
constexpr int kStripes = 16;

FeatureImage Halve(const FeatureImage& image) {
  FeatureImage out(std::max(1, image.width / 2), std::max(1, image.height / 2));
  tbb::parallel_for(0, out.height, [&](int y) {
    const int y0 = std::min(2 * y, image.height - 1), y1 = std::min(2 * y + 1, image.height - 1);
    for (int x = 0; x < out.width; ++x) {
      const int x0 = std::min(2 * x, image.width - 1), x1 = std::min(2 * x + 1, image.width - 1);
      float* o = out.At(x, y);
      const float *a = image.At(x0, y0), *b = image.At(x1, y0), *c = image.At(x0, y1),
                  *d = image.At(x1, y1);
      for (int k = 0; k < kFeatureChannels; ++k) o[k] = 0.25f * (a[k] + b[k] + c[k] + d[k]);
    }
  });
  return out;
}

// A 2×2 block keeps its label only when all four pixels share it.
std::vector<uint8_t> HalveLabels(const std::vector<uint8_t>& labels, int w, int h) {
  const int ow = std::max(1, w / 2), oh = std::max(1, h / 2);
  std::vector<uint8_t> out(size_t(ow) * oh);
  for (int y = 0; y < oh; ++y)
    for (int x = 0; x < ow; ++x) {
      const int x0 = std::min(2 * x, w - 1), x1 = std::min(2 * x + 1, w - 1);
      const int y0 = std::min(2 * y, h - 1), y1 = std::min(2 * y + 1, h - 1);
      const uint8_t a = labels[size_t(y0) * w + x0];
      const bool same = a == labels[size_t(y0) * w + x1] && a == labels[size_t(y1) * w + x0] &&
                        a == labels[size_t(y1) * w + x1];
      out[size_t(y) * ow + x] = same ? a : 0;
    }
  return out;
}

// Centres whose whole patch lies in one nonzero label.
std::vector<uint8_t> ValidCentres(const std::vector<uint8_t>& labels, int w, int h, int r) {
  std::vector<uint8_t> valid(size_t(w) * h, 0);
  tbb::parallel_for(r, std::max(r, h - r), [&](int y) {
    for (int x = r; x < w - r; ++x) {
      const uint8_t label = labels[size_t(y) * w + x];
      if (!label) continue;
      bool ok = true;
      for (int dy = -r; dy <= r && ok; ++dy)
        for (int dx = -r; dx <= r && ok; ++dx) ok = labels[size_t(y + dy) * w + x + dx] == label;
      valid[size_t(y) * w + x] = ok;
    }
  });
  return valid;
}

// Sum of squared differences over the patch, stopping once it exceeds `bound`. The source patch
// lies whole inside the source (a valid centre); the target's is clamped at its edges.
inline float PatchDistance(const FeatureImage& s, int sx, int sy, const FeatureImage& t, int tx,
                           int ty, int r, float bound) {
  float sum = 0;
  const bool inside = tx >= r && ty >= r && tx < t.width - r && ty < t.height - r;
  for (int dy = -r; dy <= r; ++dy) {
    const float* a = s.At(sx - r, sy + dy);
    const int y = inside ? ty + dy : std::clamp(ty + dy, 0, t.height - 1);
    if (inside) {
      const float* b = t.At(tx - r, y);
      const int n = (2 * r + 1) * kFeatureChannels;
      float row = 0;
      for (int k = 0; k < n; ++k) {
        const float d = a[k] - b[k];
        row += d * d;
      }
      sum += row;
    } else {
      for (int dx = -r; dx <= r; ++dx) {
        const float* b = t.At(std::clamp(tx + dx, 0, t.width - 1), y);
        const float* aa = a + (dx + r) * kFeatureChannels;
        for (int k = 0; k < kFeatureChannels; ++k) {
          const float d = aa[k] - b[k];
          sum += d * d;
        }
      }
    }
    if (sum > bound) return sum;
  }
  return sum;
}

// A stripe's own changes to the occupancy in one sweep: a few per target pixel of the stripe,
// against a source of millions of pixels, so an open-addressing table (linear probing, sized
// for the stripe) instead of a dense array per stripe, which cost 16 source-sized arrays to
// clear and merge every sweep.
class SparseDelta {
 public:
  explicit SparseDelta(size_t max_entries) {
    size_t n = 16;
    while (n < 2 * max_entries) n *= 2;
    keys_.assign(n, kEmpty), values_.assign(n, 0), mask_ = n - 1;
  }
  int32_t Get(uint32_t key) const {
    for (size_t i = Hash(key);; i = (i + 1) & mask_) {
      if (keys_[i] == key) return values_[i];
      if (keys_[i] == kEmpty) return 0;
    }
  }
  void Add(uint32_t key, int32_t v) {
    for (size_t i = Hash(key);; i = (i + 1) & mask_) {
      if (keys_[i] == key) {
        values_[i] += v;
        return;
      }
      if (keys_[i] == kEmpty) {
        keys_[i] = key, values_[i] = v;
        return;
      }
    }
  }
  template <typename F>
  void ForEach(F f) const {
    for (size_t i = 0; i < keys_.size(); ++i)
      if (keys_[i] != kEmpty && values_[i]) f(keys_[i], values_[i]);
  }

 private:
  static constexpr uint32_t kEmpty = 0xffffffffu;
  size_t Hash(uint32_t key) const { return (key * 0x9e3779b1u) & mask_; }
  std::vector<uint32_t> keys_;
  std::vector<int32_t> values_;
  size_t mask_ = 0;
};

struct Rng {
  uint32_t state;
  uint32_t Next() {  // xorshift32
    state ^= state << 13, state ^= state >> 17, state ^= state << 5;
    return state;
  }
  int Uniform(int lo, int hi) { return lo + int(Next() % uint32_t(hi - lo + 1)); }
};

class Level {
 public:
  // `keys` (one per source pixel, below `key_count`) names what a pixel's occupancy is counted
  // as: itself, or the pixel of the picture it shows when the source holds turned copies.
  Level(const FeatureImage& source, const std::vector<uint8_t>& valid,
        const std::vector<uint32_t>& keys, size_t key_count, FeatureImage* target,
        NearestField* field, int r, float uniformity, uint32_t seed)
      : s_(source),
        valid_(valid),
        keys_(keys),
        key_count_(key_count),
        t_(*target),
        f_(*field),
        r_(r),
        uniformity_(uniformity),
        seed_(seed) {
    std::vector<uint8_t> seen(key_count, 0);
    size_t distinct = 0;
    for (size_t i = 0; i < valid.size(); ++i)
      if (valid[i]) {
        centres_.push_back(int32_t(i));
        distinct += !seen[keys[i]], seen[keys[i]] = 1;
      }
    if (centres_.empty()) throw InputError("the exemplar has no region a patch fits in");
    expected_ = double(t_.width) * t_.height / distinct;
  }

  // Target pixels whose centre maps to each key.
  std::vector<uint32_t> Occupancy() const {
    std::vector<uint32_t> counts(key_count_, 0);
    for (size_t i = 0; i < f_.x.size(); ++i) ++counts[Key(f_.x[i], f_.y[i])];
    return counts;
  }
  uint32_t Key(int sx, int sy) const { return keys_[size_t(sy) * s_.width + sx]; }

  const std::vector<int32_t>& Centres() const { return centres_; }

  bool Valid(int x, int y) const {
    return x >= 0 && y >= 0 && x < s_.width && y < s_.height && valid_[size_t(y) * s_.width + x];
  }

  // One PatchMatch sweep: propagation and random search for every target pixel.
  void Sweep(int iteration, std::vector<uint32_t>* usage) {
    const NearestField frozen = f_;
    const std::vector<uint32_t> counts = *usage;
    // The mean distance of the field as it stands, the penalty's unit.
    double total = 0;
    {
      std::vector<double> rows(t_.height, 0.0);
      tbb::parallel_for(0, t_.height, [&](int y) {
        double sum = 0;
        for (int x = 0; x < t_.width; ++x) {
          const size_t i = size_t(y) * t_.width + x;
          sum += PatchDistance(s_, f_.x[i], f_.y[i], t_, x, y, r_,
                               std::numeric_limits<float>::infinity());
        }
        rows[y] = sum;
      });
      for (double v : rows) total += v;
    }
    const float unit = float(total / (double(t_.width) * t_.height) + 1e-6);
    const float per_use = uniformity_ * unit / float(std::max(1.0, expected_));
    const bool forward = iteration % 2 == 0;
    const int rows_per_stripe = (t_.height + kStripes - 1) / kStripes;
    std::vector<SparseDelta> deltas;
    for (int stripe = 0; stripe < kStripes; ++stripe)
      deltas.emplace_back(2 * size_t(rows_per_stripe) * t_.width);
    tbb::parallel_for(0, kStripes, [&](int stripe) {
      const int y_begin = stripe * rows_per_stripe;
      const int y_end = std::min(t_.height, y_begin + rows_per_stripe);
      if (y_begin >= y_end) return;
      SparseDelta& delta = deltas[stripe];
      // The other stripes choose at the same time from the same frozen counts; each stripe's own
      // changes stand for all of theirs, so that they do not all pile onto one free patch.
      auto occupancy = [&](int sx, int sy) {
        const uint32_t j = Key(sx, sy);
        return std::max(0.0f, float(int64_t(counts[j]) + int64_t(kStripes) * delta.Get(j)));
      };
      auto field_at = [&](int x, int y, int32_t* fx, int32_t* fy) {
        const NearestField& from = (y >= y_begin && y < y_end) ? f_ : frozen;
        const size_t i = size_t(y) * t_.width + x;
        *fx = from.x[i], *fy = from.y[i];
      };
      const int step = forward ? 1 : -1;
      for (int yy = 0; yy < y_end - y_begin; ++yy) {
        const int y = forward ? y_begin + yy : y_end - 1 - yy;
        Rng rng{HashWords(seed_, uint32_t(y * 7919 + iteration), 0x9e3779b9u) | 1u};
        for (int xx = 0; xx < t_.width; ++xx) {
          const int x = forward ? xx : t_.width - 1 - xx;
          const size_t i = size_t(y) * t_.width + x;
          int bx = f_.x[i], by = f_.y[i];
          float best =
              PatchDistance(s_, bx, by, t_, x, y, r_, std::numeric_limits<float>::infinity()) +
              per_use * std::max(0.0f, occupancy(bx, by) - 1);
          const int ox = bx, oy = by;
          auto consider = [&](int cx, int cy) {
            if ((cx == bx && cy == by) || !Valid(cx, cy)) return;
            const float penalty = per_use * occupancy(cx, cy);
            if (penalty >= best) return;
            const float d = PatchDistance(s_, cx, cy, t_, x, y, r_, best - penalty);
            if (d + penalty < best) best = d + penalty, bx = cx, by = cy;
          };
          // Propagation: the neighbours already visited this sweep.
          const int nx = x - step, ny = y - step;
          int32_t fx, fy;
          if (nx >= 0 && nx < t_.width) {
            field_at(nx, y, &fx, &fy);
            consider(fx + step, fy);
          }
          if (ny >= 0 && ny < t_.height) {
            field_at(x, ny, &fx, &fy);
            consider(fx, fy + step);
          }
          // Random search in windows halving about the best.
          for (int radius = std::max(s_.width, s_.height); radius >= 1; radius /= 2)
            consider(std::clamp(bx + rng.Uniform(-radius, radius), 0, s_.width - 1),
                     std::clamp(by + rng.Uniform(-radius, radius), 0, s_.height - 1));
          if (bx != ox || by != oy) {
            delta.Add(Key(ox, oy), -1);
            delta.Add(Key(bx, by), 1);
            f_.x[i] = bx, f_.y[i] = by;
          }
        }
      }
    });
    for (const SparseDelta& delta : deltas)
      delta.ForEach(
          [&](uint32_t j, int32_t v) { (*usage)[j] = uint32_t(int64_t((*usage)[j]) + v); });
  }

 private:
  const FeatureImage& s_;
  const std::vector<uint8_t>& valid_;
  const std::vector<uint32_t>& keys_;
  size_t key_count_;
  FeatureImage& t_;
  NearestField& f_;
  int r_;
  float uniformity_;
  uint32_t seed_;
  std::vector<int32_t> centres_;
  double expected_ = 1;
};

// What each source pixel's occupancy counts as, at a level whose pixels are 2^level of the
// finest: the picture pixel it shows, at this level's resolution, or itself.
std::vector<uint32_t> OccupancyKeys(const std::vector<int32_t>* shown, int finest_width, int width,
                                    int height, int level, size_t* key_count) {
  const size_t n = size_t(width) * height;
  std::vector<uint32_t> keys(n);
  if (!shown) {
    std::iota(keys.begin(), keys.end(), 0u);
    *key_count = n;
    return keys;
  }
  std::vector<int32_t> sx(n, -1), sy(n, -1);
  int32_t stride = 0, rows = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const size_t fine = size_t(y << level) * finest_width + size_t(x << level);
      const int32_t ox = (*shown)[2 * fine], oy = (*shown)[2 * fine + 1];
      if (ox < 0 || oy < 0) continue;
      const size_t i = size_t(y) * width + x;
      sx[i] = ox >> level, sy[i] = oy >> level;
      stride = std::max(stride, sx[i] + 1), rows = std::max(rows, sy[i] + 1);
    }
  const size_t shown_keys = size_t(stride) * rows;
  for (size_t i = 0; i < n; ++i)
    keys[i] = sx[i] >= 0 ? uint32_t(size_t(sy[i]) * stride + sx[i]) : uint32_t(shown_keys + i);
  *key_count = shown_keys + n;
  return keys;
}

}  // namespace

void VoteStyle(const FeatureImage& source, const NearestField& field, int patch_px,
               FeatureImage* target) {
  const int r = patch_px / 2;
  tbb::parallel_for(0, target->height, [&](int y) {
    for (int x = 0; x < target->width; ++x) {
      float sum[kStyleChannels] = {0, 0, 0};
      int n = 0;
      for (int dy = -r; dy <= r; ++dy) {
        const int qy = y - dy;
        if (qy < 0 || qy >= target->height) continue;
        for (int dx = -r; dx <= r; ++dx) {
          const int qx = x - dx;
          if (qx < 0 || qx >= target->width) continue;
          const size_t i = size_t(qy) * target->width + qx;
          const float* s = source.At(field.x[i] + dx, field.y[i] + dy);
          for (int c = 0; c < kStyleChannels; ++c) sum[c] += s[c];
          ++n;
        }
      }
      float* t = target->At(x, y);
      for (int c = 0; c < kStyleChannels; ++c) t[c] = sum[c] / float(n);
    }
  });
}

PatchSynthesisResult SynthesizePatches(const FeatureImage& source,
                                       const std::vector<uint8_t>& source_labels,
                                       const FeatureImage& target,
                                       const PatchSynthesisOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  if (options.shown && options.shown->size() != 2 * source.data.size() / kFeatureChannels)
    throw InputError("patch synthesis: `shown` must hold two entries per source pixel");
  const int r = options.patch_px / 2;
  int levels = options.initial ? 1 : options.levels;
  if (levels == 0) {
    const int short_side = std::min({source.width, source.height, target.width, target.height});
    levels = 1;
    while (levels < 6 && (short_side >> levels) >= 32) ++levels;
  }
  std::vector<FeatureImage> sources{source}, targets{target};
  std::vector<std::vector<uint8_t>> labels{source_labels};
  for (int l = 1; l < levels; ++l) {
    const FeatureImage& s = sources.back();
    if (std::min(s.width, s.height) < 2 * options.patch_px ||
        std::min(targets.back().width, targets.back().height) < 2 * options.patch_px)
      break;
    labels.push_back(HalveLabels(labels.back(), s.width, s.height));
    sources.push_back(Halve(s));
    targets.push_back(Halve(targets.back()));
  }
  levels = int(sources.size());

  PatchSynthesisResult result;
  result.levels = levels;
  NearestField field;
  for (int l = levels - 1; l >= 0; --l) {
    const FeatureImage& s = sources[l];
    FeatureImage& t = targets[l];
    const std::vector<uint8_t> valid = ValidCentres(labels[l], s.width, s.height, r);
    size_t key_count = 0;
    const std::vector<uint32_t> keys =
        OccupancyKeys(options.shown, source.width, s.width, s.height, l, &key_count);
    NearestField next;
    next.Reset(t.width, t.height);
    Level level(s, valid, keys, key_count, &t, &next, r, options.uniformity,
                HashWords(options.seed, uint32_t(l), 0x51ed27u));
    const std::vector<int32_t>& centres = level.Centres();
    for (int y = 0; y < t.height; ++y)
      for (int x = 0; x < t.width; ++x) {
        const size_t i = size_t(y) * t.width + x;
        int32_t sx = -1, sy = -1;
        if (options.initial && options.initial->width == t.width &&
            options.initial->height == t.height) {
          sx = options.initial->x[i], sy = options.initial->y[i];
        } else if (l < levels - 1) {  // the coarser field, doubled
          const int px = std::min(x / 2, field.width - 1), py = std::min(y / 2, field.height - 1);
          const size_t j = size_t(py) * field.width + px;
          sx = 2 * field.x[j] + (x - 2 * px), sy = 2 * field.y[j] + (y - 2 * py);
          if (!level.Valid(sx, sy)) sx = 2 * field.x[j], sy = 2 * field.y[j];
        }
        if (!level.Valid(sx, sy)) {
          const int32_t c =
              centres[HashWords(options.seed, uint32_t(i), uint32_t(l)) % uint32_t(centres.size())];
          sx = c % s.width, sy = c / s.width;
        }
        next.x[i] = sx, next.y[i] = sy;
      }
    VoteStyle(s, next, options.patch_px, &t);
    std::vector<uint32_t> usage = level.Occupancy();
    const int rounds =
        l == 0 && options.finest_iterations ? options.finest_iterations : options.iterations;
    for (int it = 0; it < rounds; ++it) {
      level.Sweep(it, &usage);
      VoteStyle(s, next, options.patch_px, &t);
    }
    field = std::move(next);
  }
  result.target = std::move(targets[0]);
  result.field = std::move(field);
  double total = 0;
  for (int y = 0; y < result.target.height; ++y)
    for (int x = 0; x < result.target.width; ++x) {
      const size_t i = size_t(y) * result.target.width + x;
      total += PatchDistance(source, result.field.x[i], result.field.y[i], result.target, x, y, r,
                             std::numeric_limits<float>::infinity());
    }
  result.mean_distance = total / (double(result.target.width) * result.target.height *
                                  options.patch_px * options.patch_px * kFeatureChannels);
  return result;
}

size_t LargestCopiedChunk(const NearestField& field, const std::vector<uint8_t>& counted) {
  const int w = field.width, h = field.height;
  std::vector<uint8_t> seen(size_t(w) * h, 0);
  std::vector<int32_t> stack;
  size_t largest = 0;
  auto in = [&](size_t i) { return counted.empty() || counted[i]; };
  for (size_t start = 0; start < seen.size(); ++start) {
    if (seen[start] || !in(start)) continue;
    const int sx = int(start % w), sy = int(start / w);
    const int ox = field.x[start] - sx, oy = field.y[start] - sy;
    size_t size = 0;
    seen[start] = 1;
    stack.assign(1, int32_t(start));
    while (!stack.empty()) {
      const int32_t i = stack.back();
      stack.pop_back();
      ++size;
      const int x = i % w, y = i / w;
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) continue;
        const size_t j = size_t(ny[k]) * w + nx[k];
        if (seen[j] || !in(j) || field.x[j] - nx[k] != ox || field.y[j] - ny[k] != oy) continue;
        seen[j] = 1;
        stack.push_back(int32_t(j));
      }
    }
    largest = std::max(largest, size);
  }
  return largest;
}

}  // namespace campelo
