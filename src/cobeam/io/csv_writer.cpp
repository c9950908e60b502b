#include "cobeam/io/csv_writer.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"

namespace cobeam::io {

namespace {
std::string header_line(const std::vector<std::string>& header) {
  std::string line;
  for (std::size_t c = 0; c < header.size(); ++c) line += (c ? "," : "") + header[c];
  return line + '\n';
}
}  // namespace

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& header)
    : path_(path), columns_(header.size()), out_(path, std::ios::binary) {
  if (!out_) throw UserError(fmt::format("cannot write '{}'", path));
  const std::string line = header_line(header);
  out_ << line;
  out_.flush();
  if (!out_) throw UserError(fmt::format("cannot write '{}'", path));
  bytes_ = line.size();
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& header, std::uintmax_t bytes)
    : path_(path), columns_(header.size()), bytes_(bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec || size < bytes)
    throw UserError(fmt::format("cannot resume '{}': it should hold at least the {} bytes written up to the "
                                "checkpoint, but {}",
                                path, bytes, ec ? "it cannot be read (" + ec.message() + ")" : fmt::format("has {}", size)));
  const std::string line = header_line(header);
  std::string first(line.size(), '\0');
  std::ifstream in(path, std::ios::binary);
  in.read(first.data(), static_cast<std::streamsize>(first.size()));
  if (!in || first != line)
    throw UserError(fmt::format("cannot resume '{}': its header is not this run's", path));
  in.close();
  fs::resize_file(path, bytes, ec);
  if (ec) throw UserError(fmt::format("cannot resume '{}': {}", path, ec.message()));
  out_.open(path, std::ios::binary | std::ios::app);
  if (!out_) throw UserError(fmt::format("cannot write '{}'", path));
}

void CsvWriter::row(const std::vector<double>& values) {
  COBEAM_VERIFY(values.size() == columns_, "row has " << values.size() << " values for " << columns_ << " columns");
  std::string line;
  for (std::size_t c = 0; c < values.size(); ++c) line += fmt::format("{}{:.10g}", c ? "," : "", values[c]);
  line += '\n';
  out_ << line;
  out_.flush();
  if (!out_) throw UserError(fmt::format("cannot write '{}' (disk full?)", path_));
  bytes_ += line.size();
}

}  // namespace cobeam::io
