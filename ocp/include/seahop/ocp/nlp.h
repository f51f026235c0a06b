#pragma once
// A nonlinear program assembled from small blocks (the ifopt/towr pattern): named variable sets with bounds
// and an initial guess, constraint sets and cost terms, each a block of a few inputs (a subset of the
// variables) and a few outputs that evaluates its own values, dense Jacobian and dense Hessian. The solver
// adapter only scatters these dense blocks into the sparse matrices Ipopt wants.
#include <memory>
#include <string>
#include <vector>

namespace seahop::ocp {

// Bounds at or beyond this magnitude mean "no bound" (Ipopt's default nlp_*_bound_inf is 1e19).
constexpr double kInf = 1e20;

// A smooth map R^n_in -> R^n_out. Implementations: AutoDiffBlock (autodiff_block.h) for any templated functor.
class Block {
 public:
  Block(int n_in, int n_out) : n_in_(n_in), n_out_(n_out) {}
  virtual ~Block() = default;
  int num_inputs() const { return n_in_; }
  int num_outputs() const { return n_out_; }

  virtual void eval(const double* in, double* out) const = 0;
  // Values and the dense Jacobian, row-major n_out x n_in.
  virtual void jacobian(const double* in, double* out, double* jac) const = 0;
  // Dense Hessian (row-major n_in x n_in, symmetric) of sum_r w[r] * out_r.
  virtual void hessian(const double* in, const double* w, double* hess) const = 0;

 private:
  int n_in_, n_out_;
};

// Central finite differences of a block's Jacobian (step h_rel * max(1, |x|)); the reference for the AD
// Jacobian in the tests and the "finite-difference Jacobian" option of the solver.
void finite_difference_jacobian(const Block& b, const double* in, double* out, double* jac,
                                double h_rel = 1e-6);

struct ConstraintSet {
  std::string name;
  std::shared_ptr<const Block> block;
  std::vector<int> vars;         // variable index of each block input
  std::vector<double> lo, hi;    // bounds of each output (lo == hi: equality)
};

struct CostTerm {
  std::string name;
  std::shared_ptr<const Block> block;  // one output
  std::vector<int> vars;
  double weight = 1.0;
};

class Nlp {
 public:
  // Appends n variables named `name` with common bounds and initial value; returns the first index.
  int add_variables(const std::string& name, int n, double lo, double hi, double init);
  void set_bounds(int i, double lo, double hi);
  void set_initial(int i, double v) { x0_[i] = v; }
  void add_constraint(ConstraintSet c);
  void add_cost(CostTerm c);

  int num_variables() const { return static_cast<int>(x0_.size()); }
  int num_constraints() const { return num_constraints_; }
  const std::vector<double>& lower() const { return lo_; }
  const std::vector<double>& upper() const { return hi_; }
  const std::vector<double>& initial() const { return x0_; }
  std::vector<double>& initial() { return x0_; }
  const std::vector<ConstraintSet>& constraints() const { return constraints_; }
  const std::vector<CostTerm>& costs() const { return costs_; }
  // Offset of constraint set i in the stacked constraint vector.
  int constraint_offset(size_t i) const { return offsets_[i]; }

  double objective(const double* x) const;
  void constraint_values(const double* x, double* g) const;
  // Largest violation of any variable bound or constraint bound at x (0 when feasible).
  double max_violation(const double* x) const;
  // Name of the variable set holding variable i (for messages).
  std::string variable_name(int i) const;

 private:
  std::vector<double> lo_, hi_, x0_;
  std::vector<std::pair<int, std::string>> var_sets_;  // (first index, name)
  std::vector<ConstraintSet> constraints_;
  std::vector<int> offsets_;
  std::vector<CostTerm> costs_;
  int num_constraints_ = 0;
};

}  // namespace seahop::ocp
