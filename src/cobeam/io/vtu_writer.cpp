#include "cobeam/io/vtu_writer.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <system_error>
#include <type_traits>
#include <utility>

#include <zlib.h>

#include "cobeam/core/error.hpp"

namespace cobeam::io {
namespace {

static_assert(std::endian::native == std::endian::little ||
                  std::endian::native == std::endian::big,
              "mixed-endian hosts are not supported");
static_assert(sizeof(Vec3) == 3 * sizeof(double));

// ---------------------------------------------------------------------------------------------
// base64 (RFC 4648)

constexpr char kBase64Alphabet[] =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// Encodes `n` bytes (a multiple of 3) into 4 * n / 3 characters at `out`.
void encode_triplets(const std::uint8_t* in, std::size_t n, char* out) {
  for (std::size_t i = 0; i < n; i += 3) {
    const std::uint32_t v = (std::uint32_t{in[i]} << 16) | (std::uint32_t{in[i + 1]} << 8) |
                            std::uint32_t{in[i + 2]};
    *out++ = kBase64Alphabet[(v >> 18) & 0x3f];
    *out++ = kBase64Alphabet[(v >> 12) & 0x3f];
    *out++ = kBase64Alphabet[(v >> 6) & 0x3f];
    *out++ = kBase64Alphabet[v & 0x3f];
  }
}

/// Encodes the final 1 or 2 bytes into 4 characters with '=' padding.
void encode_tail(const std::uint8_t* in, std::size_t n, char* out) {
  const std::uint32_t v = (std::uint32_t{in[0]} << 16) | (n > 1 ? std::uint32_t{in[1]} << 8 : 0u);
  out[0] = kBase64Alphabet[(v >> 18) & 0x3f];
  out[1] = kBase64Alphabet[(v >> 12) & 0x3f];
  out[2] = n > 1 ? kBase64Alphabet[(v >> 6) & 0x3f] : '=';
  out[3] = '=';
}

std::string encode(const std::uint8_t* in, std::size_t n) {
  const std::size_t full = n - n % 3;
  std::string out((n + 2) / 3 * 4, '\0');
  encode_triplets(in, full, out.data());
  if (full < n) encode_tail(in + full, n - full, out.data() + full / 3 * 4);
  return out;
}

// ---------------------------------------------------------------------------------------------
// A file written under path + ".tmp" and renamed over path on commit(); removed if not committed.

std::string os_reason(int err) {
  if (err == 0) return "unknown error";
  return std::error_code(err, std::generic_category()).message();
}

class AtomicFile {
 public:
  AtomicFile(std::string path, std::string_view what)
      : path_(std::move(path)), tmp_(path_ + ".tmp"), what_(what) {
    file_ = std::fopen(tmp_.c_str(), "wb");
    if (file_ == nullptr) fail(fmt::format("cannot create '{}'", tmp_), errno);
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    if (file_ != nullptr) std::fclose(file_);
    if (!committed_) std::remove(tmp_.c_str());
  }

  /// Whether the DataArrays written to it are zlib-compressed (a VTU file's choice).
  bool compressed() const { return compressed_; }
  void set_compressed(bool on) { compressed_ = on; }

  void write(std::string_view s) {
    errno = 0;
    if (!s.empty() && std::fwrite(s.data(), 1, s.size(), file_) != s.size())
      fail(fmt::format("write to '{}' failed", tmp_), errno);
  }

  void commit() {
    errno = 0;
    const bool flushed = std::fflush(file_) == 0;
    const int flush_err = errno;
    errno = 0;
    const bool closed = std::fclose(file_) == 0;
    const int close_err = errno;
    file_ = nullptr;
    if (!flushed) fail(fmt::format("write to '{}' failed", tmp_), flush_err);
    if (!closed) fail(fmt::format("closing '{}' failed", tmp_), close_err);
    std::error_code ec;
    std::filesystem::rename(tmp_, path_, ec);
    if (ec) fail(fmt::format("renaming '{}' to the final name failed", tmp_), ec.value());
    committed_ = true;
  }

