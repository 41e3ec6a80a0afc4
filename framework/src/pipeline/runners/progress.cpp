#include "orfield/pipeline/runners/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace orfield::pipeline {

Progress::Progress(std::string label, std::int64_t total, bool enabled, double log_every_s)
    : label_(std::move(label)),
      total_(total),
      enabled_(enabled),
      tty_(isatty(fileno(stderr)) != 0),
      log_every_s_(log_every_s),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

std::string Progress::format(const std::string& label, std::int64_t done, std::int64_t total,
                             double rate, int width) {
  std::string out;
  if (total > 0) {
    const int filled = static_cast<int>(width * std::min<double>(1.0, double(done) / total));
    out = "[" + std::string(filled, '#') + std::string(width - filled, '.') + "] ";
  }
  out += std::to_string(done) + (total > 0 ? "/" + std::to_string(total) : "") + " " + label;
  char buf[96];
  std::snprintf(buf, sizeof buf, " %.1f/s", rate);
  out += buf;
  if (total > 0 && rate > 0.0 && done < total) {
    const long eta = static_cast<long>((total - done) / rate + 0.5);
    std::snprintf(buf, sizeof buf, " ETA %ld:%02ld", eta / 60, eta % 60);
    out += buf;
  }
  return out;
}

void Progress::update(std::int64_t done, std::int64_t skipped) {
  done_ = done;
  skipped_ = skipped;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (since < (tty_ ? 0.2 : log_every_s_)) return;
  last_print_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0.0 ? double(done_ - skipped_) / elapsed : 0.0;
  const std::string line = format(label_, done_, total_, rate);
  std::fprintf(stderr, tty_ ? "\r%s\033[K" : "%s\n", line.c_str());
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0.0 ? double(done_ - skipped_) / elapsed : 0.0;
  std::fprintf(stderr, tty_ ? "\r%s\033[K\n" : "%s\n",
               format(label_, done_, total_ > 0 ? done_ : total_, rate).c_str());
  std::fflush(stderr);
}

}  // namespace orfield::pipeline
