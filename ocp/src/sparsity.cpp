#include "sparsity.h"

#include <map>
#include <utility>

namespace seahop::ocp::internal {

int jacobian_nonzeros(const Nlp& nlp) {
  int n = 0;
  for (const auto& c : nlp.constraints()) n += c.block->num_inputs() * c.block->num_outputs();
  return n;
}

void jacobian_structure(const Nlp& nlp, int* rows, int* cols) {
  int e = 0;
  for (size_t s = 0; s < nlp.constraints().size(); ++s) {
    const auto& c = nlp.constraints()[s];
    const int off = nlp.constraint_offset(s);
    for (int r = 0; r < c.block->num_outputs(); ++r)
      for (int v : c.vars) {
        rows[e] = off + r;
        cols[e] = v;
        ++e;
      }
  }
}

HessianSparsity::HessianSparsity(const Nlp& nlp) {
  std::map<std::pair<int, int>, int> index;
  auto add_term = [&](const std::vector<int>& vars) {
    const int k = static_cast<int>(vars.size());
    std::vector<int> idx(static_cast<size_t>(k) * k, -1);
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) {
        const int r = vars[i], c = vars[j];
        if (r < c || (r == c && i < j)) continue;  // lower triangle; a repeated variable counts once
        auto [it, fresh] = index.emplace(std::make_pair(r, c), static_cast<int>(rows_.size()));
        if (fresh) {
          rows_.push_back(r);
          cols_.push_back(c);
        }
        idx[i * k + j] = it->second;
      }
    index_.push_back(std::move(idx));
  };
  for (const auto& c : nlp.costs()) add_term(c.vars);
  for (const auto& c : nlp.constraints()) add_term(c.vars);
}

}  // namespace seahop::ocp::internal
