#include "cobeam/packing/packing_binary.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"

namespace cobeam {
namespace {

constexpr char kMagic[8] = {'C', 'O', 'B', 'E', 'A', 'M', 'P', 'K'};
constexpr std::uint32_t kVersion = 1;
static_assert(std::endian::native == std::endian::little, "the binary packing format is little-endian");

template <typename T>
void put(std::ofstream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <typename T>
bool get(std::ifstream& in, T& v) {
  return static_cast<bool>(in.read(reinterpret_cast<char*>(&v), sizeof v));
}

bool has_magic(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  return in.read(head, 8) && std::memcmp(head, kMagic, 8) == 0;
}

}  // namespace

void write_packing_binary(const std::string& path, const Packing& p) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw UserError(fmt::format("cannot write packing file '{}'", path));
  out.write(kMagic, 8);
  put(out, kVersion);
  put(out, std::uint32_t{0});
  put(out, static_cast<std::uint64_t>(p.size()));
  for (int a = 0; a < 3; ++a) put(out, p.box.lo[a]);
  for (int a = 0; a < 3; ++a) put(out, p.box.hi[a]);
  for (std::size_t k = 0; k < p.size(); ++k) {
    for (int a = 0; a < 3; ++a) put(out, p.centre[k][a]);
    put(out, p.radius[k]);
  }
  out.close();  // the last bytes reach the file here: a full disk shows now
  if (!out) throw UserError(fmt::format("error while writing packing file '{}' (disk full?)", path));
}

Packing read_packing_binary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(fmt::format("cannot open packing file '{}'", path));
  char magic[8];
  std::uint32_t version = 0, reserved = 0;
  std::uint64_t n = 0;
  if (!in.read(magic, 8) || std::memcmp(magic, kMagic, 8) != 0)
    throw UserError(fmt::format("{}: not a cobeam binary packing (no COBEAMPK magic)", path));
  if (!get(in, version) || !get(in, reserved) || !get(in, n))
    throw UserError(fmt::format("{}: truncated header", path));
  if (version != kVersion)
    throw UserError(
        fmt::format("{}: binary packing version {} (this cobeam reads version {})", path, version, kVersion));
  Packing p;
  double box[6];
  for (double& b : box)
    if (!get(in, b)) throw UserError(fmt::format("{}: truncated header", path));
  p.box.lo = Vec3(box[0], box[1], box[2]);
  p.box.hi = Vec3(box[3], box[4], box[5]);
  if (!(p.box.hi.array() > p.box.lo.array()).all())
    throw UserError(fmt::format("{}: box max must exceed box min", path));
  if (n < 2) throw UserError(fmt::format("{}: a packing needs at least two particles", path));
  // The count must fit the file before anything is allocated for it: 32 bytes a particle.
  const std::streampos here = in.tellg();
  in.seekg(0, std::ios::end);
  const auto rest = static_cast<std::uint64_t>(in.tellg() - here);
  in.seekg(here);
  if (n > rest / 32)
    throw UserError(fmt::format("{}: the header says {} particles, but the file holds {} bytes of particles "
                                "(32 bytes each: {} particles)",
                                path, n, rest, rest / 32));
  p.centre.resize(n);
  p.radius.resize(n);
  for (std::uint64_t k = 0; k < n; ++k) {
    double v[4];
    for (double& x : v)
      if (!get(in, x))
        throw UserError(fmt::format("{}: the header says {} particles, the file ends after {}", path, n, k));
    p.centre[k] = Vec3(v[0], v[1], v[2]);
    p.radius[k] = v[3];
    if (!(v[3] > 0) || !std::isfinite(v[3]))
      throw UserError(fmt::format("{}: particle {}: radius must be positive, found {}", path, k, v[3]));
    if (!p.centre[k].allFinite() || (p.centre[k].array() < p.box.lo.array()).any() ||
        (p.centre[k].array() > p.box.hi.array()).any())
      throw UserError(fmt::format("{}: particle {}: centre outside the box", path, k));
  }
  char extra;
  if (in.read(&extra, 1)) throw UserError(fmt::format("{}: extra bytes after {} particles", path, n));
  return p;
}

Packing read_packing(const std::string& path) {
  return has_magic(path) ? read_packing_binary(path) : read_packing_text(path);
}

void write_packing(const std::string& path, const Packing& packing, const std::string& comment) {
  if (path.size() >= 4 && path.compare(path.size() - 4, 4, ".cbp") == 0)
    write_packing_binary(path, packing);
  else
    write_packing_text(path, packing, comment);
}

}  // namespace cobeam
