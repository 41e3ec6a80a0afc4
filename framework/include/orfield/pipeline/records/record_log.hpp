// RecordLog: the one record log of a run folder, for every runner's rows (ablate's ResultRecord in
// metrics.jsonl + results.csv, drive's DriveRecord in drive.jsonl + drive.csv, serve's cycles in
// serve.jsonl). Generic over the row: a RowFormat says the log's file (JSON lines, the source of
// truth), how a row is written and read back, which unit (resume key) it belongs to, how rows sort,
// and an optional table file (a CSV with a header) written beside it.
//
// The log locks the folder (FolderLock: one writer; a second is refused naming the holder), reads
// the rows it already holds (an unparsable line, the partial last line of a killed run, is
// counted and dropped), keeps the rows the runner says are complete (resume) and rewrites the
// files with them, appends one unit's rows in one flushed write per file (a kill leaves at most
// one partial unit), and at the end reads everything back and rewrites the files sorted.
// mergeLogs joins the logs of shard folders into the rows of one run. Which units are a shard's
// is Shard::owns (settings/selection.hpp), the one definition.
#pragma once

#include <spdlog/logger.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/pipeline/records/folder_lock.hpp"

namespace orfield::pipeline {

template <class Row>
struct RowFormat {
  std::string log;                                               // "metrics.jsonl": one row a line
  std::function<std::string(const Row&)> line;                   // the row's line, no newline
  std::function<core::Expected<Row>(const std::string&)> parse;  // null: never read back
  std::function<std::string(const Row&)> unit;  // the unit (resume key) of a row; null: none
  std::function<void(std::vector<Row>*)> sort;  // sorts, drops duplicate keys; null: keep order
  std::string table;                            // "results.csv"; empty: no table
  std::string table_header;                     // the table's first line, no newline
  std::function<std::string(const Row&)> table_line;
};

template <class Row>
struct LogRows {
  std::vector<Row> records;
  int dropped_lines = 0;  // unparsable (a partial last line of a killed run), counted
};

// The non-empty lines of `file`; a missing file gives none.
ORFIELD_API core::Expected<std::vector<std::string>> readLogLines(
    const std::filesystem::path& file);

// The append side of a log: its files opened for appending, one flushed write per file.
class ORFIELD_API LogAppender {
 public:
  core::Status open(const std::filesystem::path& dir, const std::vector<std::string>& files);
  core::Status write(const std::vector<std::string>& texts);  // texts[k] to files[k]
  void close();

 private:
  std::filesystem::path dir_;
  std::vector<std::unique_ptr<std::ofstream>> out_;
};

template <class Row>
core::Expected<LogRows<Row>> readLog(const std::filesystem::path& file,
                                     const RowFormat<Row>& format) {
  LogRows<Row> out;
  if (!format.parse) return out;
  auto lines = readLogLines(file);
  if (!lines) return lines.status();
  for (const std::string& line : lines.value()) {
    auto row = format.parse(line);
    if (!row) {
      ++out.dropped_lines;
      continue;
    }
    out.records.push_back(std::move(row.value()));
  }
  return out;
}

// The log's text and the table's text (header included) of `rows`, in the given order.
template <class Row>
std::vector<std::string> logTexts(const RowFormat<Row>& format, const std::vector<Row>& rows,
                                  bool with_header) {
  std::string log, table = with_header ? format.table_header + "\n" : std::string();
  for (const Row& r : rows) {
    log += format.line(r) + "\n";
    if (!format.table.empty()) table += format.table_line(r) + "\n";
  }
  if (format.table.empty()) return {log};
  return {log, table};
}

ORFIELD_API core::Status writeLogFiles(const std::filesystem::path& dir,
                                       const std::vector<std::string>& files,
                                       const std::vector<std::string>& texts);

template <class Row>
std::vector<std::string> logFiles(const RowFormat<Row>& format) {
  if (format.table.empty()) return {format.log};
  return {format.log, format.table};
}

// Writes the log and its table of `rows` atomically into `dir` (in the given order).
template <class Row>
core::Status writeLog(const std::filesystem::path& dir, const RowFormat<Row>& format,
                      const std::vector<Row>& rows) {
  return writeLogFiles(dir, logFiles(format), logTexts(format, rows, true));
}

template <class Row>
class RecordLog {
 public:
  // Locks `dir` (it exists) and reads the rows its log holds (held()).
  static core::Expected<RecordLog> open(const std::filesystem::path& dir, RowFormat<Row> format) {
    auto lock = FolderLock::acquire(dir);
    if (!lock) return lock.status();
    auto held = readLog(dir / format.log, format);
    if (!held) return held.status();
    return RecordLog(std::move(lock.value()), dir, std::move(format), std::move(held.value()));
  }

