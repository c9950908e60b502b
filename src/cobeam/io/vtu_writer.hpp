#pragma once
// ParaView output: particle frames as VTK XML UnstructuredGrid files (.vtu) and a ParaView
// collection file (.pvd) that lists the frames with their times.
//
// Every DataArray is format="appended": its bytes follow the XML in one raw <AppendedData> block
// (no base64), header_type="UInt64", little-endian; zlib-compressed in blocks by default
// (VtuOptions), else the 8-byte byte count followed by the values. Files are written to
// `path + ".tmp"` and renamed over `path`, so a crash never leaves a truncated file under the
// real name. I/O failures throw cobeam::UserError naming the
// path and the OS reason; inconsistent arguments (sizes, component counts, bond indices) are
// programming errors and throw cobeam::InternalError.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "cobeam/core/vec.hpp"

namespace cobeam::io {

/// One PointData array. It only views its data: the data must outlive the write call.
struct PointField {
  using Data = std::variant<std::span<const double>,        // flat, n * components values
                            std::span<const Vec3>,          // 3 components
                            std::span<const Mat3>,          // 9 components, written row-major
                            std::span<const std::uint8_t>,  // written as UInt8
                            std::span<const std::int32_t>>; // written as Int32

  std::string name;
  int components = 1;  // 1, 3 or 9 (a 3x3 tensor, row-major)
  Data data;

  static PointField scalar(std::string name, std::span<const double> values);
  static PointField vector(std::string name, std::span<const Vec3> values);
  /// 9 values per particle, row-major: xx xy xz yx yy yz zx zy zz.
  static PointField tensor(std::string name, std::span<const double> row_major_values);
  static PointField tensor(std::string name, std::span<const Mat3> values);
  static PointField uint8(std::string name, std::span<const std::uint8_t> values,
                          int components = 1);
  static PointField int32(std::string name, std::span<const std::int32_t> values,
                          int components = 1);
  /// Flat doubles with any of the allowed component counts (1, 3 or 9).
  static PointField flat(std::string name, int components, std::span<const double> values);

  /// Number of scalar values held (n * components for a consistent field).
  std::size_t value_count() const;
};

/// A bond drawn as a VTK_LINE between two particle indices.
using BondLine = std::array<std::uint32_t, 2>;

struct VtuOptions {
  // zlib-compressed DataArrays (VTK's vtkZLibDataCompressor, blocks of 64 KiB at level 1), which
  // ParaView, VisIt, OVITO and meshio read; false: the raw values.
  bool compress = true;
  // CellData of the bond lines, one value (or `components`) per bond, in the order of `bonds`.
  // The particles' vertex cells come first in the file and read 0 in these arrays.
  std::vector<PointField> bond_fields;
  // FieldData: one number each for the whole frame (its time as ParaView's TimeValue, a uniform
  // temperature change), written as text with every digit.
  std::vector<std::pair<std::string, double>> field_data;
};

/// Writes one VTK_VERTEX cell per particle, then (if `bonds` is not empty) one VTK_LINE cell per
/// bond; positions as Points (Float64), `fields` as PointData and options.bond_fields as CellData.
void write_particles_vtu(const std::string& path, std::span<const Vec3> positions,
                         const std::vector<PointField>& fields,
                         std::span<const BondLine> bonds = {}, const VtuOptions& options = {});

/// A ParaView collection (.pvd) of frames. The whole file is rewritten (via .tmp + rename) by the
/// constructor (an empty collection, so an unwritable path fails at once) and by every
/// add_frame, so a run that stops early still leaves a valid series.
class PvdSeries {
 public:
  explicit PvdSeries(std::string pvd_path);
  struct Frame {
    double time;
    std::string file;
  };
  /// The collection as a checkpoint left it: these frames, rewritten now.
  PvdSeries(std::string pvd_path, std::vector<Frame> frames);
  const std::vector<Frame>& frames() const { return frames_; }

  /// Appends a DataSet entry; `relative_vtu_path` is relative to the .pvd file's directory.
  /// If the rewrite fails, the frame is not kept and UserError is thrown.
  void add_frame(double time, const std::string& relative_vtu_path);

  const std::string& path() const { return path_; }
  std::size_t frame_count() const { return frames_.size(); }

 private:
  void rewrite() const;

  std::string path_;
  std::vector<Frame> frames_;
};

}  // namespace cobeam::io
