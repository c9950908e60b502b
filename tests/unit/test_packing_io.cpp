// Packing text format: round trip, and every malformed input named with its line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cobeam/core/error.hpp"
#include "cobeam/packing/packing.hpp"

namespace cobeam {
namespace {

namespace fs = std::filesystem;

fs::path temp_file(const std::string& name, const std::string& text = "") {
  const fs::path p = fs::temp_directory_path() / ("cobeam_packing_" + name);
  if (!text.empty()) std::ofstream(p) << text;
  return p;
}

std::string read_error(const std::string& text) {
  try {
    read_packing_text(temp_file("bad.txt", text).string());
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(PackingIo, RoundTripIsExact) {
  Box box;
  box.hi = Vec3(0.01, 0.02, 0.03);
  const Packing p = make_jittered_packing(box, 6, 0.1, 42);
  const fs::path file = temp_file("roundtrip.txt");
  write_packing_text(file.string(), p, "test");
  const Packing q = read_packing_text(file.string());
  ASSERT_EQ(q.size(), p.size());
  EXPECT_EQ(q.box.lo, p.box.lo);
  EXPECT_EQ(q.box.hi, p.box.hi);
  for (std::size_t k = 0; k < p.size(); ++k) {  // 17 significant digits: exact doubles
    EXPECT_EQ(q.centre[k], p.centre[k]);
    EXPECT_EQ(q.radius[k], p.radius[k]);
  }
}

TEST(PackingIo, ErrorsNameTheLine) {
  const std::string header = "# box 0 0 0 1 1 1\n";
  EXPECT_NE(read_error("0.5 0.5 0.5 0.1\n").find(":1: particle line before"), std::string::npos);
  EXPECT_NE(read_error(header + "0.5 0.5 0.5\n").find(":2: expected 'x y z r'"), std::string::npos);
  EXPECT_NE(read_error(header + "0.5 0.5 0.5 0.1 7\n").find(":2: expected four numbers"), std::string::npos);
  EXPECT_NE(read_error(header + "0.5 0.5 0.5 -0.1\n").find(":2: radius must be positive"), std::string::npos);
  EXPECT_NE(read_error(header + "0.5 0.5 1.5 0.1\n").find(":2: centre"), std::string::npos);
  EXPECT_NE(read_error("# box 0 0 0 1 1\n").find(":1: header '# box' needs six numbers"), std::string::npos);
  EXPECT_NE(read_error("# box 0 0 0 1 1 1\n# particles 3\n0.5 0.5 0.5 0.1\n0.2 0.2 0.2 0.1\n")
                .find("header says 3 particles, the file has 2"),
            std::string::npos);
  EXPECT_NE(read_error("# just a comment\n").find("missing header"), std::string::npos);
}

}  // namespace
}  // namespace cobeam

#include "cobeam/packing/packing_binary.hpp"

namespace cobeam {
namespace {

TEST(PackingIo, BinaryRoundTripIsExactAndFormatIsDetected) {
  Box box;
  box.hi = Vec3(0.01, 0.02, 0.03);
  const Packing p = make_jittered_packing(box, 6, 0.1, 42);
  const fs::path file = temp_file("roundtrip.cbp");
  write_packing(file.string(), p);
  EXPECT_EQ(fs::file_size(file), 8u + 4 + 4 + 8 + 48 + 32 * p.size());
  const Packing q = read_packing(file.string());  // detected by its magic
  ASSERT_EQ(q.size(), p.size());
  EXPECT_EQ(q.box.hi, p.box.hi);
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_EQ(q.centre[k], p.centre[k]);
    EXPECT_EQ(q.radius[k], p.radius[k]);
  }
  // Truncated: the error says how many particles the file holds, before reading them.
  fs::resize_file(file, fs::file_size(file) - 16);
  try {
    read_packing(file.string());
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("(32 bytes each: " + std::to_string(p.size() - 1) + " particles)"),
              std::string::npos)
        << e.what();
  }
}

// A count field no file could hold (2^62) is refused from the file's size, before anything is
// allocated for it (this was a std::bad_alloc, exit 3).
TEST(PackingIo, AHugeParticleCountIsRefusedBeforeAllocation) {
  const fs::path file = fs::temp_directory_path() / "cobeam_packing_huge_count.cbp";
  {
    std::ofstream out(file, std::ios::binary);
    const std::uint32_t version = 1, reserved = 0;
    const std::uint64_t count = std::uint64_t{1} << 62;
    const double box[6] = {0, 0, 0, 1, 1, 1}, particle[4] = {0.5, 0.5, 0.5, 0.1};
    out.write("COBEAMPK", 8);
    out.write(reinterpret_cast<const char*>(&version), 4);
    out.write(reinterpret_cast<const char*>(&reserved), 4);
    out.write(reinterpret_cast<const char*>(&count), 8);
    out.write(reinterpret_cast<const char*>(box), sizeof box);
    for (int k = 0; k < 2; ++k) out.write(reinterpret_cast<const char*>(particle), sizeof particle);
  }
  try {
    read_packing(file.string());
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("the header says 4611686018427387904 particles"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace cobeam