 private:
  [[noreturn]] void fail(const std::string& detail, int err) const {
    throw UserError(
        fmt::format("cannot write {} '{}': {}: {}", what_, path_, detail, os_reason(err)));
  }

  std::string path_;
  std::string tmp_;
  std::string what_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
  bool compressed_ = false;
};

// ---------------------------------------------------------------------------------------------
// Streaming base64 into an AtomicFile.

class Base64Stream {
 public:
  explicit Base64Stream(AtomicFile& file) : file_(file) { buf_.reserve(kBufferChars + 4); }

  void put(const std::uint8_t* p, std::size_t n) {
    if (pending_count_ > 0) {
      while (pending_count_ < 3 && n > 0) {
        pending_[pending_count_++] = *p++;
        --n;
      }
      if (pending_count_ < 3) return;
      append_triplets(pending_, 3);
      pending_count_ = 0;
    }
    std::size_t full = n - n % 3;
    while (full > 0) {
      const std::size_t chunk = std::min(full, kChunkBytes);
      append_triplets(p, chunk);
      p += chunk;
      n -= chunk;
      full -= chunk;
    }
    while (n > 0) {
      pending_[pending_count_++] = *p++;
      --n;
    }
  }

  /// Pads the last group and writes out everything buffered.
  void finish() {
    if (pending_count_ > 0) {
      const std::size_t old = buf_.size();
      buf_.resize(old + 4);
      encode_tail(pending_, pending_count_, buf_.data() + old);
      pending_count_ = 0;
    }
    file_.write(buf_);
    buf_.clear();
  }

 private:
  static constexpr std::size_t kChunkBytes = 3 * 16384;
  static constexpr std::size_t kBufferChars = kChunkBytes / 3 * 4;

  void append_triplets(const std::uint8_t* p, std::size_t n) {
    const std::size_t old = buf_.size();
    buf_.resize(old + n / 3 * 4);
    encode_triplets(p, n, buf_.data() + old);
    if (buf_.size() >= kBufferChars) {
      file_.write(buf_);
      buf_.clear();
    }
  }

