#include "python_run.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <csignal>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "cobeam/core/interrupt.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/io/case_reader.hpp"
#include "cobeam/packing/packing_binary.hpp"
#include "cobeam/packing/packing_source.hpp"
#include "cobeam/sim/calibration_run.hpp"
#include "cobeam/sim/case_run.hpp"

namespace py = pybind11;

namespace cobeam::python {
namespace {

// What Python sees of a ProgressReport, with the wall time since the run started.
struct Progress {
  std::string stage;
  std::int64_t done = 0, total = 0;
  double simulated_time = 0, wall_seconds = 0;
};

// Thrown through a static run to stop it (a static run writes no checkpoint).
struct StopRequested {};

// The progress hook a Python run gives the library. It takes the GIL only when a report is due, and
// then also looks for Ctrl-C that reached Python (during the packing, or any time in a static run:
// an explicit run's loop catches the signal itself). An error, or the callback's exception, is
// kept and stops the run: an explicit one at its next step's checkpoint, a static one at once.
class PythonProgress {
 public:
  PythonProgress(py::object callback, double interval) : callback_(std::move(callback)), interval_(interval) {}

  void operator()(const ProgressReport& r) {
    const double now = std::chrono::duration<double>(Clock::now() - start_).count();
    if (r.done < r.total && now < next_) return;
    next_ = now + interval_;
    py::gil_scoped_acquire gil;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!callback_.is_none()) callback_(Progress{r.stage, r.done, r.total, r.simulated_time, now});
    } catch (py::error_already_set& e) {
      error_ = std::make_shared<py::error_already_set>(std::move(e));
      if (std::string_view(r.stage) == "explicit") request_interrupt(SIGINT);
      else throw StopRequested{};
    }
  }
  // After the run, with the GIL held: the kept error raised again.
  void raise_kept() const {
    if (error_) throw py::error_already_set(*error_);
  }

 private:
  using Clock = std::chrono::steady_clock;
  py::object callback_;
  double interval_, next_ = 0;
  Clock::time_point start_ = Clock::now();
  std::shared_ptr<py::error_already_set> error_;
};

void set_up(int threads, bool quiet) {
#ifdef _OPENMP
  if (threads > 0) omp_set_num_threads(threads);
#else
  if (threads > 1) log::warn("built without OpenMP: threads={} ignored, running on 1 thread", threads);
#endif
  log::set_level(quiet ? log::Level::warn : log::Level::info);
}

// A run (or its resumption) with its run.log, the GIL released; the callback's or Ctrl-C's error,
// if one stopped it, raised in its place.
template <class Work>
void run_in_folder(Work&& work, py::object callback, double interval) {
  auto progress = std::make_shared<PythonProgress>(std::move(callback), interval);
  CaseRunOptions options;
  options.progress = [progress](const ProgressReport& r) { (*progress)(r); };
  try {
    run_with_log([&] {
      py::gil_scoped_release release;
      try {
        return work(options);
      } catch (const StopRequested&) {
        log::record("stopped: by the Python side");
        return RunResults{};
      }
    });
  } catch (const RunInterrupted&) {
    progress->raise_kept();  // the callback's error or Ctrl-C caught on the Python side, if either stopped it
    throw;
  }
  progress->raise_kept();
}

py::tuple packing_arrays(const Packing& p) {
  const auto n = static_cast<py::ssize_t>(p.size());
  py::array_t<double> centres({n, py::ssize_t{3}}), radii(n), lo(3), hi(3);
  auto c = centres.mutable_unchecked<2>();
  auto r = radii.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    for (py::ssize_t d = 0; d < 3; ++d) c(i, d) = p.centre[k][static_cast<int>(d)];
    r(i) = p.radius[k];
  }
  for (py::ssize_t d = 0; d < 3; ++d) {
    lo.mutable_at(d) = p.box.lo[static_cast<int>(d)];
    hi.mutable_at(d) = p.box.hi[static_cast<int>(d)];
  }
  return py::make_tuple(centres, radii, lo, hi);
}

