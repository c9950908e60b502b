#include "cobeam/io/vtu_writer.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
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
};

/// Bytes kept in memory, to be compressed.
class ByteBuffer {
 public:
  void put(const std::uint8_t* p, std::size_t n) { bytes_.insert(bytes_.end(), p, p + n); }
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

/// Bytes written straight into the file (its stdio buffer).
class FileSink {
 public:
  explicit FileSink(AtomicFile& file) : file_(file) {}
  void put(const std::uint8_t* p, std::size_t n) { file_.write({reinterpret_cast<const char*>(p), n}); }

 private:
  AtomicFile& file_;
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

// zlib blocks of 64 KiB (VTK's layout for vtkZLibDataCompressor: UInt64 block count, block
// size, last block's size and each block's compressed size, then the compressed blocks). Blocks
// are compressed in parallel, each on its own, so the file is the same bytes for any thread
// count. Level 1: frames of millions of particles compress at the speed of the disk rather than
// a tenth of it.
constexpr std::size_t kZlibBlock = 65536;

std::vector<std::uint8_t> compress_blocks(const std::vector<std::uint8_t>& raw) {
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
  ByteBuffer out;
  put_values(out, header.data(), header.size());
  for (const auto& p : packed) out.put(p.data(), p.size());
  return std::move(out.bytes());
}

// The XML of a VTU file and the raw block appended after it (<AppendedData encoding="raw">):
// every DataArray is format="appended" with its byte offset into the block. Raw bytes, not
// base64: a third smaller and nothing to encode. Compressed arrays are compressed as they are
// added and held until write(): the frame's compressed size in memory. Uncompressed arrays
// keep only their fill function and stream into the file.
class AppendedArrays {
 public:
  explicit AppendedArrays(bool compress) : compress_(compress) {}

  void text(std::string_view s) { xml_ += s; }

  /// One DataArray of `count` values of type T; `fill(sink)` puts them (it must stay valid until
  /// write(): capture by value what it reads).
  template <typename T, typename Fill>
  void add(std::string_view name, int components, std::size_t count, Fill fill) {
    xml_ += fmt::format("        <DataArray type=\"{}\" Name=\"{}\"", vtk_type_name<T>(), xml_escape(name));
    if (components != 1) xml_ += fmt::format(" NumberOfComponents=\"{}\"", components);
    xml_ += fmt::format(" format=\"appended\" offset=\"{}\"/>\n", offset_);
    Payload payload;
    if (compress_) {
      ByteBuffer raw;
      fill(raw);
      payload.bytes = compress_blocks(raw.bytes());
      payload.size = payload.bytes.size();
    } else {
      payload.size = sizeof(std::uint64_t) + count * sizeof(T);
      payload.stream = [fill, count](FileSink& sink) {
        const std::uint64_t byte_count = static_cast<std::uint64_t>(count) * sizeof(T);
        put_values(sink, &byte_count, 1);
        fill(sink);
      };
    }
    offset_ += payload.size;
    payloads_.push_back(std::move(payload));
  }

  /// The XML so far, then the appended block and the file's closing tag.
  void write(AtomicFile& file) const {
    file.write(xml_);
    file.write("  <AppendedData encoding=\"raw\">\n   _");
    FileSink sink(file);
    for (const Payload& p : payloads_) {
      if (p.stream) p.stream(sink);
      else sink.put(p.bytes.data(), p.bytes.size());
    }
    file.write("\n  </AppendedData>\n</VTKFile>\n");
  }

