#include "plan/maxq.hpp"

namespace sslkit::plan {

std::string describe(const MaxqStats& st) {
  std::string s = "nodes=" + std::to_string(st.nodes) + " completions=" + std::to_string(st.completions) +
                  " outcomes=" + std::to_string(st.outcomes) + " cache_hits=" + std::to_string(st.cache_hits) +
                  " leaves=" + std::to_string(st.heuristic_leaves);
  if (st.budget_exhausted) s += " budget-exhausted";
  return s;
}

}  // namespace sslkit::plan