Packing packing_from_arrays(const py::array_t<double, py::array::c_style | py::array::forcecast>& centres,
                            const py::array_t<double, py::array::c_style | py::array::forcecast>& radii,
                            const py::array_t<double, py::array::c_style | py::array::forcecast>& lo,
                            const py::array_t<double, py::array::c_style | py::array::forcecast>& hi) {
  if (centres.ndim() != 2 || centres.shape(1) != 3) throw py::value_error("centres must have the shape (N, 3)");
  if (radii.ndim() != 1 || radii.shape(0) != centres.shape(0))
    throw py::value_error(fmt::format("radii must have the shape ({},), one per centre", centres.shape(0)));
  if (lo.size() != 3 || hi.size() != 3) throw py::value_error("the box is two points of 3 coordinates (lo, hi)");
  Packing p;
  p.box.lo = Vec3(lo.at(0), lo.at(1), lo.at(2));
  p.box.hi = Vec3(hi.at(0), hi.at(1), hi.at(2));
  auto c = centres.unchecked<2>();
  for (py::ssize_t i = 0; i < centres.shape(0); ++i) {
    p.centre.emplace_back(c(i, 0), c(i, 1), c(i, 2));
    p.radius.push_back(radii.at(i));
  }
  return p;
}

}  // namespace

void bind_runs(py::module_& m) {
  py::class_<Progress>(m, "Progress", "Where a run stands, as a progress callback hears it")
      .def_readonly("stage", &Progress::stage, "'explicit' (done counts steps) or 'static' (increments)")
      .def_readonly("done", &Progress::done)
      .def_readonly("total", &Progress::total)
      .def_readonly("simulated_time", &Progress::simulated_time, "s")
      .def_readonly("wall_seconds", &Progress::wall_seconds, "s since the run started")
      .def("__repr__", [](const Progress& p) {
        return fmt::format("Progress({} {}/{}, t = {:.6g} s, {:.1f} s)", p.stage, p.done, p.total, p.simulated_time,
                           p.wall_seconds);
      });

  m.def(
      "run",
      [](const std::string& file, const std::vector<std::string>& overrides, const std::string& out, int threads,
         std::int64_t max_steps, std::int64_t stop_at_step, py::object progress, double interval, bool quiet) {
        set_up(threads, quiet);
        run_in_folder(
            [&](CaseRunOptions o) {
              o.max_steps = max_steps, o.stop_at_step = stop_at_step, o.resumable = true;
              return run_case_file(file, overrides, out, o);
            },
            std::move(progress), interval);
      },
      py::arg("file"), py::arg("overrides"), py::arg("out"), py::arg("threads"), py::arg("max_steps"),
      py::arg("stop_at_step"), py::arg("progress"), py::arg("interval"), py::arg("quiet"));
  m.def(
      "resume",
      [](const std::string& out, int threads, std::int64_t stop_at_step, py::object progress, double interval,
         bool quiet) {
        set_up(threads, quiet);
        run_in_folder(
            [&](CaseRunOptions o) {
              o.stop_at_step = stop_at_step;
              return resume_case_run(out, o);
            },
            std::move(progress), interval);
      },
      py::arg("out"), py::arg("threads"), py::arg("stop_at_step"), py::arg("progress"), py::arg("interval"),
      py::arg("quiet"));
  m.def(
      "pack",
      [](const std::string& file, const std::vector<std::string>& overrides, int threads, bool quiet) {
        set_up(threads, quiet);
        Packing packing;
        {
          py::gil_scoped_release release;
          packing = make_packing(as_case_error([&] { return io::read_packing_case(file, overrides); }).packing);
        }
        return packing_arrays(packing);
      },
      py::arg("file"), py::arg("overrides"), py::arg("threads"), py::arg("quiet"));
  m.def(
      "calibrate",
      [](const std::string& file, const std::vector<std::string>& overrides, const std::string& out, int threads,
         bool quiet) {
        set_up(threads, quiet);
        nlohmann::json record;
        {
          py::gil_scoped_release release;
          const io::CalibrationCase cc = as_case_error([&] { return io::read_calibration_case(file, overrides); });
          record = run_calibration(cc.settings, out, cc.config.resolved());
        }
        return record.dump();
      },
      py::arg("file"), py::arg("overrides"), py::arg("out"), py::arg("threads"), py::arg("quiet"));
  m.def(
      "read_packing", [](const std::string& path) { return packing_arrays(read_packing(path)); }, py::arg("path"));
  m.def(
      "write_packing",
      [](const std::string& path, const py::array_t<double, py::array::c_style | py::array::forcecast>& centres,
         const py::array_t<double, py::array::c_style | py::array::forcecast>& radii,
         const py::array_t<double, py::array::c_style | py::array::forcecast>& lo,
         const py::array_t<double, py::array::c_style | py::array::forcecast>& hi, const std::string& comment) {
        write_packing(path, packing_from_arrays(centres, radii, lo, hi), comment);
      },
      py::arg("path"), py::arg("centres"), py::arg("radii"), py::arg("lo"), py::arg("hi"), py::arg("comment"));
}

}  // namespace cobeam::python
