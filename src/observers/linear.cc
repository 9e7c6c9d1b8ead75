// SPDX-License-Identifier: MIT
// `linear`: the linear third-order observer of the observer paper, eq. (40) (Remark 3: eq. (5)
// with every exponent 1), with the gains of section 4.2 as defaults (k1 = 400, k2 = 120000,
// k3 = 8000000, N = 10). Input: the measured joint angles only. Explicit Euler at 1 kHz is
// stable at these gains (|1 + Ts s_i| = 0.914, 0.883, 0.883); details, the initial state and
// the choice of M for tau_hat = M th3~ are in observers/third_order_observer.h.
#include "observers/third_order_observer.h"

namespace armbench {
namespace {

std::vector<ParamSpec> LinearParams() { return ThirdOrderParams(400.0, 120000.0, 8000000.0, 10.0); }

}  // namespace

const ObserverInfo& LinearObserverInfo() {
  static const ObserverInfo info{
      "linear", "linear third-order observer, eq. (40); input: joint angles only", &LinearParams,
      [](PluginSetup s, const ParamValues& p) -> std::unique_ptr<Observer> {
        return std::make_unique<ThirdOrderObserver>(std::move(s), Injection::kLinear,
                                                    ThirdOrderGainsFrom(p));
      }};
  return info;
}

}  // namespace armbench
