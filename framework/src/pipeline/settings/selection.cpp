#include "orfield/pipeline/settings/selection.hpp"

#include <set>
#include <stdexcept>

namespace orfield::pipeline {
namespace {

core::Expected<std::int64_t> parseInt(const std::string& text, const std::string& what) {
  try {
    std::size_t used = 0;
    const long long v = std::stoll(text, &used);
    if (used != text.size()) throw std::invalid_argument(text);
    return static_cast<std::int64_t>(v);
  } catch (const std::exception&) {
    return core::invalidArgument(what + ": '" + text + "' is not an integer");
  }
}

std::vector<std::string> splitColons(const std::string& text) {
  std::vector<std::string> parts(1);
  for (char c : text) {
    if (c == ':')
      parts.emplace_back();
    else
      parts.back() += c;
  }
  return parts;
}

std::string methodList(const Pairs& pairs) {
  std::string known;
  for (const auto& [f, p] : pairs)
    known += (known.empty() ? "" : ", ") + config::Experiment::methodName(f, p);
  return known;
}

}  // namespace

bool FrameSelection::contains(std::int64_t index) const {
  if (index < begin || (end >= 0 && index >= end)) return false;
  return (index - begin) % step == 0;
}

core::Expected<FrameSelection> FrameSelection::parse(const std::string& text) {
  FrameSelection s;
  const std::vector<std::string> parts = splitColons(text);
  if (parts.size() > 3) return core::invalidArgument("--frames '" + text + "': expected A:B:STEP");
  if (parts.size() == 1) {  // N: the first N frames, as 0:N
    auto n = parseInt(text, "--frames '" + text + "'");
    if (!n) return n.status();
    if (n.value() < 1) {
      return core::invalidArgument("--frames '" + text +
                                   "': a single number N is the first N frames (0:N) and must be "
                                   ">= 1");
    }
    s.end = n.value();
    return s;
  }
  auto read = [&](std::size_t i, std::int64_t* out) -> core::Status {
    if (i >= parts.size() || parts[i].empty()) return core::Status::ok();
    auto v = parseInt(parts[i], "--frames '" + text + "'");
    if (!v) return v.status();
    *out = v.value();
    return core::Status::ok();
  };
  ORFIELD_RETURN_IF_ERROR(read(0, &s.begin));
  ORFIELD_RETURN_IF_ERROR(read(1, &s.end));
  ORFIELD_RETURN_IF_ERROR(read(2, &s.step));
  if (s.begin < 0) return core::invalidArgument("--frames '" + text + "': A must be >= 0");
  if (s.step < 1) return core::invalidArgument("--frames '" + text + "': STEP must be >= 1");
  if (s.end >= 0 && s.end <= s.begin && parts.size() > 1 && !parts[1].empty())
    return core::invalidArgument("--frames '" + text + "': B must be greater than A");
  return s;
}

core::Expected<Shard> Shard::parse(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos)
    return core::invalidArgument("--shard '" + text + "': expected I/N");
  auto i = parseInt(text.substr(0, slash), "--shard");
  auto n = parseInt(text.substr(slash + 1), "--shard");
  if (!i) return i.status();
  if (!n) return n.status();
  if (n.value() < 1 || i.value() < 0 || i.value() >= n.value())
    return core::invalidArgument("--shard '" + text + "': need 0 <= I < N");
  return Shard{static_cast<int>(i.value()), static_cast<int>(n.value())};
}

bool ShardedFrames::take(std::int64_t index) {
  return frames_.contains(index) && shard_.owns(selected_++);
}

std::int64_t ShardedFrames::expectedCount(std::int64_t total) const {
  if (total < 0) return -1;
  std::int64_t selected = 0;
  for (std::int64_t i = 0; i < total; ++i) selected += frames_.contains(i) ? 1 : 0;
  return (selected + shard_.count - 1 - shard_.index) / shard_.count;
}

core::Expected<Pairs> selectPairs(const config::Experiment& experiment,
                                  const std::vector<std::string>& only) {
  if (experiment.ablation.empty()) {
    return core::invalidArgument(experiment.file.string() +
                                 ": the ablation has no pairs (no fields or no planners)");
  }
  if (only.empty()) return experiment.ablation;
  Pairs out;
  std::set<std::string> used;
  for (const auto& pair : experiment.ablation) {
    const std::string method = config::Experiment::methodName(pair.first, pair.second);
    for (const std::string& o : only) {
      if (o == pair.first || o == pair.second || o == method) {
        out.push_back(pair);
        used.insert(o);
        break;
      }
    }
  }
  for (const std::string& o : only) {
    if (!used.count(o)) {
      return core::invalidArgument("--only '" + o +
                                   "' matches no field id, planner id or method of the "
                                   "ablation; methods: " +
                                   methodList(experiment.ablation));
    }
  }
  return out;
}

}  // namespace orfield::pipeline