 private:
  struct Payload {
    std::uint64_t size = 0;
    std::vector<std::uint8_t> bytes;          // compressed
    std::function<void(FileSink&)> stream;  // raw
  };
  bool compress_;
  std::string xml_;
  std::uint64_t offset_ = 0;
  std::vector<Payload> payloads_;
};

// One value per cell of a field given per bond: the vertex cells' `leading` values are 0.
template <typename Elem>
void add_bond_field(AppendedArrays& arrays, const PointField& field, std::span<const Elem> span, std::size_t leading) {
  const auto c = static_cast<std::size_t>(field.components);
  const std::size_t count = leading * c + field.value_count();
  auto value = [span, leading, c](std::size_t k) -> double {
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
  arrays.add<Out>(field.name, field.components, count,
                  [count, value](auto& out) { put_generated<Out>(out, count, value); });
}

void add_field(AppendedArrays& arrays, const PointField& field) {
  const std::size_t count = field.value_count();
  std::visit(
      [&](const auto& span) {
        using Elem = typename std::decay_t<decltype(span)>::value_type;
        if constexpr (std::is_same_v<Elem, Vec3>) {
          arrays.add<double>(field.name, field.components, count, [span, count](auto& out) {
            put_generated<double>(out, count,
                                  [span](std::size_t k) { return span[k / 3][static_cast<Eigen::Index>(k % 3)]; });
          });
        } else if constexpr (std::is_same_v<Elem, Mat3>) {
          arrays.add<double>(field.name, field.components, count, [span, count](auto& out) {
            put_generated<double>(out, count, [span](std::size_t k) {
              return span[k / 9](static_cast<Eigen::Index>(k % 9 / 3), static_cast<Eigen::Index>(k % 3));
            });
          });
        } else {
          arrays.add<Elem>(field.name, field.components, count,
                           [span, count](auto& out) { put_values(out, span.data(), count); });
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

  AppendedArrays arrays(options.compress);
  arrays.text(fmt::format(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\"{}>\n"
      "  <UnstructuredGrid>\n",
      options.compress ? " compressor=\"vtkZLibDataCompressor\"" : ""));
  if (!options.field_data.empty()) {
    arrays.text("    <FieldData>\n");
    for (const auto& [name, value] : options.field_data)
      arrays.text(fmt::format("      <DataArray type=\"Float64\" Name=\"{}\" NumberOfTuples=\"1\" format=\"ascii\">{:.17g}"
                              "</DataArray>\n",
                              xml_escape(name), value));
    arrays.text("    </FieldData>\n");
  }
  arrays.text(fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n_cells));

  arrays.text("      <PointData>\n");
  for (const PointField& f : fields) add_field(arrays, f);
  arrays.text("      </PointData>\n");
  if (!options.bond_fields.empty()) {
    arrays.text("      <CellData>\n");
    for (const PointField& f : options.bond_fields)
      std::visit([&](const auto& span) { add_bond_field(arrays, f, span, n); }, f.data);
    arrays.text("      </CellData>\n");
  }

  arrays.text("      <Points>\n");
  add_field(arrays, PointField::vector("Points", positions));
  arrays.text("      </Points>\n");

  arrays.text("      <Cells>\n");
  arrays.add<std::int64_t>("connectivity", 1, n + 2 * bonds.size(), [n, bonds](auto& out) {
    put_generated<std::int64_t>(out, n + 2 * bonds.size(), [n, bonds](std::size_t k) -> std::int64_t {
      return static_cast<std::int64_t>(k < n ? k : bonds[(k - n) / 2][(k - n) % 2]);
    });
  });
  arrays.add<std::int64_t>("offsets", 1, n_cells, [n, n_cells](auto& out) {
    put_generated<std::int64_t>(out, n_cells, [n](std::size_t c) { return c < n ? c + 1 : n + 2 * (c - n + 1); });
  });
  arrays.add<std::uint8_t>("types", 1, n_cells, [n, n_cells](auto& out) {
    put_generated<std::uint8_t>(out, n_cells, [n](std::size_t c) { return c < n ? kVtkVertex : kVtkLine; });
  });
  arrays.text("      </Cells>\n");
  arrays.text(
      "    </Piece>\n"
      "  </UnstructuredGrid>\n");

  AtomicFile file(path, "VTU file");
  arrays.write(file);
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

}  // namespace cobeam::io
