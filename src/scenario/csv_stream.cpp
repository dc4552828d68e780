// log.csv from a writer thread that follows the run (a single-producer, single-consumer ring).
#include "uvms/scenario/csv_stream.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "csv_format.hpp"

namespace uvms {
namespace {

// all of [data, data + size) to fd, through interrupted and partial writes
void write_all(int fd, const char* data, std::size_t size, const std::string& path) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      throw std::runtime_error("error while writing " + path + ": " + std::strerror(errno));
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

}  // namespace

CsvStream::CsvStream(const std::string& path, const std::vector<std::string>& names)
    : path_(path), columns_(static_cast<int>(names.size())) {
  if (names.empty()) throw std::invalid_argument("CsvStream: no columns");
  buffer_.assign(static_cast<std::size_t>(kBufferRows) * names.size(), 0.0);
  chunk_.resize(std::max<std::size_t>(std::size_t{1} << 16, detail::csv_row_bytes(columns_)));
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  try {
    const std::string header = detail::csv_header(names);
    write_all(fd_, header.data(), header.size(), path_);
    writer_ = std::thread([this] { writer_loop(); });
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

CsvStream::~CsvStream() {
  try {
    finish();
  } catch (...) {
    // an error only finish() can report
  }
}

void CsvStream::push(const double* row) {
  assert(!finished_);
  const std::int64_t head = head_.load(std::memory_order_relaxed);
  if (head - tail_.load(std::memory_order_acquire) == kBufferRows) {
    std::unique_lock<std::mutex> lock(mutex_);
    rows_ready_.notify_one();
    room_ready_.wait(lock,
                     [&] { return head - tail_.load(std::memory_order_acquire) < kBufferRows; });
  }
  const std::size_t slot = static_cast<std::size_t>(head % kBufferRows) * columns_;
  std::copy(row, row + columns_, buffer_.data() + slot);
  head_.store(head + 1, std::memory_order_release);
  if (head + 1 - notified_ >= kBatchRows) {
    notified_ = head + 1;
    // taking the mutex orders this against the writer's check of head_ before it sleeps
    { const std::lock_guard<std::mutex> lock(mutex_); }
    rows_ready_.notify_one();
  }
}

void CsvStream::finish() {
  if (finished_) return;
  finished_ = true;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  rows_ready_.notify_one();
  writer_.join();
  if (::close(fd_) != 0 && !error_) {
    error_ = std::make_exception_ptr(
        std::runtime_error("error while writing " + path_ + ": " + std::strerror(errno)));
  }
  if (error_) std::rethrow_exception(error_);
}

void CsvStream::writer_loop() {
  const std::size_t row_bytes = detail::csv_row_bytes(columns_);
  std::vector<char>& chunk = chunk_;
  std::size_t used = 0;
  bool failed = false;  // after an error the rows are still taken, so that push() never waits
  auto flush = [&] {
    if (!failed && used > 0) {
      try {
        write_all(fd_, chunk.data(), used, path_);
      } catch (...) {
        error_ = std::current_exception();
        failed = true;
      }
    }
    used = 0;
  };
  for (;;) {
    std::int64_t head = 0;
    bool done = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      rows_ready_.wait(lock, [&] {
        head = head_.load(std::memory_order_acquire);
        done = done_;
        return done || head - tail_.load(std::memory_order_relaxed) >= kBatchRows;
      });
    }
    for (std::int64_t r = tail_.load(std::memory_order_relaxed); r < head; ++r) {
      if (chunk.size() - used < row_bytes) flush();
      const double* row = buffer_.data() + static_cast<std::size_t>(r % kBufferRows) * columns_;
      used = static_cast<std::size_t>(detail::format_csv_row(row, columns_, chunk.data() + used) -
                                      chunk.data());
    }
    tail_.store(head, std::memory_order_release);
    { const std::lock_guard<std::mutex> lock(mutex_); }
    room_ready_.notify_one();
    if (done && head == head_.load(std::memory_order_acquire)) break;
  }
  flush();
}

}  // namespace uvms
