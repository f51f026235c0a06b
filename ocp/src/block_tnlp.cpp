// The Ipopt TNLP adapter: it only scatters the blocks' dense derivatives into Ipopt's triplet matrices
// (sparsity.h).
#include "block_tnlp.h"

#include <algorithm>

#include "sparsity.h"

namespace seahop::ocp::internal {
namespace {

using Ipopt::Index;
using Ipopt::Number;

bool all_finite(const double* v, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

// The class stays private to this file: solve() needs nothing of it but the final point.
class BlockTnlp : public Ipopt::TNLP {
 public:
  BlockTnlp(const Nlp& nlp, const SolverOptions& opt, const Multipliers* warm, FinalPoint* out)
      : nlp_(nlp), opt_(opt), warm_(warm), final_point_(out), hessian_(nlp) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = nlp_.num_variables();
    m = nlp_.num_constraints();
    nnz_jac_g = jacobian_nonzeros(nlp_);
    nnz_h_lag = hessian_.nonzeros();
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
    if (values == nullptr) {
      jacobian_structure(nlp_, iRow, jCol);
      return true;
    }
    Index e = 0;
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
      std::copy(hessian_.rows().begin(), hessian_.rows().end(), iRow);
      std::copy(hessian_.cols().begin(), hessian_.cols().end(), jCol);
      return true;
    }
    std::fill(values, values + nele, 0.0);
    size_t term = 0;
    for (const auto& c : nlp_.costs()) {
      const double w = obj_factor * c.weight;
      if (w != 0.0) add_hessian(term, *c.block, c.vars, x, &w, values);
      ++term;
    }
    for (size_t s = 0; s < nlp_.constraints().size(); ++s, ++term) {
      const auto& c = nlp_.constraints()[s];
      const Number* w = lambda + nlp_.constraint_offset(s);
      if (std::any_of(w, w + c.block->num_outputs(), [](double v) { return v != 0.0; }))
        add_hessian(term, *c.block, c.vars, x, w, values);
    }
    return all_finite(values, nele);
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L, const Number* z_U,
                         Index m, const Number*, const Number* lambda, Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    final_point_->x.assign(x, x + n);
    final_point_->duals.z_lower.assign(z_L, z_L + n);
    final_point_->duals.z_upper.assign(z_U, z_U + n);
    final_point_->duals.lambda.assign(lambda, lambda + m);
    final_point_->objective = obj;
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

  // Adds term t's Hessian of sum_r w[r] * out_r at x into the triplet values.
  void add_hessian(size_t t, const Block& b, const std::vector<int>& vars, const double* x, const double* w,
                   double* values) {
    const int k = b.num_inputs();
    gather(vars, x);
    hess_buf_.resize(static_cast<size_t>(k) * k);
    b.hessian(in_.data(), w, hess_buf_.data());
    hessian_.add(t, hess_buf_.data(), values);
  }

  const Nlp& nlp_;
  SolverOptions opt_;
  const Multipliers* warm_;
  FinalPoint* final_point_;
  HessianSparsity hessian_;
  std::vector<double> in_, out_, jac_buf_, hess_buf_;
};

}  // namespace

Ipopt::SmartPtr<Ipopt::TNLP> make_block_tnlp(const Nlp& nlp, const SolverOptions& opt, const Multipliers* warm,
                                             FinalPoint* out) {
  return new BlockTnlp(nlp, opt, warm, out);
}

}  // namespace seahop::ocp::internal
