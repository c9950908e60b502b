#pragma once
// A CSV table written row by row and flushed after each row, so a run that stops early keeps every
// row it produced. The header names each column with its unit, e.g. "time_s".
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace cobeam::io {

class CsvWriter {
 public:
  CsvWriter(const std::string& path, const std::vector<std::string>& header);
  /// Continues a table a checkpoint left at `bytes` bytes: what follows is cut, and rows are
  /// appended. UserError when the file is missing, shorter, or has another header.
  CsvWriter(const std::string& path, const std::vector<std::string>& header, std::uintmax_t bytes);
  /// Writes and flushes one row; UserError when the write fails (a full disk).
  void row(const std::vector<double>& values);
  std::uintmax_t bytes() const { return bytes_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::size_t columns_;
  std::ofstream out_;
  std::uintmax_t bytes_ = 0;  // written so far
};

}  // namespace cobeam::io