  const LogRows<Row>& held() const { return held_; }
  // Keeps `kept` (the complete units of held(), or none), rewrites the files with them and opens
  // the log for appending.
  core::Status resume(std::vector<Row> kept) {
    if (format_.sort) format_.sort(&kept);
    for (const Row& r : kept) {
      if (format_.unit) done_.insert(format_.unit(r));
    }
    held_.records.clear();
    ORFIELD_RETURN_IF_ERROR(writeLog(dir_, format_, kept));
    return appender_.open(dir_, logFiles(format_));
  }
  // Whether the kept rows hold this unit (resume); the number of such units.
  bool done(const std::string& unit) const { return done_.count(unit) > 0; }
  std::size_t unitsDone() const { return done_.size(); }

  // Appends one unit's rows, one flushed write per file.
  core::Status append(const std::vector<Row>& rows) {
    return appender_.write(logTexts(format_, rows, false));
  }
  // Closes the log, reads every row back and rewrites the files sorted; returns the rows.
  core::Expected<LogRows<Row>> finish() {
    appender_.close();
    auto all = readLog(dir_ / format_.log, format_);
    if (!all) return all.status();
    if (format_.sort) format_.sort(&all->records);
    ORFIELD_RETURN_IF_ERROR(writeLog(dir_, format_, all->records));
    return all;
  }
  void close() { appender_.close(); }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  RecordLog(FolderLock lock, std::filesystem::path dir, RowFormat<Row> format, LogRows<Row> held)
      : lock_(std::move(lock)),
        dir_(std::move(dir)),
        format_(std::move(format)),
        held_(std::move(held)) {}

  FolderLock lock_;
  std::filesystem::path dir_;
  RowFormat<Row> format_;
  LogRows<Row> held_;
  std::set<std::string> done_;
  LogAppender appender_;
};

// Whether any shard folder of `dirs` other than `out_dir` is still locked by a writer (the error
// names it); a folder that cannot be locked for another reason (read-only) is fine.
ORFIELD_API core::Status checkShardsIdle(const std::vector<std::filesystem::path>& dirs,
                                         const std::filesystem::path& out_dir);

// The rows of every shard folder's log, sorted with duplicate keys dropped (counted in
// `duplicates`), written as one log into `out_dir`. An unreadable line is warned about.
template <class Row>
core::Expected<std::vector<Row>> mergeLogs(const std::vector<std::filesystem::path>& dirs,
                                           const RowFormat<Row>& format,
                                           const std::filesystem::path& out_dir,
                                           spdlog::logger& logger, std::size_t* duplicates) {
  std::vector<Row> rows;
  for (const std::filesystem::path& dir : dirs) {
    auto read = readLog(dir / format.log, format);
    if (!read) return read.status();
    if (read->dropped_lines > 0) {
      logger.warn("merge: {}: {} unreadable lines dropped (an interrupted shard: resume it first)",
                  dir.string(), read->dropped_lines);
    }
    rows.insert(rows.end(), read->records.begin(), read->records.end());
  }
  const std::size_t before = rows.size();
  if (format.sort) format.sort(&rows);
  if (duplicates) *duplicates = before - rows.size();
  ORFIELD_RETURN_IF_ERROR(writeLog(out_dir, format, rows));
  return rows;
}

}  // namespace orfield::pipeline
