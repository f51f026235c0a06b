// seahop.apex_batch: seahop::apex_batch (reach/apex_batch.h), the apex step of `seahop apex` over arrays of
// motion start times and amplitudes on threads, without the GIL. The scalar options are resolved by the same
// functions as the command's, and each element is checked with the command's rule for --t0 and --amp (the
// message names the element).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <thread>

#include "common.h"
#include "option_checks.h"
#include "seahop/base/errors.h"
#include "seahop/models/simulator.h"
#include "seahop/reach/apex_batch.h"

namespace py = pybind11;

namespace {

using seahop::InputError;

py::dict apex_batch(const std::string& preset, const std::string& config, const std::vector<std::string>& set,
                    const std::string& apex, const std::string& alpha_td, const std::string& motion, double rtol,
                    py::array_t<double, py::array::c_style | py::array::forcecast> t0_in,
                    py::array_t<double, py::array::c_style | py::array::forcecast> amp_in, int threads,
                    py::object progress) {
  if (t0_in.size() != amp_in.size()) throw InputError("t0, amp: expected arrays of one shape");
  const std::vector<double> t0(t0_in.data(), t0_in.data() + t0_in.size());
  const std::vector<double> amp(amp_in.data(), amp_in.data() + amp_in.size());
  const size_t n = t0.size();
  seahop::ApexBatchResult r;
  double alpha = 0;
  {
    py::gil_scoped_release nogil;
    seahop::cli::ParamOptions po;
    po.preset = preset;
    po.config = config;
    po.overrides = set;
    const seahop::Params p = po.resolve();
    const auto a = seahop::cli::parse_list(apex, "--apex", 2);
    if (!(rtol > 0 && rtol < 1e-2)) throw InputError("--rtol: expected a tolerance in (0, 1e-2)");
    const seahop::MotionClass mc = seahop::parse_motion_class(motion);
    seahop::check_apex_batch_inputs(p, t0.data(), amp.data(), n);  // before the angle, as the command does
    alpha = seahop::cli::resolve_touchdown_angle(p, a[0], a[1], alpha_td);
    seahop::StepOptions opt;
    opt.rtol = rtol;
    if (threads < 0 || threads > 256)
      throw InputError("threads=" + std::to_string(threads) + ": expected 0 (every core) .. 256");
    const int nt = seahop::cli::threads_or_every_core(threads);
    // progress(done, total, "apex_batch") about every 0.2 s and at the end, on the calling thread, with the
    // GIL held only for the call. An exception from the callback stops the batch.
    auto last = std::chrono::steady_clock::now();
    std::function<void(int, int)> on_done;
    if (!progress.is_none())
      on_done = [&](int d, int total) {
        const auto now = std::chrono::steady_clock::now();
        if (d < total && now - last < std::chrono::milliseconds(200)) return;
        last = now;
        py::gil_scoped_acquire gil;
        progress(d, total, "apex_batch");
      };
    r = seahop::apex_batch(p, a[0], a[1], alpha, mc, t0.data(), amp.data(), n, opt, nt, on_done);
  }
  std::vector<std::string> status;
  status.reserve(n);
  for (const seahop::StepStatus s : r.status) status.push_back(seahop::to_string(s));
  py::dict out;
  out["x"] = py::array_t<double>(n, r.x.data());
  out["xdot"] = py::array_t<double>(n, r.xdot.data());
  out["y"] = py::array_t<double>(n, r.y.data());
  out["min_spring_length"] = py::array_t<double>(n, r.min_spring_length.data());
  out["status"] = status;
  out["alpha_td_deg"] = alpha * 180 / M_PI;
  return out;
}

}  // namespace

void add_apex_batch(py::module_& m) {
  m.def("apex_batch", &apex_batch, py::arg("preset"), py::arg("config"), py::arg("set"), py::arg("apex"),
        py::arg("alpha_td"), py::arg("motion"), py::arg("rtol"), py::arg("t0"), py::arg("amp"), py::arg("threads"),
        py::arg("progress"), "flat arrays x, xdot, y, min_spring_length, a list of statuses, and alpha_td_deg");
}
