#include "seahop/ocp/nlp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seahop::ocp {

void finite_difference_jacobian(const Block& b, const double* in, double* out, double* jac, double h_rel) {
  const int n = b.num_inputs(), m = b.num_outputs();
  std::vector<double> x(in, in + n), fp(m), fm(m);
  b.eval(in, out);
  for (int c = 0; c < n; ++c) {
    const double h = h_rel * std::max(1.0, std::abs(in[c]));
    x[c] = in[c] + h;
    b.eval(x.data(), fp.data());
    x[c] = in[c] - h;
    b.eval(x.data(), fm.data());
    x[c] = in[c];
    for (int r = 0; r < m; ++r) jac[r * n + c] = (fp[r] - fm[r]) / (2.0 * h);
  }
}

int Nlp::add_variables(const std::string& name, int n, double lo, double hi, double init) {
  const int first = num_variables();
  var_sets_.emplace_back(first, name);
  lo_.insert(lo_.end(), n, lo);
  hi_.insert(hi_.end(), n, hi);
  x0_.insert(x0_.end(), n, init);
  return first;
}

void Nlp::set_bounds(int i, double lo, double hi) {
  lo_.at(i) = lo;
  hi_.at(i) = hi;
}

void Nlp::add_constraint(ConstraintSet c) {
  const int m = c.block->num_outputs();
  if (static_cast<int>(c.vars.size()) != c.block->num_inputs() || static_cast<int>(c.lo.size()) != m ||
      static_cast<int>(c.hi.size()) != m)
    throw std::logic_error("constraint set '" + c.name + "': inputs/bounds do not match its block");
  for (int v : c.vars)
    if (v < 0 || v >= num_variables())
      throw std::logic_error("constraint set '" + c.name + "': variable index out of range");
  offsets_.push_back(num_constraints_);
  num_constraints_ += m;
  constraints_.push_back(std::move(c));
}

void Nlp::add_cost(CostTerm c) {
  if (c.block->num_outputs() != 1 || static_cast<int>(c.vars.size()) != c.block->num_inputs())
    throw std::logic_error("cost term '" + c.name + "': a cost block has one output and one index per input");
  costs_.push_back(std::move(c));
}

namespace {
void gather(const std::vector<int>& vars, const double* x, std::vector<double>& in) {
  in.resize(vars.size());
  for (size_t i = 0; i < vars.size(); ++i) in[i] = x[vars[i]];
}
}  // namespace

double Nlp::objective(const double* x) const {
  double f = 0;
  std::vector<double> in;
  for (const auto& c : costs_) {
    gather(c.vars, x, in);
    double v = 0;
    c.block->eval(in.data(), &v);
    f += c.weight * v;
  }
  return f;
}

void Nlp::constraint_values(const double* x, double* g) const {
  std::vector<double> in;
  for (size_t i = 0; i < constraints_.size(); ++i) {
    gather(constraints_[i].vars, x, in);
    constraints_[i].block->eval(in.data(), g + offsets_[i]);
  }
}

double Nlp::max_violation(const double* x) const {
  double v = 0;
  for (int i = 0; i < num_variables(); ++i) v = std::max({v, lo_[i] - x[i], x[i] - hi_[i]});
  std::vector<double> g(num_constraints_);
  constraint_values(x, g.data());
  for (size_t i = 0; i < constraints_.size(); ++i)
    for (size_t r = 0; r < constraints_[i].lo.size(); ++r) {
      const double gi = g[offsets_[i] + r];
      if (!std::isfinite(gi)) return INFINITY;
      v = std::max({v, constraints_[i].lo[r] - gi, gi - constraints_[i].hi[r]});
    }
  return v;
}

std::string Nlp::variable_name(int i) const {
  std::string name;
  for (const auto& [first, n] : var_sets_)
    if (first <= i) name = n + "[" + std::to_string(i - first) + "]";
  return name;
}

}  // namespace seahop::ocp
