#pragma once
// The checkpoint file of a run folder (checkpoint/state.bin): a header that says what run and
// state it holds, the state as a flat archive (core/binary_archive.hpp), and a CRC-32 (zlib) of
// everything before it. It is written to a temporary file, synced to disk and renamed over the
// previous one, so a kill at any moment leaves the previous good checkpoint. Reading refuses, as
// a UserError with the path, a file that is not a checkpoint, one of another format version or
// cobeam version, a truncated or corrupt one, and one of another run (case or model).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace cobeam::io {

struct CheckpointHeader {
  std::uint32_t format = 0;       // checkpoint_format below when written by this build
  std::string cobeam_version;     // COBEAM_VERSION
  std::string git_commit;         // of the build; another commit may differ in the last bits
  std::uint64_t case_hash = 0;    // of the resolved case (every key and default)
  std::uint64_t model_hash = 0;   // of the model as built (particles, bonds, springs)
  std::int64_t step = 0;          // the state after this step
  double time = 0;                // s
};

inline constexpr std::uint32_t checkpoint_format = 1;

/// Writes header + payload durably and atomically; UserError when it cannot.
void write_checkpoint_file(const std::filesystem::path& path, const CheckpointHeader& header,
                           const std::string& payload);

struct CheckpointContents {
  CheckpointHeader header;
  std::string bytes;  // the whole file; the state is a view into it (it is not copied)
  std::size_t payload_offset = 0, payload_size = 0;
  std::string_view payload() const { return std::string_view(bytes).substr(payload_offset, payload_size); }
};

/// Reads and checks the file's integrity (magic, format, version, checksum). header_only: reads
/// the header alone, unchecked by the checksum (a quick look before the model is built).
CheckpointContents read_checkpoint_file(const std::filesystem::path& path, bool header_only = false);

}  // namespace cobeam::io
