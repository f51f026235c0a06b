// The Ipopt TNLP adapter: it only scatters the blocks' dense derivatives into Ipopt's triplet matrices.
#include "seahop/ocp/ipopt_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

namespace seahop::ocp {

std::string to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::solved: return "solved";
    case SolveStatus::acceptable: return "acceptable";
    case SolveStatus::infeasible: return "infeasible";
    case SolveStatus::max_iterations: return "max_iterations";
    case SolveStatus::restoration_failed: return "restoration_failed";
    case SolveStatus::numerical_error: return "numerical_error";
  }
  return "numerical_error";
}

namespace {

using Ipopt::Index;
using Ipopt::Number;

bool all_finite(const double* v, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

class BlockTnlp : public Ipopt::TNLP {
 public:
  BlockTnlp(const Nlp& nlp, const SolverOptions& opt, const Multipliers* warm)
      : nlp_(nlp), opt_(opt), warm_(warm) {
    build_hessian_structure();
  }

  std::vector<double> x_final;
  Multipliers duals_final;
  double obj_final = NAN;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = nlp_.num_variables();
    m = nlp_.num_constraints();
    nnz_jac_g = 0;
    for (const auto& c : nlp_.constraints()) nnz_jac_g += c.block->num_inputs() * c.block->num_outputs();
    nnz_h_lag = static_cast<Index>(h_rows_.size());
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = std::max(nlp_.lower()[i], -kInf);
      x_u[i] = std::min(nlp_.upper()[i], kInf);
    }
    for (size_t s = 0; s < nlp_.constraints().size(); ++s) {
      const auto& c = nlp_.constraints()[s];
      const int off = nlp_.constraint_offset(s);
      for (size_t r = 0; r < c.lo.size(); ++r) {
        g_l[off + r] = std::max(c.lo[r], -kInf);
        g_u[off + r] = std::min(c.hi[r], kInf);
      }
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                          bool init_lambda, Number* lambda) override {
    // Start inside the variable bounds: Ipopt would push it there anyway.
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = std::clamp(nlp_.initial()[i], nlp_.lower()[i], nlp_.upper()[i]);
    if (init_z || init_lambda) {
      if (!warm_) return false;
      if (init_z) {
        std::copy(warm_->z_lower.begin(), warm_->z_lower.end(), z_L);
        std::copy(warm_->z_upper.begin(), warm_->z_upper.end(), z_U);
      }
      if (init_lambda) std::copy(warm_->lambda.begin(), warm_->lambda.begin() + m, lambda);
    }
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = nlp_.objective(x);
    return std::isfinite(f);
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    std::fill(grad, grad + n, 0.0);
    for (const auto& c : nlp_.costs()) {
      const int k = c.block->num_inputs();
      gather(c.vars, x);
      jac_buf_.resize(k);
      double v = 0;
      block_jacobian(*c.block, in_.data(), &v, jac_buf_.data());
      for (int i = 0; i < k; ++i) grad[c.vars[i]] += c.weight * jac_buf_[i];
    }
    return all_finite(grad, n);
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    nlp_.constraint_values(x, g);
    return all_finite(g, m);
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index nele, Index* iRow, Index* jCol,
                  Number* values) override {
    Index e = 0;
    if (values == nullptr) {
      for (size_t s = 0; s < nlp_.constraints().size(); ++s) {
        const auto& c = nlp_.constraints()[s];
        const int off = nlp_.constraint_offset(s);
        for (int r = 0; r < c.block->num_outputs(); ++r)
          for (int v : c.vars) {
            iRow[e] = off + r;
            jCol[e] = v;
            ++e;
          }
      }
      return true;
    }
    for (const auto& c : nlp_.constraints()) {
      const int k = c.block->num_inputs(), m = c.block->num_outputs();
      gather(c.vars, x);
      out_.resize(m);
      jac_buf_.resize(static_cast<size_t>(k) * m);
      block_jacobian(*c.block, in_.data(), out_.data(), jac_buf_.data());
      std::copy(jac_buf_.begin(), jac_buf_.end(), values + e);
      e += k * m;
    }
    return all_finite(values, nele);
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool, Index nele,
              Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {
      std::copy(h_rows_.begin(), h_rows_.end(), iRow);
      std::copy(h_cols_.begin(), h_cols_.end(), jCol);
      return true;
    }
    std::fill(values, values + nele, 0.0);
    size_t term = 0;
    for (const auto& c : nlp_.costs()) {
      const double w = obj_factor * c.weight;
      if (w != 0.0) accumulate_hessian(*c.block, c.vars, x, &w, h_index_[term], values);
      ++term;
    }
    for (size_t s = 0; s < nlp_.constraints().size(); ++s, ++term) {
      const auto& c = nlp_.constraints()[s];
      const Number* w = lambda + nlp_.constraint_offset(s);
      if (std::any_of(w, w + c.block->num_outputs(), [](double v) { return v != 0.0; }))
        accumulate_hessian(*c.block, c.vars, x, w, h_index_[term], values);
    }
    return all_finite(values, nele);
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L, const Number* z_U,
                         Index m, const Number*, const Number* lambda, Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x_final.assign(x, x + n);
    duals_final.z_lower.assign(z_L, z_L + n);
    duals_final.z_upper.assign(z_U, z_U + n);
    duals_final.lambda.assign(lambda, lambda + m);
    obj_final = obj;
  }

 private:
  void gather(const std::vector<int>& vars, const double* x) {
    in_.resize(vars.size());
    for (size_t i = 0; i < vars.size(); ++i) in_[i] = x[vars[i]];
  }

  void block_jacobian(const Block& b, const double* in, double* out, double* jac) const {
    if (opt_.jacobian == JacobianMode::finite_difference)
      finite_difference_jacobian(b, in, out, jac);
    else
      b.jacobian(in, out, jac);
  }

  // The lower triangle of every block's dense Hessian maps onto one entry per distinct (row, col) of the
  // Lagrangian: blocks share variables (the stance duration appears in every interval), and summing here
  // keeps Ipopt's triplet list free of duplicates.
  void build_hessian_structure() {
    std::map<std::pair<int, int>, int> index;
    auto add_term = [&](const std::vector<int>& vars) {
      const int k = static_cast<int>(vars.size());
      std::vector<int> idx(static_cast<size_t>(k) * k, -1);
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) {
          const int r = vars[i], c = vars[j];
          if (r < c || (r == c && i < j)) continue;  // lower triangle; a repeated variable counts once
          auto [it, fresh] = index.emplace(std::make_pair(r, c), static_cast<int>(h_rows_.size()));
          if (fresh) {
            h_rows_.push_back(r);
            h_cols_.push_back(c);
          }
          idx[i * k + j] = it->second;
        }
      h_index_.push_back(std::move(idx));
    };
    for (const auto& c : nlp_.costs()) add_term(c.vars);
    for (const auto& c : nlp_.constraints()) add_term(c.vars);
  }

