// seahop.apex_batch: the apex step of `seahop apex` over arrays of motion start times and amplitudes, on
// threads, without the GIL. The scalar options are resolved by the same functions as the command's, and
// each element is checked with the command's rule for --t0 and --amp (the message names the element).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include <nlohmann/json.hpp>

#include "common.h"
#include "seahop/base/errors.h"
#include "seahop/models/simulator.h"
#include "seahop/parallel/batch.h"

namespace py = pybind11;

namespace {

using seahop::InputError;

double number_or_nan(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

py::dict apex_batch(const std::string& preset, const std::string& config, const std::vector<std::string>& set,
                    const std::string& apex, const std::string& alpha_td, const std::string& motion, double rtol,
                    py::array_t<double, py::array::c_style | py::array::forcecast> t0_in,
                    py::array_t<double, py::array::c_style | py::array::forcecast> amp_in, int threads,
                    py::object progress) {
  if (t0_in.size() != amp_in.size()) throw InputError("t0, amp: expected arrays of one shape");
  const std::vector<double> t0(t0_in.data(), t0_in.data() + t0_in.size());
  const std::vector<double> amp(amp_in.data(), amp_in.data() + amp_in.size());
  const size_t n = t0.size();
  std::vector<double> x(n), xdot(n), y(n), lk(n);
  std::vector<std::string> status(n);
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
    for (size_t i = 0; i < n; ++i) {
      const std::string at = "[" + std::to_string(i) + "]";
      if (!std::isfinite(t0[i]) || t0[i] < 0) throw InputError("--t0" + at + ": expected a time >= 0 [s]");
      if (!std::isfinite(amp[i])) throw InputError("--amp" + at + ": expected a finite amplitude [m]");
      if (amp[i] < p.La_min || amp[i] > p.La_max)
        throw InputError("--amp" + at + " " + std::to_string(amp[i]) + ": outside the actuator travel [La_min, La_max] = [" +
                         std::to_string(p.La_min) + ", " + std::to_string(p.La_max) + "] m");
    }
    alpha = seahop::cli::resolve_touchdown_angle(p, a[0], a[1], alpha_td);
    seahop::StepOptions opt;
    opt.rtol = rtol;
    if (threads < 0 || threads > 256) throw InputError("threads: expected 0 (all cores) .. 256");
    const int nt = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    auto step = [&](int i) {
      const auto r = seahop::apex_step(p, a[0], a[1], alpha,
                                       seahop::ActuatorProfile::step(mc, t0[i], amp[i], p.v_max, p.a_max), opt);
      const nlohmann::json j = to_json(r);  // the values `seahop apex --json` gives (null -> NaN)
      x[i] = number_or_nan(j["apex_out"]["x"]);
      xdot[i] = number_or_nan(j["apex_out"]["xdot"]);
      y[i] = number_or_nan(j["apex_out"]["y"]);
      lk[i] = number_or_nan(j["min_spring_length"]);
      status[i] = j["status"].get<std::string>();
    };
    // progress(done, total, "apex_batch") about every 0.2 s and at the end, on the calling thread, with the
    // GIL held only for the call. An exception from the callback stops the batch.
    auto last = std::chrono::steady_clock::now();
    seahop::parallel::OnDone on_done;
    if (!progress.is_none())
      on_done = [&](int d, int total) {
        const auto now = std::chrono::steady_clock::now();
        if (d < total && now - last < std::chrono::milliseconds(200)) return;
        last = now;
        py::gil_scoped_acquire gil;
        progress(d, total, "apex_batch");
      };
    // Dynamic scheduling: steps with no touchdown are much cheaper than full stances.
    seahop::parallel::run_on_threads(static_cast<int>(n), nt, step, on_done);
  }
  py::dict out;
  out["x"] = py::array_t<double>(n, x.data());
  out["xdot"] = py::array_t<double>(n, xdot.data());
  out["y"] = py::array_t<double>(n, y.data());
  out["min_spring_length"] = py::array_t<double>(n, lk.data());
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
