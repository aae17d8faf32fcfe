#include "ltl2cbf/barrier/state_layout.hpp"

namespace ltl2cbf::barrier {

std::vector<std::string> coordinate_names(const std::vector<std::string>& agent_names) {
  std::vector<std::string> out;
  for (const std::string& a : agent_names) {
    out.push_back(a + ".x");
    out.push_back(a + ".y");
  }
  return out;
}

}  // namespace ltl2cbf::barrier
