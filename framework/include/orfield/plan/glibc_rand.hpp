// glibc's rand() as a value: the additive feedback generator of glibc's random(3) (TYPE_3,
// degree 31) that std::srand/std::rand use on Debian. The authors' Field-RRT* reseeds it with
// std::srand(0) before every plan (method-reference §5.2), so every frame sees one sequence;
// this class replays that sequence without touching the process-wide generator.
#pragma once

#include <array>
#include <cstdint>

namespace orfield::plan {

class GlibcRand {
 public:
  static constexpr std::int32_t kRandMax = 2147483647;  // RAND_MAX on glibc

  // As std::srand(seed): glibc treats seed 0 as 1.
  explicit GlibcRand(std::uint32_t seed = 0) {
    std::array<std::int32_t, 34> r{};
    r[0] = static_cast<std::int32_t>(seed == 0 ? 1 : seed);
    for (int i = 1; i < 31; ++i) {
      // 16807 * r[i-1] mod (2^31 - 1), Schrage's method as in glibc.
      const std::int64_t hi = r[i - 1] / 127773, lo = r[i - 1] % 127773;
      std::int64_t word = 16807 * lo - 2836 * hi;
      if (word < 0) word += 2147483647;
      r[i] = static_cast<std::int32_t>(word);
    }
    for (int i = 31; i < 34; ++i) r[i] = r[i - 31];
    for (int i = 0; i < 34; ++i) state_[i] = static_cast<std::uint32_t>(r[i]);
    next_ = 34;
    for (int i = 0; i < 310; ++i) step();  // glibc discards the first 310 outputs
  }

  // As std::rand(): uniform in [0, kRandMax].
  std::int32_t operator()() { return static_cast<std::int32_t>(step() >> 1); }

  // rand() / RAND_MAX, the authors' uniform draw in [0, 1].
  double uniform01() { return static_cast<double>((*this)()) / kRandMax; }

 private:
  // r[i] = r[i-3] + r[i-31] (mod 2^32), kept in a ring of the last 34 values.
  std::uint32_t step() {
    const std::uint32_t v = state_[(next_ - 31) % 34] + state_[(next_ - 3) % 34];
    state_[next_ % 34] = v;
    ++next_;
    return v;
  }

  std::array<std::uint32_t, 34> state_{};
  std::uint64_t next_ = 0;
};

}  // namespace orfield::plan
