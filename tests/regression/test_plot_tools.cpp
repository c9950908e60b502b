// tools/plot_slice.py on a slice CSV written here in the agreed format (measure/slice.cpp): it draws a
// PNG for each field, and a malformed file gives a non-zero exit and a message naming file and line.
// What the figure tools share (tools/figure_style.py): --out picks the format by its extension, and
// the title is the case's title key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <fmt/format.h>

#include "support/shell.hpp"

namespace {

namespace fs = std::filesystem;
using cobeam::test::shell;

const char* kHeader =
    "id,u_m,v_m,x_m,y_m,z_m,radius_m,phase,alive,stress_first_invariant_Pa,stress_mean_Pa,stress_von_mises_Pa,"
    "stress_xx_Pa,stress_yy_Pa,stress_zz_Pa,stress_yz_Pa,stress_xz_Pa,stress_xy_Pa,temperature_change_K";

// A 12 x 12 square slab normal to x: a compressed disc of phase 1 (radius L/4) in a matrix in
// tension, two removed particles. Returns the text; `bad_line` (1-based, > 2) gets a broken cell.
std::string slice_text(int bad_line = 0) {
  const double L = 0.1, r = L / 24;
  std::string text =
      "# slice normal x at 0.05 m, thickness 0.00833 m, step 100, time 0.0002 s, temperature_change 10 K, "
      "in-plane axes y z\n";
  text += std::string(kHeader) + "\n";
  int id = 0;
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j < 12; ++j, ++id) {
      const double y = (2 * i + 1) * r, z = (2 * j + 1) * r;
      const int phase = std::hypot(y - L / 2, z - L / 2) < L / 4 ? 1 : 0;
      const int alive = id == 5 || id == 77 ? 0 : 1;
      const double trace = phase ? -45e6 : 13e6;
      const std::string x = 3 + id == bad_line ? "not-a-number" : "0.05";
      text += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},0,0,0,0,0,0,{}\n", id, y, z, x, y, z, 0.95 * r, phase,
                          alive, trace, trace / 3, std::abs(trace) / 2, -30.0 * y / L);
    }
  }
  return text;
}

fs::path write_slice(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "cobeam_plot_tools";
  fs::create_directories(dir);
  const fs::path file = dir / name;
  fs::remove(file);
  std::ofstream(file) << text;
  return file;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const std::string kPlot = std::string(COBEAM_PYTHON) + " " + COBEAM_SOURCE_DIR + "/tools/plot_slice.py ";

TEST(PlotSlice, DrawsEachFieldAsPng) {
  const fs::path csv = write_slice("slice.csv", slice_text());
  const fs::path png = fs::path(csv).replace_extension(".png");
  fs::remove(png);
  auto r = shell(kPlot + csv.string() + " --outline-phases");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(png)) << r.output;
  EXPECT_GT(fs::file_size(png), 1000u);
  for (const char* field : {"mean", "von_mises", "temperature"}) {
    const fs::path out = csv.parent_path() / (std::string("slice_") + field + ".png");
    fs::remove(out);
    r = shell(kPlot + csv.string() + " --field " + field + " --no-positive-part --out " + out.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(fs::exists(out)) << field;
  }
}

TEST(PlotSlice, MalformedFileNamesFileAndLine) {
  // Line 10 of the file is the 8th particle row: its x_m cell is not a number.
  const fs::path bad = write_slice("bad_cell.csv", slice_text(10));
  auto r = shell(kPlot + bad.string());
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(bad.string() + ":10:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not-a-number"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(fs::path(bad).replace_extension(".png")));

  // A row cut short.
  std::string text = slice_text();
  const std::size_t row3 = text.find("\n2,");
  text.insert(text.find('\n', row3 + 1), "\n3,0.01");
  const fs::path short_row = write_slice("short_row.csv", text);
  r = shell(kPlot + short_row.string());
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(short_row.string() + ":6:"), std::string::npos) << r.output;

  // No comment line.
  const fs::path no_comment = write_slice("no_comment.csv", std::string(kHeader) + "\n");
  r = shell(kPlot + no_comment.string());
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(no_comment.string() + ":1:"), std::string::npos) << r.output;

  r = shell(kPlot + (bad.parent_path() / "missing.csv").string());
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("missing.csv"), std::string::npos) << r.output;
}

// The format follows --out's extension (PDF and SVG as vectors, their text kept as text), an
// unknown one is refused before anything is drawn, and the title is the case's `title` from the
// run folder's summary.json (the slice lying in RUN/slices/), else the run folder's name.
TEST(Figures, OutFormatAndTitleFromTheCase) {
  const fs::path run = fs::temp_directory_path() / "cobeam_figures" / "run_folder";
  fs::remove_all(run.parent_path());
  fs::create_directories(run / "slices");
  const fs::path csv = run / "slices" / "slice_000001.csv";
  std::ofstream(csv) << slice_text();

  const fs::path svg = run / "untitled.svg";
  auto r = shell(kPlot + csv.string() + " --out " + svg.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::string text = slurp(svg);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("run_folder"), std::string::npos) << "no summary.json: the run folder's name is the title";

  std::ofstream(run / "summary.json") << R"({"case": {"title": "Fibre in a hot matrix"}})";
  r = shell(kPlot + csv.string() + " --out " + svg.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  text = slurp(svg);
  EXPECT_NE(text.find("Fibre in a hot matrix"), std::string::npos);
  EXPECT_NE(text.find("step 100"), std::string::npos) << "the slab's step in the title";

  const fs::path pdf = run / "slice.pdf";
  r = shell(kPlot + csv.string() + " --out " + pdf.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(slurp(pdf).substr(0, 5), "%PDF-");

  const fs::path jpg = run / "slice.jpg";
  r = shell(kPlot + csv.string() + " --out " + jpg.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(".png, .pdf, .svg"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(jpg));
}

}  // namespace

namespace {

// tools/plot_series.py draws a static run (one row per equilibrium, no dt) as well as an explicit
// one: it once failed with KeyError 'dt' on a static run.
TEST(PlotSeries, DrawsStaticAndExplicitRuns) {
  const fs::path dir = fs::temp_directory_path() / "cobeam_plot_series";
  fs::remove_all(dir);
  for (const std::string solver : {"static", "explicit"}) {
    const fs::path out = dir / solver;
    const auto run = shell(fmt::format("{} run {}/examples/01_silica_cte/case.toml --out {} --quiet "
                                       "--set packing.ls.particles=300 --set 'solver=\"{}\"' --max-steps 200",
                                       COBEAM_BINARY, COBEAM_SOURCE_DIR, out.string(), solver));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const auto plot = shell(fmt::format("{} {}/tools/plot_series.py {}", COBEAM_PYTHON, COBEAM_SOURCE_DIR, out.string()));
    EXPECT_EQ(plot.exit_code, 0) << solver << ": " << plot.output;
    EXPECT_GT(fs::file_size(out / "series.png"), 10000u) << solver;
  }
}

}  // namespace
