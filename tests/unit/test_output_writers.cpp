// The output-writer table (io/output_writers.cpp): which writers a case makes, and at which steps
// each is due. Slice N must belong to frame N, and a writer that reads the observation must be due
// only where the run observes.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "cobeam/io/output_writer.hpp"
#include "cobeam/io/run_settings.hpp"

namespace {

using namespace cobeam;
namespace fs = std::filesystem;

const OutputWriterEntry& entry(const std::string& name) {
  for (const OutputWriterEntry& e : output_writers())
    if (e.name == name) return e;
  throw std::runtime_error("no writer " + name);
}

TEST(OutputWriters, TheTableNamesEachWriterOnce) {
  std::set<std::string> names;
  for (const OutputWriterEntry& e : output_writers()) EXPECT_TRUE(names.insert(e.name).second) << e.name;
  EXPECT_EQ(names, (std::set<std::string>{"series", "frames", "slices", "lammps_dump"}));
}

TEST(OutputWriters, SlicesAreDueWithTheFramesAndTheSeriesWhereTheRunObserves) {
  const fs::path out = fs::temp_directory_path() / "cobeam_test_output_writers";
  fs::remove_all(out);
  fs::create_directories(out);  // as prepare_run_folder does
  Model model;
  model.box.lo = {0, 0, 0}, model.box.hi = {1, 1, 1};
  model.particles.resize(1);
  model.particles.radius[0] = 0.1;
  for (std::int64_t every : {0, 1, 7, 50})
    for (std::int64_t series_every : {1, 3, 100})
      for (std::int64_t last : {0, 1, 49, 50, 123}) {
        RunSettings s;
        s.output.vtu_every = every, s.output.series_every = series_every;
        s.output.slice.enabled = true;
        const OutputContext context{s, model, out};
        const auto frames = entry("frames").make(context);
        const auto slices = entry("slices").make(context);
        const auto series = entry("series").make(context);
        ASSERT_TRUE(frames && slices && series);
        for (std::int64_t step = 0; step <= last; ++step) {
          EXPECT_EQ(slices->due(step, last), frames->due(step, last)) << every << " " << step << " " << last;
          EXPECT_EQ(series->due(step, last), observation_due(s.output, step, last));
          const bool frame_expected = step == 0 || step == last || (every > 0 && step % every == 0);
          EXPECT_EQ(frames->due(step, last), frame_expected) << every << " " << step << " " << last;
        }
      }
  RunSettings without_slice;
  EXPECT_EQ(entry("slices").make(OutputContext{without_slice, model, out}), nullptr);
  fs::remove_all(out);
}

}  // namespace
