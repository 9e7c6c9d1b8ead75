// SPDX-License-Identifier: MIT
#include "runner/record.h"

namespace armbench {

RecordLayout RecordLayout::Make(int n, const std::vector<std::string>& observer_ids,
                                const std::vector<std::string>& signal_names,
                                bool external_torque) {
  RecordLayout L;
  L.n = n;
  L.observer_ids = observer_ids;
  L.signal_names = signal_names;
  auto block = [&](const std::string& prefix) {
    int first = static_cast<int>(L.names.size());
    for (int j = 1; j <= n; ++j) L.names.push_back(prefix + std::to_string(j));
    return first;
  };
  L.t = 0;
  L.names.push_back("t");
  L.q = block("q");
  L.qd = block("qd");
  L.q_meas = block("q_meas");
  L.tau = block("tau");
  L.ref = block("ref");
  for (const auto& id : observer_ids) {
    L.tau_hat.push_back(block(id + ".tau_hat"));
    L.qd_hat.push_back(block(id + ".qd_hat"));
  }
  L.tau_cmd = block("tau_cmd");
  L.e = block("e");
  for (const auto& s : signal_names) L.signal.push_back(block("ctrl." + s));
  if (external_torque) {
    L.tau_ext = block("tau_ext");
    L.contact = static_cast<int>(L.names.size());
    L.names.push_back("contact");
    for (const auto& id : observer_ids) L.tau_ext_hat.push_back(block(id + ".tau_ext_hat"));
  }
  L.cols = static_cast<int>(L.names.size());
  return L;
}

}  // namespace armbench