  void accumulate_hessian(const Block& b, const std::vector<int>& vars, const double* x, const double* w,
                          const std::vector<int>& idx, double* values) {
    const int k = b.num_inputs();
    gather(vars, x);
    hess_buf_.resize(static_cast<size_t>(k) * k);
    b.hessian(in_.data(), w, hess_buf_.data());
    for (int i = 0; i < k * k; ++i)
      if (idx[i] >= 0) values[idx[i]] += hess_buf_[i];
  }

  const Nlp& nlp_;
  SolverOptions opt_;
  const Multipliers* warm_;
  std::vector<Index> h_rows_, h_cols_;
  std::vector<std::vector<int>> h_index_;  // per term (costs first, then constraints)
  std::vector<double> in_, out_, jac_buf_, hess_buf_;
};

std::string status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown";
}

SolveStatus map_status(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return SolveStatus::solved;
    case Ipopt::Solved_To_Acceptable_Level: return SolveStatus::acceptable;
    case Ipopt::Infeasible_Problem_Detected: return SolveStatus::infeasible;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded: return SolveStatus::max_iterations;
    case Ipopt::Restoration_Failed: return SolveStatus::restoration_failed;
    default: return SolveStatus::numerical_error;
  }
}

}  // namespace

void retain_freed_heap_memory() {
#if defined(__GLIBC__)
  constexpr int kBytes = 256 << 20;
  mallopt(M_MMAP_THRESHOLD, kBytes);
  mallopt(M_TRIM_THRESHOLD, kBytes);
  mallopt(M_TOP_PAD, 64 << 20);
#endif
}

