#include "orfield/pipeline/reports/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "orfield/config/experiment.hpp"
#include "orfield/eval/category.hpp"
#include "orfield/io/atomic_file.hpp"
#include "orfield/pipeline/reports/run_report.hpp"

#include "../records/numbers.hpp"

namespace orfield::pipeline {
namespace {

struct Metric {
  const char* name;
  bool lower_is_better;
  double eval::MetricResult::*value;
};
const Metric kMetrics[] = {{"ADE", true, &eval::MetricResult::ade_m},
                           {"FDE", true, &eval::MetricResult::fde_m},
                           {"HitRate", false, &eval::MetricResult::hit_rate},
                           {"Coverage", false, &eval::MetricResult::coverage}};

struct Mean {
  double sum = 0.0;
  int n = 0;
  void add(double v) {
    sum += v;
    ++n;
  }
  double value() const { return n ? sum / n : std::nan(""); }
};

std::string fmt(double v, int digits = 2) { return fixedOrDash(v, digits); }

std::string methodOf(const RunInfo& info, int pair) {
  return config::Experiment::methodName(info.pairs[pair].first, info.pairs[pair].second);
}

// Means of one metric: row key (sequence or category) -> pair -> mean.
using Table = std::map<std::string, std::map<int, Mean>>;

Table tableOf(const std::vector<ResultRecord>& records, eval::MetricDefinition d, std::size_t k,
              double eval::MetricResult::*value, bool by_category) {
  Table t;
  for (const ResultRecord& r : records) {
    if (r.failed()) continue;
    const eval::MetricResult& m = r.metrics(d)[k];
    if (!m.evaluated || !std::isfinite(m.*value)) continue;  // non-finite: counted in the header
    t[by_category ? r.category : r.sequence][r.pair].add(m.*value);
    t["all"][r.pair].add(m.*value);
  }
  return t;
}

// Best cell of a row (index of the pair), -1 when none.
int bestOf(const std::map<int, Mean>& row, bool lower) {
  int best = -1;
  double bv = 0.0;
  for (const auto& [pair, mean] : row) {
    const double v = mean.value();
    if (!std::isfinite(v)) continue;
    if (best < 0 || (lower ? v < bv - 1e-12 : v > bv + 1e-12)) {
      best = pair;
      bv = v;
    }
  }
  return best;
}

std::vector<std::string> rowKeys(const Table& t) {
  std::vector<std::string> keys;
  for (const auto& [k, _] : t) {
    if (k != "all") keys.push_back(k);
  }
  if (t.count("all")) keys.push_back("all");
  return keys;
}

void markdownTable(std::ostringstream& md, const Table& t, const RunInfo& info, bool lower,
                   const std::string& first_column) {
  md << "| " << first_column << " |";
  for (std::size_t p = 0; p < info.pairs.size(); ++p) md << " " << methodOf(info, int(p)) << " |";
  md << "\n|---|";
  for (std::size_t p = 0; p < info.pairs.size(); ++p) md << "---|";
  md << "\n";
  for (const std::string& key : rowKeys(t)) {
    const auto& row = t.at(key);
    const int best = bestOf(row, lower);
    md << "| " << key << " |";
    for (std::size_t p = 0; p < info.pairs.size(); ++p) {
      auto it = row.find(int(p));
      const std::string v = it == row.end() ? "-" : fmt(it->second.value());
      md << " " << (int(p) == best ? "**" + v + "**" : v) << " |";
    }
    md << "\n";
  }
  md << "\n";
}

std::string texEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '_' || c == '&' || c == '%' || c == '#') out += '\\';
    if (c == '\'') {
      out += "$^\\prime$";
      continue;
    }
    out += c;
  }
  return out;
}

// What the summaries count before any metric: frames, sequences, categories and failures.
struct RowCounts {
  std::set<std::pair<std::string, std::int64_t>> frames;
  std::set<std::string> sequences;
  std::map<int, int> failed;  // by pair
  std::map<int, std::string> first_failure;
  std::map<std::string, std::set<std::pair<std::string, std::int64_t>>> category_frames;
  std::int64_t non_finite = 0;  // rows with a NaN or inf metric, left out of the means
  std::int64_t totalFailed() const {
    std::int64_t n = 0;
    for (const auto& [p, k] : failed) n += k;
    return n;
  }
};

