// The C++ side of the Python module `seahop` (python/seahop/__init__.py is the API): it runs a `seahop`
// command in-process, through the same CLI11 app and output plumbing as the executable, and returns the
// command's JSON result; plus the vectorised apex step (apex_batch.cpp).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <mutex>

#include <CLI/CLI.hpp>

#include "app.h"
#include "seahop/base/errors.h"

namespace py = pybind11;

void add_apex_batch(py::module_& m);

namespace {

// Ipopt's linear solver (sequential MUMPS) keeps Fortran module state, so two OCP solves at once in one
// process crash it (and the interpreter with it). Commands that solve OCPs therefore run one at a time in
// the Python process; every other command, and the GIL, stay free.
bool solves_ocps(const std::vector<std::string>& args) {
  for (size_t i = 0; i < args.size(); ++i) {
    const bool option = args[i] == "--method" || args[i] == "--motion";
    if ((option && i + 1 < args.size() && args[i + 1] == "ocp") || args[i] == "--method=ocp" ||
        args[i] == "--motion=ocp")
      return true;
  }
  return false;
}

std::mutex ocp_solves;

}  // namespace

PYBIND11_MODULE(_seahop, m) {
  m.doc() = "seahop's compiled core; use the package `seahop`";
  // Bad input raises ValueError with the message the CLI prints after "seahop: "; an output that cannot be
  // written raises OSError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const seahop::cli::OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const seahop::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const CLI::ParseError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.def("commands", [] { return seahop::cli::describe_commands().dump(); },
        "JSON list of every command with its options (name, flag, positional, required, repeatable, default, "
        "help)");
  m.def(
      "run",
      [](const std::vector<std::string>& args, bool write_files, py::object progress) {
        std::string result = "null";
        // The command's progress, called on this thread with the GIL taken for the call. A callback that
        // raises is not called again, and its exception is raised once the command has returned (the
        // library's worker threads cannot be abandoned halfway).
        std::unique_ptr<py::error_already_set> raised;
        seahop::cli::OutputSession session(write_files);
        if (!progress.is_none())
          session.set_progress_callback([&](const std::string& stage, long done, long total) {
            py::gil_scoped_acquire gil;
            if (raised) return;
            try {
              if (total < 0)  // kUnknownTotal: None, as there is no total to draw an ETA from
                progress(done, py::none(), stage);
              else
                progress(done, total, stage);
            } catch (py::error_already_set& e) {
              raised = std::make_unique<py::error_already_set>(std::move(e));
            }
          });
        {
          py::gil_scoped_release nogil;  // commands run for seconds to hours; other Python threads go on
          std::unique_lock<std::mutex> one_at_a_time(ocp_solves, std::defer_lock);
          if (solves_ocps(args)) one_at_a_time.lock();
          const auto app = seahop::cli::make_app();
          seahop::cli::run_command(*app, args, session);
        }
        if (raised) throw std::move(*raised);
        if (session.has_result()) result = session.result().dump();
        return result;
      },
      py::arg("args"), py::arg("write_files"), py::arg("progress") = py::none(),
      "Runs `seahop ARGS...`; returns its JSON result as text ('null' if it has none). Files are written (all "
      "together, once the command has succeeded) only if write_files. progress: None, or f(done, total, stage) "
      "called as the command goes (with --progress on).");
  add_apex_batch(m);
}