Summary solve(const Nlp& nlp, const SolverOptions& opt, std::vector<double>* x, Multipliers* duals,
              const Multipliers* warm) {
  Summary sum;
  const auto t0 = std::chrono::steady_clock::now();
  if (warm && !warm->fits(nlp)) warm = nullptr;
  try {
    Ipopt::SmartPtr<BlockTnlp> tnlp = new BlockTnlp(nlp, opt, warm);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->RethrowNonIpoptException(false);
    auto o = app->Options();
    o->SetStringValue("sb", "yes");  // no banner
    o->SetIntegerValue("print_level", opt.print_level);
    o->SetStringValue("linear_solver", opt.linear_solver);
    if (opt.linear_solver == "mumps") {
      o->SetIntegerValue("mumps_pivot_order", opt.mumps_pivot_order);
      o->SetIntegerValue("mumps_mem_percent", opt.mumps_mem_percent);
      o->SetIntegerValue("mumps_permuting_scaling", opt.mumps_permuting_scaling);
    }
    o->SetNumericValue("tol", opt.tol);
    o->SetNumericValue("constr_viol_tol", opt.constr_viol_tol);
    o->SetNumericValue("acceptable_tol", opt.acceptable_tol);
    o->SetIntegerValue("max_iter", opt.max_iter);
    o->SetIntegerValue("min_refinement_steps", opt.min_refinement_steps);
    o->SetStringValue("nlp_scaling_method", opt.nlp_scaling);
    o->SetStringValue("honor_original_bounds", opt.honor_original_bounds ? "yes" : "no");
    o->SetNumericValue("bound_relax_factor", opt.bound_relax_factor);
    o->SetNumericValue("max_cpu_time", opt.max_cpu_time_s);
    o->SetStringValue("hessian_approximation",
                      opt.hessian == HessianMode::exact ? "exact" : "limited-memory");
    if (opt.warm_start || warm) {
      o->SetNumericValue("mu_init", opt.mu_init);
      o->SetNumericValue("bound_push", 1e-6);
      o->SetNumericValue("bound_frac", 1e-6);
      if (!warm && opt.bound_mult_init_mu_based) o->SetStringValue("bound_mult_init_method", "mu-based");
    }
    if (warm) {  // primal-dual warm start from a neighbouring solution
      o->SetStringValue("warm_start_init_point", "yes");
      o->SetNumericValue("warm_start_bound_push", 1e-9);
      o->SetNumericValue("warm_start_bound_frac", 1e-9);
      o->SetNumericValue("warm_start_slack_bound_push", 1e-9);
      o->SetNumericValue("warm_start_slack_bound_frac", 1e-9);
      o->SetNumericValue("warm_start_mult_bound_push", 1e-9);
    }
    // Initialize("") reads no ipopt.opt from the working directory: results do not depend on where one runs.
    Ipopt::ApplicationReturnStatus st = app->Initialize("");
    if (st == Ipopt::Solve_Succeeded) st = app->OptimizeTNLP(Ipopt::GetRawPtr(tnlp));
    sum.ipopt_status = status_name(st);
    sum.status = map_status(st);
    if (IsValid(app->Statistics())) sum.iterations = app->Statistics()->IterationCount();
    if (!tnlp->x_final.empty()) {
      sum.objective = tnlp->obj_final;
      sum.constraint_violation = nlp.max_violation(tnlp->x_final.data());
      if (x) *x = tnlp->x_final;
      if (duals) *duals = tnlp->duals_final;
    } else {
      sum.objective = NAN;
      sum.constraint_violation = NAN;
      if (sum.success()) sum.status = SolveStatus::numerical_error;
    }
  } catch (const std::exception& e) {
    sum.status = SolveStatus::numerical_error;
    sum.ipopt_status = std::string("exception: ") + e.what();
  } catch (...) {  // Ipopt's own exceptions do not derive from std::exception
    sum.status = SolveStatus::numerical_error;
    sum.ipopt_status = "exception";
  }
  sum.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace seahop::ocp