RowCounts countRows(const std::vector<ResultRecord>& records) {
  RowCounts c;
  for (const ResultRecord& r : records) {
    c.frames.insert({r.sequence, r.frame});
    c.sequences.insert(r.sequence);
    c.category_frames[r.category].insert({r.sequence, r.frame});
    if (r.failed()) {
      if (c.failed[r.pair]++ == 0) c.first_failure[r.pair] = r.status + ": " + r.message;
    } else if (r.hasNonFiniteMetric()) {
      ++c.non_finite;
    }
  }
  return c;
}

void summaryHeader(std::ostringstream& md, const RunInfo& info, const RowCounts& counts,
                   std::size_t rows) {
  const std::string dname(eval::metricDefinitionName(info.definition));
  md << "# " << info.name << ": ablation summary\n\n"
     << counts.frames.size() << " frames of " << counts.sequences.size() << " sequence(s), "
     << info.pairs.size() << " methods, " << rows << " rows. Metric definition in the "
     << "tables: `" << (info.metrics_enabled ? dname : std::string("none")) << "`"
     << " (see docs/evaluation.md). Per-row values: results.csv, metrics.jsonl. Times: "
        "timing.md.\n\n";
  for (const std::string& note : info.notes) md << "* " << note << "\n";
  if (!info.notes.empty()) md << "\n";
  const std::int64_t total_failed = counts.totalFailed();
  md << "Failed rows (a plugin or the driver returned an error; no metrics): " << total_failed
     << "\n\n";
  if (counts.non_finite > 0) {
    md << "Rows with a NaN or inf metric (left out of the means): " << counts.non_finite << "\n\n";
  }
  if (total_failed > 0) {
    md << "| method | failed rows | first failure |\n|---|---|---|\n";
    for (const auto& [p, n] : counts.failed)
      md << "| " << methodOf(info, p) << " | " << n << " | " << counts.first_failure.at(p)
         << " |\n";
    md << "\n";
  }
}

void texHeader(std::ostringstream& tex, const RunInfo& info) {
  tex << "% " << info.name << ": generated by `orfield ablate` (metric definition "
      << eval::metricDefinitionName(info.definition) << ")\n\\begin{tabular}{@{}r|"
      << std::string(info.pairs.size(), 'c') << "@{}}\n\\toprule\n"
      << "Seq";
  for (std::size_t p = 0; p < info.pairs.size(); ++p)
    tex << " & \\textbf{" << texEscape(methodOf(info, int(p))) << "}";
  tex << "\\\\\n";
}

void texRows(std::ostringstream& tex, const Table& t, const RunInfo& info, const Metric& m,
             std::size_t k) {
  tex << "\\midrule\n\\multicolumn{" << info.pairs.size() + 1 << "}{c}{" << m.name << "$_{"
      << static_cast<int>(kRadiiM[k]) << "m}" << (m.lower_is_better ? "\\downarrow" : "\\uparrow")
      << "$}\\\\\n\\midrule\n";
  for (const std::string& key : rowKeys(t)) {
    const auto& row = t.at(key);
    const int best = bestOf(row, m.lower_is_better);
    tex << texEscape(key);
    for (std::size_t p = 0; p < info.pairs.size(); ++p) {
      auto it = row.find(int(p));
      const std::string v = it == row.end() ? "-" : fmt(it->second.value());
      tex << " & " << (int(p) == best ? "\\textbf{" + v + "}" : v);
    }
    tex << "\\\\\n";
  }
}

// Per radius and metric, one markdown table by sequence and the same rows in the LaTeX table.
void metricTables(std::ostringstream& md, std::ostringstream& tex,
                  const std::vector<ResultRecord>& records, const RunInfo& info) {
  const std::string dname(eval::metricDefinitionName(info.definition));
  for (std::size_t k = 0; k < kRadiiM.size(); ++k) {
    const std::string radius = std::to_string(static_cast<int>(kRadiiM[k])) + " m";
    for (const Metric& m : kMetrics) {
      const Table t = tableOf(records, info.definition, k, m.value, false);
      md << "## " << m.name << " at " << radius << " (" << dname << ", "
         << (m.lower_is_better ? "lower" : "higher") << " is better)\n\n";
      markdownTable(md, t, info, m.lower_is_better, "sequence");
      texRows(tex, t, info, m, k);
    }
  }
}

