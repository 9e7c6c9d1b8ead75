// SPDX-License-Identifier: MIT
// `stsmo`: the third-order super-twisting sliding-mode torque observer of the observer paper,
// eq. (5), with the gains of section 4.2 as defaults (k1 = 50, k2 = 700, k3 = 1800, N = 10).
// Input: the measured joint angles only. The equations, the explicit-Euler discretisation, the
// initial state and the choice of M for tau_hat = M th3~ are in observers/third_order_observer.h.
#include "observers/third_order_observer.h"

namespace armbench {
namespace {

std::vector<ParamSpec> StsmoParams() { return ThirdOrderParams(50.0, 700.0, 1800.0, 10.0); }

}  // namespace

const ObserverInfo& StsmoInfo() {
  static const ObserverInfo info{
      "stsmo",
      "third-order super-twisting sliding-mode observer, eq. (5); input: joint angles only",
      &StsmoParams, [](PluginSetup s, const ParamValues& p) -> std::unique_ptr<Observer> {
        return std::make_unique<ThirdOrderObserver>(std::move(s), Injection::kSuperTwisting,
                                                    ThirdOrderGainsFrom(p));
      }};
  return info;
}

}  // namespace armbench
