// The cutting-plane slab ([output.slice]): slices/slice_NNNNNN.csv at every VTU frame, numbered as
// the frames (measure/slice.hpp has the format; tools/plot_slice.py draws it).
#include <fmt/format.h>

#include "cobeam/core/case_values.hpp"
#include "cobeam/io/output_writer.hpp"
#include "cobeam/io/run_results.hpp"
#include "cobeam/io/run_settings.hpp"
#include "cobeam/measure/slice.hpp"

namespace cobeam {
namespace {

using namespace config;
namespace fs = std::filesystem;

// The request on this model: position and thickness defaulted.
SliceSettings resolve_slice(const OutputSettings::SliceRequest& r, const Model& model) {
  const int a = r.axis;
  return SliceSettings{true, a, r.position.value_or(0.5 * (model.box.lo[a] + model.box.hi[a])),
                       r.thickness.value_or(2.0 * model.particles.mean_radius())};
}

class SliceWriter final : public OutputWriter {
 public:
  SliceWriter(const fs::path& out, SliceSettings slice, std::int64_t every)
      : dir_(out / "slices"), slice_(slice), every_(every) {
    fs::create_directories(dir_);
  }

  // At the frames' steps (io/frame_output.cpp), so that slice N belongs to frame N.
  bool due(std::int64_t step, std::int64_t last) const override {
    return frame_due(every_, step, last);
  }

  void write(const WriterState& s) override {
    write_slice_csv(dir_ / fmt::format("slice_{:06d}.csv", slices_++), slice_, s.model.particles, s.stress(),
                    {s.step, s.time, s.temperature_change});
  }

  void record(RunResults& results) const override { results.slice = slice_; }
  void save(ArchiveWriter& out) const override { out.put<std::int64_t>(slices_); }
  void restore(ArchiveReader& in) override { slices_ = static_cast<int>(in.get<std::int64_t>("slice count")); }

 private:
  fs::path dir_;
  SliceSettings slice_;
  std::int64_t every_;
  int slices_ = 0;
};

void declare_slice_keys(Schema& s) {
  s.add(choice("output.slice.normal", {"none", "x", "y", "z"},
               "Cutting-plane slab written as slices/slice_FRAME.csv with each VTU frame (tools/plot_slice.py)")
            .default_value("none"));
  s.add(real_or_auto("output.slice.position", "m", "Slab plane coordinate along its normal; \"auto\" = box centre")
            .default_value("auto"));
  s.add(real_or_auto("output.slice.thickness", "m", "Slab thickness; \"auto\" = one mean diameter")
            .default_value("auto")
            .positive());
}

void read_slice_keys(const Config& c, OutputSettings& o, Problems& problems) {
  OutputSettings::SliceRequest& s = o.slice;
  s.enabled = c.string("output.slice.normal") != "none";
  s.axis = choose<int>(c, "output.slice.normal", {{"none", 0}, {"x", 0}, {"y", 1}, {"z", 2}});
  if (!c.is_auto("output.slice.position")) s.position = c.real("output.slice.position");
  if (!c.is_auto("output.slice.thickness")) s.thickness = c.real("output.slice.thickness");
  if (!s.enabled && (!c.is_auto("output.slice.position") || !c.is_auto("output.slice.thickness")))
    problems.add(c.where("output.slice"), "output.slice.normal",
                 "a slice position or thickness needs output.slice.normal");
}

}  // namespace

OutputWriterEntry slice_output() {
  return {"slices", declare_slice_keys, read_slice_keys, [](const OutputContext& c) -> std::unique_ptr<OutputWriter> {
            const OutputSettings& o = c.settings.output;
            if (!o.slice.enabled) return nullptr;
            return std::make_unique<SliceWriter>(c.out, resolve_slice(o.slice, c.model), o.vtu_every);
          }};
}

}  // namespace cobeam
