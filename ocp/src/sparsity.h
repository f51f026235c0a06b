#pragma once
// Ipopt's triplet structure of the constraint Jacobian and of the Lagrangian's Hessian, and the scatter of
// the blocks' dense Hessians into it. Private to the ocp module.
#include <cstddef>
#include <vector>

#include "seahop/ocp/nlp.h"

namespace seahop::ocp::internal {

// Every constraint block's dense Jacobian, row-major, one set after the other (the order in which the
// adapter copies the blocks' Jacobians).
int jacobian_nonzeros(const Nlp& nlp);
void jacobian_structure(const Nlp& nlp, int* rows, int* cols);

// The lower triangle of every block's dense Hessian maps onto one entry per distinct (row, col) of the
// Lagrangian: blocks share variables (the stance duration appears in every interval), and summing here
// keeps Ipopt's triplet list free of duplicates.
class HessianSparsity {
 public:
  // Terms: the cost terms first, then the constraint sets.
  explicit HessianSparsity(const Nlp& nlp);
  int nonzeros() const { return static_cast<int>(rows_.size()); }
  const std::vector<int>& rows() const { return rows_; }
  const std::vector<int>& cols() const { return cols_; }
  // Adds term t's dense Hessian (row-major, inputs x inputs) into the triplet values.
  void add(size_t t, const double* dense, double* values) const {
    const std::vector<int>& idx = index_[t];
    for (size_t i = 0; i < idx.size(); ++i)
      if (idx[i] >= 0) values[idx[i]] += dense[i];
  }

 private:
  std::vector<int> rows_, cols_;
  std::vector<std::vector<int>> index_;  // per term: triplet entry of each dense entry (-1: upper triangle)
};

}  // namespace seahop::ocp::internal