  AtomicFile& file_;
  std::string buf_;
  std::uint8_t pending_[3] = {0, 0, 0};
  std::size_t pending_count_ = 0;
};

/// Bytes kept in memory, to be compressed.
class ByteBuffer {
 public:
  void put(const std::uint8_t* p, std::size_t n) { bytes_.insert(bytes_.end(), p, p + n); }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

/// Appends `count` values as little-endian bytes.
template <typename T, typename Out>
void put_values(Out& out, const T* values, std::size_t count) {
  static_assert(std::is_arithmetic_v<T>);
  if constexpr (std::endian::native == std::endian::little || sizeof(T) == 1) {
    out.put(reinterpret_cast<const std::uint8_t*>(values), count * sizeof(T));
  } else {
    std::uint8_t bytes[sizeof(T)];
    for (std::size_t i = 0; i < count; ++i) {
      const auto* src = reinterpret_cast<const std::uint8_t*>(values + i);
      std::reverse_copy(src, src + sizeof(T), bytes);
      out.put(bytes, sizeof(T));
    }
  }
}

/// Appends value(0) ... value(count - 1), converted to T, gathered in chunks.
template <typename T, typename Out, typename ValueAt>
void put_generated(Out& out, std::size_t count, ValueAt&& value) {
  constexpr std::size_t kChunk = 4096;
  T chunk[kChunk];
  for (std::size_t start = 0; start < count; start += kChunk) {
    const std::size_t m = std::min(kChunk, count - start);
    for (std::size_t i = 0; i < m; ++i) chunk[i] = static_cast<T>(value(start + i));
    put_values(out, chunk, m);
  }
}

template <typename T>
constexpr std::string_view vtk_type_name() {
  if constexpr (std::is_same_v<T, double>) return "Float64";
  if constexpr (std::is_same_v<T, std::int64_t>) return "Int64";
  if constexpr (std::is_same_v<T, std::int32_t>) return "Int32";
  if constexpr (std::is_same_v<T, std::uint8_t>) return "UInt8";
}

std::string xml_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// zlib blocks of 64 KiB (VTK's layout for vtkZLibDataCompressor: a header of UInt64 block count,
// block size, last block's size and each block's compressed size, base64 encoded on its own, then
// the compressed blocks, base64 encoded). Blocks are compressed in parallel, each on its own, so
// the file is the same bytes for any thread count. Level 1: frames of millions of particles
// compress at the speed of the disk rather than a tenth of it.
constexpr std::size_t kZlibBlock = 65536;

void write_compressed(AtomicFile& file, const std::vector<std::uint8_t>& raw) {
  const std::size_t blocks = (raw.size() + kZlibBlock - 1) / kZlibBlock;
  std::vector<std::vector<std::uint8_t>> packed(blocks);
  const auto nb = static_cast<std::ptrdiff_t>(blocks);
  bool failed = false;
#pragma omp parallel for schedule(dynamic, 4) reduction(|| : failed) if (nb > 8)
  for (std::ptrdiff_t b = 0; b < nb; ++b) {
    const std::size_t at = static_cast<std::size_t>(b) * kZlibBlock, n = std::min(kZlibBlock, raw.size() - at);
    uLongf size = compressBound(static_cast<uLong>(n));
    std::vector<std::uint8_t>& out = packed[static_cast<std::size_t>(b)];
    out.resize(size);
    failed = failed || compress2(out.data(), &size, raw.data() + at, static_cast<uLong>(n), 1) != Z_OK;
    out.resize(size);
  }
  COBEAM_VERIFY(!failed, "zlib could not compress a VTU block");
  std::vector<std::uint64_t> header{blocks, kZlibBlock, blocks == 0 ? 0 : raw.size() - (blocks - 1) * kZlibBlock};
  if (blocks > 0 && header[2] == 0) header[2] = kZlibBlock;
  for (const auto& p : packed) header.push_back(p.size());
  Base64Stream head(file);
  put_values(head, header.data(), header.size());
  head.finish();
  Base64Stream body(file);
  for (const auto& p : packed) body.put(p.data(), p.size());
  body.finish();
}

/// Writes one inline binary DataArray of `count` values of type T; `fill` puts the values.
template <typename T, typename Fill>
void write_data_array(AtomicFile& file, std::string_view name, int components, std::size_t count,
                      Fill&& fill) {
  std::string open = fmt::format("        <DataArray type=\"{}\" Name=\"{}\"", vtk_type_name<T>(),
                                 xml_escape(name));
  if (components != 1) open += fmt::format(" NumberOfComponents=\"{}\"", components);
  open += " format=\"binary\">";
  file.write(open);
  if (file.compressed()) {
    ByteBuffer raw;
    fill(raw);
    write_compressed(file, raw.bytes());
  } else {
    Base64Stream b64(file);
    const std::uint64_t byte_count = static_cast<std::uint64_t>(count) * sizeof(T);
    put_values(b64, &byte_count, 1);
    fill(b64);
    b64.finish();
  }
  file.write("</DataArray>\n");
}

// One value per cell of a field given per bond: the vertex cells' `leading` values are 0.
template <typename Elem>
void write_bond_field(AtomicFile& file, const PointField& field, std::span<const Elem> span, std::size_t leading) {
  const auto c = static_cast<std::size_t>(field.components);
  const std::size_t count = leading * c + field.value_count();
  auto value = [&](std::size_t k) -> double {
    if (k < leading * c) return 0.0;
    k -= leading * c;
    if constexpr (std::is_same_v<Elem, Vec3>) {
      return span[k / 3][static_cast<Eigen::Index>(k % 3)];
    } else if constexpr (std::is_same_v<Elem, Mat3>) {
      return span[k / 9](static_cast<Eigen::Index>(k % 9 / 3), static_cast<Eigen::Index>(k % 3));
    } else {
      return static_cast<double>(span[k]);
    }
  };
  using Out = std::conditional_t<std::is_same_v<Elem, Vec3> || std::is_same_v<Elem, Mat3>, double, Elem>;
  write_data_array<Out>(file, field.name, field.components, count,
                        [&](auto& out) { put_generated<Out>(out, count, value); });
}

void write_field(AtomicFile& file, const PointField& field) {
  const std::size_t count = field.value_count();
  std::visit(
      [&](const auto& span) {
        using Elem = typename std::decay_t<decltype(span)>::value_type;
        if constexpr (std::is_same_v<Elem, Vec3>) {
          write_data_array<double>(file, field.name, field.components, count,
                                   [&](auto& out) {
                                     put_generated<double>(out, count, [&](std::size_t k) {
                                       return span[k / 3][static_cast<Eigen::Index>(k % 3)];
                                     });
                                   });
        } else if constexpr (std::is_same_v<Elem, Mat3>) {
          write_data_array<double>(
              file, field.name, field.components, count, [&](auto& out) {
                put_generated<double>(out, count, [&](std::size_t k) {
                  const auto row = static_cast<Eigen::Index>(k % 9 / 3);
                  const auto col = static_cast<Eigen::Index>(k % 3);
                  return span[k / 9](row, col);
                });
              });
        } else {
          write_data_array<Elem>(file, field.name, field.components, count,
                                 [&](auto& out) { put_values(out, span.data(), count); });
        }
      },
      field.data);
}

void check_fields(std::size_t n, const std::vector<PointField>& fields) {
  std::set<std::string> names;
  for (const PointField& f : fields) {
    COBEAM_VERIFY(!f.name.empty(), "a VTU point field needs a name");
    COBEAM_VERIFY(names.insert(f.name).second, "duplicate VTU point field '" << f.name << "'");
    COBEAM_VERIFY(f.components == 1 || f.components == 3 || f.components == 9,
                  "point field '" << f.name << "' has " << f.components
                                  << " components (1, 3 or 9 allowed)");
    if (std::holds_alternative<std::span<const Vec3>>(f.data))
      COBEAM_VERIFY(f.components == 3, "point field '" << f.name << "' holds Vec3 but has "
                                                       << f.components << " components");
    if (std::holds_alternative<std::span<const Mat3>>(f.data))
      COBEAM_VERIFY(f.components == 9, "point field '" << f.name << "' holds Mat3 but has "
                                                       << f.components << " components");
    COBEAM_VERIFY(f.value_count() == n * static_cast<std::size_t>(f.components),
                  "point field '" << f.name << "' has " << f.value_count() << " values, expected "
                                  << n << " particles x " << f.components << " components");
  }
}

std::string format_double(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  COBEAM_VERIFY(res.ec == std::errc(), "to_chars failed");
  return std::string(buf, res.ptr);
}

constexpr std::uint8_t kVtkVertex = 1;
constexpr std::uint8_t kVtkLine = 3;

}  // namespace

// -------------------------------------------------------------------------------------------------
// PointField

PointField PointField::scalar(std::string name, std::span<const double> values) {
  return PointField{std::move(name), 1, values};
}
PointField PointField::vector(std::string name, std::span<const Vec3> values) {
  return PointField{std::move(name), 3, values};
}
PointField PointField::tensor(std::string name, std::span<const double> row_major_values) {
  return PointField{std::move(name), 9, row_major_values};
}
PointField PointField::tensor(std::string name, std::span<const Mat3> values) {
  return PointField{std::move(name), 9, values};
}
PointField PointField::uint8(std::string name, std::span<const std::uint8_t> values,
                             int components) {
  return PointField{std::move(name), components, values};
}
PointField PointField::int32(std::string name, std::span<const std::int32_t> values,
                             int components) {
  return PointField{std::move(name), components, values};
}
PointField PointField::flat(std::string name, int components, std::span<const double> values) {
  return PointField{std::move(name), components, values};
}

std::size_t PointField::value_count() const {
  return std::visit(
      [](const auto& span) -> std::size_t {
        using Elem = typename std::decay_t<decltype(span)>::value_type;
        if constexpr (std::is_same_v<Elem, Vec3>) return 3 * span.size();
        else if constexpr (std::is_same_v<Elem, Mat3>) return 9 * span.size();
        else return span.size();
      },
      data);
}

// -------------------------------------------------------------------------------------------------
// .vtu

void write_particles_vtu(const std::string& path, std::span<const Vec3> positions,
                         const std::vector<PointField>& fields, std::span<const BondLine> bonds,
                         const VtuOptions& options) {
  const std::size_t n = positions.size();
  check_fields(n, fields);
  check_fields(bonds.size(), options.bond_fields);
  for (std::size_t b = 0; b < bonds.size(); ++b)
    COBEAM_VERIFY(bonds[b][0] < n && bonds[b][1] < n,
                  "bond line " << b << " (" << bonds[b][0] << ", " << bonds[b][1]
                               << ") refers past the " << n << " particles");
  const std::size_t n_cells = n + bonds.size();

  AtomicFile file(path, "VTU file");
  file.set_compressed(options.compress);
  file.write(fmt::format(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\"{}>\n"
      "  <UnstructuredGrid>\n",
      options.compress ? " compressor=\"vtkZLibDataCompressor\"" : ""));
  file.write(fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n_cells));

