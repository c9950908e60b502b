// A packing read from a file (text, or binary .cbp: docs/packing-format.md).
#include "cobeam/core/case_values.hpp"
#include "cobeam/packing/packing_binary.hpp"
#include "cobeam/packing/packing_source.hpp"

#include <filesystem>

namespace cobeam {
namespace {

class FileSource final : public PackingSource {
 public:
  explicit FileSource(std::string file) : file_(std::move(file)) {}
  Packing make(std::string*) const override { return read_packing(file_); }
  // A binary file's size fixes its count (32 bytes a particle); a text file's lines are of any length.
  std::size_t particle_estimate() const override {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(file_, ec);
    return !ec && file_.ends_with(".cbp") && size > 64 ? static_cast<std::size_t>((size - 64) / 32) : 0;
  }

 private:
  std::string file_;
};

}  // namespace

Component<PackingSourcePtr> file_source_component() {
  return {"file", "a packing file",
          [](config::Schema& s, const std::string& table) {
            s.add(config::string(table + ".file",
                                 "Packing file (text format, docs/packing-format.md); relative to the case file")
                      .optional()
                      .relative_to_case_file());
          },
          [](const config::Config& c, const std::string& table, config::Problems& problems) -> PackingSourcePtr {
            const std::string key = table + ".file";
            if (!c.has(key)) {
              problems.add(c.where(table), key, "packing.source = \"file\" needs packing.file");
              return nullptr;
            }
            return std::make_shared<FileSource>(relative_to_case(c, c.string(key)));
          }};
}

}  // namespace cobeam
