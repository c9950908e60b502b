#include "cobeam/io/checkpoint_file.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include "cobeam/core/binary_archive.hpp"
#include "cobeam/core/error.hpp"

namespace cobeam::io {
namespace fs = std::filesystem;
namespace {

constexpr char magic[8] = {'C', 'O', 'B', 'E', 'A', 'M', 'C', 'K'};

std::uint32_t crc32_of(std::string_view bytes, std::uint32_t start = 0) {
  uLong crc = start;
  // zlib takes at most 4 GiB per call.
  for (std::size_t at = 0; at < bytes.size(); at += 1u << 30) {
    const std::size_t n = std::min<std::size_t>(bytes.size() - at, 1u << 30);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(bytes.data() + at), static_cast<uInt>(n));
  }
  return static_cast<std::uint32_t>(crc);
}

// write(2) the pieces one after the other, fsync, close: UserError naming the path on any failure.
// In pieces, so that the state (hundreds of MB at millions of particles) is never copied.
void write_synced(const fs::path& path, std::initializer_list<std::string_view> pieces) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw UserError(fmt::format("cannot write checkpoint '{}': {}", path.string(), std::strerror(errno)));
  for (const std::string_view bytes : pieces) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const int e = errno;
        ::close(fd);
        throw UserError(fmt::format("cannot write checkpoint '{}': {}", path.string(), std::strerror(e)));
      }
      done += static_cast<std::size_t>(n);
    }
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0)
    throw UserError(fmt::format("cannot write checkpoint '{}': {}", path.string(), std::strerror(errno)));
}

}  // namespace

void write_checkpoint_file(const fs::path& path, const CheckpointHeader& h, const std::string& payload) {
  ArchiveWriter w;
  for (char c : magic) w.put(c);
  w.put(h.format), w.put(h.cobeam_version), w.put(h.git_commit);
  w.put(h.case_hash), w.put(h.model_hash), w.put(h.step), w.put(h.time);
  w.put<std::uint64_t>(payload.size());  // the payload follows as the archive's string would
  const std::uint32_t crc = crc32_of(payload, crc32_of(w.bytes()));
  const fs::path tmp = path.string() + ".tmp";
  write_synced(tmp, {w.bytes(), payload, std::string_view(reinterpret_cast<const char*>(&crc), sizeof crc)});
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw UserError(fmt::format("cannot rename '{}' to '{}': {}", tmp.string(), path.string(), ec.message()));
}

CheckpointContents read_checkpoint_file(const fs::path& path, bool header_only) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(fmt::format("no checkpoint '{}' (a run writes one at output.checkpoint_every steps, "
                                       "every output.checkpoint_minutes, and when it is stopped by Ctrl-C or SIGTERM)",
                                       path.string()));
  std::string bytes;
  if (header_only) {
    bytes.resize(4096);
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    bytes.resize(static_cast<std::size_t>(in.gcount()));
  } else {  // straight into one buffer: the state is read once, not copied
    in.seekg(0, std::ios::end);
    bytes.resize(static_cast<std::size_t>(in.tellg()));
    in.seekg(0);
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!in) throw UserError(fmt::format("cannot read checkpoint '{}'", path.string()));
  }
  const std::string name = path.string();
  if (bytes.size() < sizeof magic + 4 || std::memcmp(bytes.data(), magic, sizeof magic) != 0)
    throw UserError(fmt::format("checkpoint '{}': not a cobeam checkpoint", name));
  std::uint32_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - 4, 4);
  const std::string_view body(bytes.data(), header_only ? bytes.size() : bytes.size() - 4);
  ArchiveReader r(body, name);
  for (std::size_t k = 0; k < sizeof magic; ++k) (void)r.get<char>("magic");
  CheckpointContents c;
  CheckpointHeader& h = c.header;
  h.format = r.get<std::uint32_t>("format version");
  if (h.format != checkpoint_format)
    throw UserError(fmt::format("checkpoint '{}' has format version {}; this cobeam reads version {}", name, h.format,
                                checkpoint_format));
  if (!header_only && crc32_of(body) != stored)
    throw UserError(fmt::format("checkpoint '{}' is corrupt or truncated (its checksum does not match)", name));
  h.cobeam_version = r.get_string("cobeam version", 256);
  h.git_commit = r.get_string("git commit", 256);
  h.case_hash = r.get<std::uint64_t>("case hash"), h.model_hash = r.get<std::uint64_t>("model hash");
  h.step = r.get<std::int64_t>("step"), h.time = r.get<double>("time");
  if (header_only) return c;
  const auto size = r.get<std::uint64_t>("state size");
  if (size != r.remaining()) r.fail("state", "its size field does not match the file");
  c.payload_offset = body.size() - r.remaining();
  c.payload_size = size;
  c.bytes = std::move(bytes);
  return c;
}

}  // namespace cobeam::io