  file.write("      <PointData>\n");
  for (const PointField& f : fields) write_field(file, f);
  file.write("      </PointData>\n");
  if (!options.bond_fields.empty()) {
    file.write("      <CellData>\n");
    for (const PointField& f : options.bond_fields)
      std::visit([&](const auto& span) { write_bond_field(file, f, span, n); }, f.data);
    file.write("      </CellData>\n");
  }

  file.write("      <Points>\n");
  write_field(file, PointField::vector("Points", positions));
  file.write("      </Points>\n");

  file.write("      <Cells>\n");
  write_data_array<std::int64_t>(file, "connectivity", 1, n + 2 * bonds.size(),
                                 [&](auto& out) {
                                   put_generated<std::int64_t>(
                                       out, n + 2 * bonds.size(), [&](std::size_t k) {
                                         return k < n ? k : bonds[(k - n) / 2][(k - n) % 2];
                                       });
                                 });
  write_data_array<std::int64_t>(file, "offsets", 1, n_cells, [&](auto& out) {
    put_generated<std::int64_t>(out, n_cells, [&](std::size_t c) {
      return c < n ? c + 1 : n + 2 * (c - n + 1);
    });
  });
  write_data_array<std::uint8_t>(file, "types", 1, n_cells, [&](auto& out) {
    put_generated<std::uint8_t>(out, n_cells,
                                [&](std::size_t c) { return c < n ? kVtkVertex : kVtkLine; });
  });
  file.write("      </Cells>\n");

