#pragma once
/// \file
/// log.csv written while the run goes on: CsvStream takes a RunLog's rows one at a time as the
/// runner completes them (run_scenario's RowFn) and formats and writes them on a thread of its
/// own, so that the simulation does not wait for its output. The file's bytes are those of
/// RunLog::write_csv.
///
///   std::unique_ptr<CsvStream> csv;
///   const RunLog log = run_scenario(sc, {}, [&](const RunLog& l, int r) {
///     if (!csv) csv = std::make_unique<CsvStream>(path, l.names());
///     csv->push(l.row(r));
///   });
///   if (csv) csv->finish();

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace uvms {

class CsvStream {
 public:
  /// Rows the stream holds for the writer; push() waits only when the writer is this far behind.
  static constexpr int kBufferRows = 128;
  /// The writer wakes for every this many rows (and at finish()).
  static constexpr int kBatchRows = 64;

  /// Creates (truncates) `path`, writes the header of the column `names` and starts the writer.
  /// Throws std::invalid_argument without columns, std::runtime_error if `path` cannot be opened.
  CsvStream(const std::string& path, const std::vector<std::string>& names);
  CsvStream(const CsvStream&) = delete;
  CsvStream& operator=(const CsvStream&) = delete;
  /// finish(), with an error lost.
  ~CsvStream();

  /// Copies one complete row (as many entries as names) for the writer; not after finish().
  /// Allocates nothing, nor does the writer (after an error, only its report).
  void push(const double* row);

  /// Writes the rows not yet written, closes the file and stops the writer (once; later calls
  /// do nothing). Throws std::runtime_error if writing failed.
  void finish();

  /// Rows pushed so far.
  std::int64_t rows() const { return head_.load(std::memory_order_relaxed); }

 private:
  void writer_loop();

  std::string path_;
  int columns_ = 0;
  std::vector<double> buffer_;  // kBufferRows rows, a ring
  std::vector<char> chunk_;     // the writer's formatted rows, written out when full
  int fd_ = -1;

  // rows [tail_, head_) are in the buffer, not yet written; head_ moves in push(), tail_ in the
  // writer; both only grow
  std::atomic<std::int64_t> head_{0}, tail_{0};
  std::int64_t notified_ = 0;  // head_ when the writer was last woken (push() only)
  std::mutex mutex_;
  std::condition_variable rows_ready_, room_ready_;
  bool done_ = false;  // under mutex_
  bool finished_ = false;
  std::exception_ptr error_;  // the writer's, read after join
  std::thread writer_;
};

}  // namespace uvms