// Every manoeuvre category in the table's order (eval/category.hpp), then any other key the rows
// carry ("unknown": no route window), then "all".
std::vector<std::string> categoryKeys(const Table& t) {
  std::vector<std::string> keys;
  for (eval::Category c :
       {eval::Category::kKeepStraight, eval::Category::kTurnLeft, eval::Category::kTurnRight,
        eval::Category::kUTurnLeft, eval::Category::kUTurnRight}) {
    keys.emplace_back(eval::categoryName(c));
  }
  for (const std::string& k : rowKeys(t)) {
    if (k != "all" && std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  }
  keys.push_back("all");
  return keys;
}

// Every category has a row, with 0 frames and "-" where the run has none of it.
void categoryTable(std::ostringstream& md, const std::vector<ResultRecord>& records,
                   const RunInfo& info, const RowCounts& counts) {
  const eval::MetricDefinition d = info.definition;
  md << "## By category at 20 m (" << eval::metricDefinitionName(d) << "): ADE / FDE / HitRate\n\n";
  const Table ade = tableOf(records, d, 1, &eval::MetricResult::ade_m, true);
  const Table fde = tableOf(records, d, 1, &eval::MetricResult::fde_m, true);
  const Table hit = tableOf(records, d, 1, &eval::MetricResult::hit_rate, true);
  md << "| category | frames |";
  for (std::size_t p = 0; p < info.pairs.size(); ++p) md << " " << methodOf(info, int(p)) << " |";
  md << "\n|---|---|";
  for (std::size_t p = 0; p < info.pairs.size(); ++p) md << "---|";
  md << "\n";
  const std::map<int, Mean> none;
  const auto rowOf = [&](const Table& t, const std::string& key) -> const std::map<int, Mean>& {
    auto it = t.find(key);
    return it == t.end() ? none : it->second;
  };
  for (const std::string& key : categoryKeys(ade)) {
    std::size_t frames = counts.frames.size();
    if (key != "all") {
      auto it = counts.category_frames.find(key);
      frames = it == counts.category_frames.end() ? 0 : it->second.size();
    }
    md << "| " << key << " | " << frames << " |";
    const int best = bestOf(rowOf(ade, key), true);
    for (std::size_t p = 0; p < info.pairs.size(); ++p) {
      auto get = [&](const Table& t) {
        const auto& row = rowOf(t, key);
        auto it = row.find(int(p));
        return it == row.end() ? std::string("-") : fmt(it->second.value());
      };
      const std::string cell = get(ade) + " / " + get(fde) + " / " + get(hit);
      md << " " << (int(p) == best ? "**" + cell + "**" : cell) << " |";
    }
    md << "\n";
  }
  md << "\n";
}

// One method's ADE/FDE at both radii under both definitions, and the arc_length skips.
void definitionRow(std::ostringstream& md, const std::vector<ResultRecord>& records,
                   const RunInfo& info, int pair) {
  Mean v[2][2][2];  // radius, metric (ade, fde), definition
  int skipped[2] = {0, 0};
  for (const ResultRecord& r : records) {
    if (r.pair != pair || r.failed()) continue;
    for (std::size_t k = 0; k < 2; ++k) {
      if (r.paper[k].evaluated) {
        v[k][0][0].add(r.paper[k].ade_m);
        v[k][1][0].add(r.paper[k].fde_m);
      }
      if (r.arc_length[k].evaluated) {
        v[k][0][1].add(r.arc_length[k].ade_m);
        v[k][1][1].add(r.arc_length[k].fde_m);
      } else {
        ++skipped[k];
      }
    }
  }
  md << "| " << methodOf(info, pair);
  for (int k = 0; k < 2; ++k) {
    for (int m = 0; m < 2; ++m)
      md << " | " << fmt(v[k][m][0].value()) << " | " << fmt(v[k][m][1].value());
  }
  md << " | " << skipped[0] << " / " << skipped[1] << " |\n";
}

void definitionTable(std::ostringstream& md, const std::vector<ResultRecord>& records,
                     const RunInfo& info) {
  md << "## Both metric definitions side by side (all frames)\n\n"
     << "`paper`: the authors' evaluator (21 circle samples incl. the origin, radius shrunk to "
        "the ground truth, straight extension). `arc_length`: arc-length stations k R/20; "
        "frames whose ground truth is shorter than R are skipped (counted).\n\n"
     << "| method | ADE10 paper | ADE10 arc | FDE10 paper | FDE10 arc | ADE20 paper | ADE20 "
        "arc | FDE20 paper | FDE20 arc | arc skipped 10/20 m |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t p = 0; p < info.pairs.size(); ++p) definitionRow(md, records, info, int(p));
  md << "\n";
}

// Medians of the frame's stage times: per frame, the sum of its parts, with and without sharing.
void perFrameTiming(std::ostringstream& tm, const std::vector<ResultRecord>& records) {
  std::map<std::pair<std::string, std::int64_t>, std::vector<const ResultRecord*>> by_frame;
  for (const ResultRecord& r : records) by_frame[{r.sequence, r.frame}].push_back(&r);
  std::vector<double> observe, frame, parts, unshared, ratio, read;
  for (const auto& [key, rows] : by_frame) {
    double sum = rows.front()->times.observe_ms, alone = 0.0;
    std::set<std::string> seen_fields;
    for (const ResultRecord* r : rows) {
      if (r->field != "none" && seen_fields.insert(r->field).second) sum += r->times.field_ms;
      sum += r->times.plan_ms + r->times.metrics_ms;
      alone += r->times.observe_ms + r->times.field_ms + r->times.plan_ms + r->times.metrics_ms;
    }
    observe.push_back(rows.front()->times.observe_ms);
    frame.push_back(rows.front()->times.frame_ms);
    read.push_back(rows.front()->times.read_ms);
    parts.push_back(sum);
    unshared.push_back(alone);
    if (sum > 0.0) ratio.push_back(rows.front()->times.frame_ms / sum);
  }
  tm << "\n## Per frame\n\n| stage | median [ms] |\n|---|---|\n"
     << "| observation (once per frame) | " << fmt(median(observe), 3) << " |\n"
     << "| sum of parts (observation + each field once + every plan + metrics) | "
     << fmt(median(parts), 3) << " |\n"
     << "| whole frame, measured (observation to the last metric, pictures excluded) | "
     << fmt(median(frame), 3) << " |\n"
     << "| driver read (scan read or simulated; not part of the frame) | " << fmt(median(read), 3)
     << " |\n"
     << "| without sharing (every pair builds its own observation and field) | "
     << fmt(median(unshared), 3) << " |\n\n"
     << "Whole frame / sum of parts: median " << fmt(median(ratio), 3)
     << " (the target is at most 1.10).\n";
}

std::string timingReport(const std::vector<ResultRecord>& records, const RunInfo& info,
                         std::size_t frames) {
  std::ostringstream tm;
  tm << "# " << info.name << ": timing\n\nMedian milliseconds over " << frames
     << " frames (wall clock, this machine). The observation is built once per frame and each "
        "field once per frame, shared by every planner on it.\n\n"
     << "| method | field [ms] | plan [ms] | metrics [ms] | field + plan [ms] |\n"
     << "|---|---|---|---|---|\n";
  std::map<int, std::vector<double>> field_ms, plan_ms, metrics_ms, both_ms;
  for (const ResultRecord& r : records) {
    field_ms[r.pair].push_back(r.times.field_ms);
    plan_ms[r.pair].push_back(r.times.plan_ms);
    metrics_ms[r.pair].push_back(r.times.metrics_ms);
    both_ms[r.pair].push_back(r.times.field_ms + r.times.plan_ms);
  }
  for (std::size_t p = 0; p < info.pairs.size(); ++p) {
    tm << "| " << methodOf(info, int(p)) << " | " << fmt(median(field_ms[int(p)]), 3) << " | "
       << fmt(median(plan_ms[int(p)]), 3) << " | " << fmt(median(metrics_ms[int(p)]), 3) << " | "
       << fmt(median(both_ms[int(p)]), 3) << " |\n";
  }
  perFrameTiming(tm, records);
  return tm.str();
}

}  // namespace

core::Status writeSummaries(const std::filesystem::path& dir,
                            const std::vector<ResultRecord>& records, const RunInfo& info,
                            const std::string& extra_markdown) {
  const RowCounts counts = countRows(records);
  std::ostringstream md, tex;
  summaryHeader(md, info, counts, records.size());
  texHeader(tex, info);
  if (info.metrics_enabled) {
    metricTables(md, tex, records, info);
    categoryTable(md, records, info, counts);
    definitionTable(md, records, info);
  }
  tex << "\\bottomrule\n\\end{tabular}\n";
  md << extra_markdown;
  if (!extra_markdown.empty()) md << "\n";
  md << "Pictures: `viz/` (per-frame field and plan panels, `fused_<sequence>.png`); all of it on "
        "one page: `report.html`.\n";

  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(dir / "summary.md", md.str()));
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(dir / "summary.tex", tex.str()));
  ORFIELD_RETURN_IF_ERROR(
      io::writeFileAtomic(dir / "timing.md", timingReport(records, info, counts.frames.size())));
  return writeRunReport(dir);  // report.html: the tables above and every picture of viz/
}

}  // namespace orfield::pipeline