  file.write(
      "    </Piece>\n"
      "  </UnstructuredGrid>\n"
      "</VTKFile>\n");
  file.commit();
}

// -------------------------------------------------------------------------------------------------
// .pvd

PvdSeries::PvdSeries(std::string pvd_path) : path_(std::move(pvd_path)) { rewrite(); }

PvdSeries::PvdSeries(std::string pvd_path, std::vector<Frame> frames)
    : path_(std::move(pvd_path)), frames_(std::move(frames)) {
  rewrite();
}

void PvdSeries::add_frame(double time, const std::string& relative_vtu_path) {
  COBEAM_VERIFY(std::isfinite(time), "frame time " << time << " is not finite");
  frames_.push_back(Frame{time, relative_vtu_path});
  try {
    rewrite();
  } catch (...) {
    frames_.pop_back();
    throw;
  }
}

void PvdSeries::rewrite() const {
  std::string text =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const Frame& f : frames_)
    text += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                        format_double(f.time), xml_escape(f.file));
  text +=
      "  </Collection>\n"
      "</VTKFile>\n";
  AtomicFile file(path_, "ParaView collection");
  file.write(text);
  file.commit();
}

// -------------------------------------------------------------------------------------------------
// base64

std::string base64_encode(std::span<const std::uint8_t> bytes) {
  return encode(bytes.data(), bytes.size());
}

std::string base64_encode(std::string_view bytes) {
  return encode(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

}  // namespace cobeam::io
