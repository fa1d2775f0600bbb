#include "sim/io/background_csv.h"

#include <time.h>

#include <cerrno>
#include <stdexcept>

#include "sim/io/csv_row.h"
#include "sim/io/io_error.h"

namespace mocaman {

BackgroundCsv::BackgroundCsv(const std::string& path, const std::string& header, int columns)
    : file_(path), columns_(columns) {
  file_.stream() << header;
  for (std::vector<double>& b : blocks_) b.reserve(static_cast<size_t>(kRowsPerBlock * columns));
  takeFree();
  writer_ = std::thread([this] { writerLoop(); });
}

BackgroundCsv::~BackgroundCsv() {
  if (!writer_.joinable()) return;
  ring_.close();
  writer_.join();
}

void BackgroundCsv::endRow() {
  if (++rows_ == kRowsPerBlock) handOver(), takeFree();
}

void BackgroundCsv::handOver() {
  block_rows_[fill_] = rows_;
  ring_.filled();
}

void BackgroundCsv::takeFree() {
  fill_ = ring_.fill();  // the writer never stops the ring: always a block
  rows_ = 0;
  blocks_[fill_].clear();
}

void BackgroundCsv::writerLoop() {
  std::string text, line;
  text.reserve(static_cast<size_t>(kRowsPerBlock * columns_ * 16));
  line.reserve(static_cast<size_t>(columns_ * 16));
  for (;;) {
    const int b = ring_.read();
    if (b < 0) break;  // closed, and everything handed over is written
    text.clear();
    const double* v = blocks_[b].data();
    for (int r = 0; r < block_rows_[b]; ++r, v += columns_) {
      line.clear();
      CsvRow row(line);
      for (int c = 0; c < columns_; ++c) row.add(v[c]);
      text += line;
      text += '\n';
    }
    file_.stream() << text;
    if (!file_.stream() && !error_) error_ = std::make_exception_ptr(IoError(ioErrorText(file_.path(), errno)));
  }
  timespec cpu{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu);
  writer_cpu_s_ = static_cast<double>(cpu.tv_sec) + 1e-9 * static_cast<double>(cpu.tv_nsec);
}

void BackgroundCsv::commit() {
  if (rows_ > 0) handOver();
  ring_.close();
  writer_.join();
  if (error_) std::rethrow_exception(error_);
  file_.commit();
}

}  // namespace mocaman
