// The method palette: a fixed list, then golden-ratio hues checked against every earlier colour.
#include "orfield/observe/picture_palette.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>

namespace orfield::observe {

namespace {

// Sasha Trubetskoy's "20 distinct colours" without the greys, black, white and the palest.
constexpr std::array<Rgb, 12> kFixed = {{{230, 25, 75},
                                         {60, 180, 75},
                                         {0, 130, 200},
                                         {245, 130, 48},
                                         {145, 30, 180},
                                         {70, 240, 240},
                                         {240, 50, 230},
                                         {210, 245, 60},
                                         {250, 190, 212},
                                         {0, 128, 128},
                                         {170, 110, 40},
                                         {128, 0, 0}}};

constexpr double kGolden = 0.618033988749895;
constexpr std::array<double, 3> kSaturation = {0.95, 0.6, 0.8};
constexpr std::array<double, 3> kValue = {0.95, 0.65, 0.45};
constexpr int kTriesPerStage = 4000;  // candidates tried before the distance is relaxed

Rgb hsvToRgb(double h, double s, double v) {
  const double i = std::floor(h * 6.0);
  const double f = h * 6.0 - i;
  const double p = v * (1 - s), q = v * (1 - f * s), t = v * (1 - (1 - f) * s);
  double r = v, g = t, b = p;
  switch (static_cast<int>(i) % 6) {
    case 1:
      r = q, g = v, b = p;
      break;
    case 2:
      r = p, g = v, b = t;
      break;
    case 3:
      r = p, g = q, b = v;
      break;
    case 4:
      r = t, g = p, b = v;
      break;
    case 5:
      r = v, g = p, b = q;
      break;
    default:
      break;
  }
  const auto byte = [](double x) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(x, 0.0, 1.0) * 255.0));
  };
  return {byte(r), byte(g), byte(b)};
}

// Candidate k of the generated part.
Rgb candidate(long k) {
  const double h = std::fmod(0.05 + static_cast<double>(k) * kGolden, 1.0);
  return hsvToRgb(h, kSaturation[static_cast<std::size_t>(k % 3)],
                  kValue[static_cast<std::size_t>((k / 3) % 3)]);
}

bool farEnough(Rgb c, const std::vector<Rgb>& taken, double min_distance) {
  const auto far = [&](Rgb o) { return colourDistance(c, o) >= min_distance; };
  return std::all_of(taken.begin(), taken.end(), far) &&
         std::all_of(reservedColours().begin(), reservedColours().end(), far);
}

// The first colour, counting up through all 2^24, that is neither taken nor reserved.
Rgb unusedColour(const std::vector<Rgb>& taken) {
  for (std::uint32_t n = 1;; ++n) {
    const Rgb c = {static_cast<std::uint8_t>(n >> 16), static_cast<std::uint8_t>(n >> 8),
                   static_cast<std::uint8_t>(n)};
    if (farEnough(c, taken, 0.5)) return c;
  }
}

std::vector<Rgb> generate(std::size_t count) {
  std::vector<Rgb> out(kFixed.begin(), kFixed.begin() + std::min(count, kFixed.size()));
  double min_distance = kPaletteMinDistance;
  long k = 0;
  int tries = 0;
  while (out.size() < count) {
    const Rgb c = candidate(k++);
    if (farEnough(c, out, min_distance)) {
      out.push_back(c);
      tries = 0;
    } else if (++tries >= kTriesPerStage) {
      if (min_distance <= 0.5) {
        out.push_back(unusedColour(out));  // every generated colour is taken
      } else {
        min_distance = std::max(0.5, 0.5 * min_distance);  // at the end only "not equal"
      }
      tries = 0;
    }
  }
  return out;
}

}  // namespace

double colourDistance(Rgb a, Rgb b) {
  const double rm = 0.5 * (a[0] + b[0]);
  const double dr = a[0] - b[0], dg = a[1] - b[1], db = a[2] - b[2];
  return std::sqrt((2.0 + rm / 256.0) * dr * dr + 4.0 * dg * dg +
                   (2.0 + (255.0 - rm) / 256.0) * db * db);
}

const std::vector<Rgb>& reservedColours() {
  static const std::vector<Rgb> reserved = {
      {0, 0, 0}, {255, 255, 255}, {128, 128, 128}, {150, 150, 150}};
  return reserved;
}

std::vector<Rgb> methodPalette(std::size_t count) { return generate(count); }

Rgb paletteColour(std::size_t index) {
  static std::mutex mutex;
  static std::vector<Rgb> cache;
  std::lock_guard<std::mutex> lock(mutex);
  if (index >= cache.size()) cache = generate(std::max<std::size_t>(2 * index + 1, 64));
  return cache[index];
}

}  // namespace orfield::observe
