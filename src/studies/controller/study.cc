// The controller study's report over the variants of one scenario (one controller each):
// the regulation metrics table, the explicit torque bound of eq. (22) for the saturated laws
// and whether it held, and the claims ledger C1-C6 plus the stability check (S).
// Absolute settling times depend on the arm's inertia, which the paper does not give; the
// ordering claims are judged on ordering, and the paper's seconds are shown beside ours.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "math/synchronization.h"
#include "model/gravity_bound.h"
#include "studies/claims.h"
#include "studies/observer/paper_values.h"
#include "studies/reports.h"

namespace armbench {
using nlohmann::json;

namespace {

bool Saturated(const std::string& kind) {
  return kind == "sofpd_s" || kind == "sofpd" || kind == "sopd" || kind == "sopd_s";
}

Eigen::VectorXd VecOr(const json& params, const char* key, int n, double fallback) {
  Eigen::VectorXd v = Eigen::VectorXd::Constant(n, fallback);
  if (params.contains(key))
    for (int j = 0; j < n; ++j) v[j] = params[key][j].get<double>();
  return v;
}

std::string Fmt(const json& v, const char* fmt = "%.3f") {
  if (v.is_null()) return "never";
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, v.get<double>());
  return buf;
}

std::string FmtVec(const json& v, const char* fmt = "%.3f") {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " ") + Fmt(x, fmt);
  return s;
}

}  // namespace

Eigen::VectorXd PlantGravityBounds(const Scenario& s) {
  if (s.n > 3) return {};
  // kappa_g of eq. (8) for the plant, over a dense grid (exact for n <= 3 at this density).
  NominalDynamics plant(LoadMjcf(s.model, s.file + ": model"), FrictionParams::Zero(s.n));
  return GravityBounds(plant, 73);
}

std::string ControllerStudyReport(const Scenario& parent, const std::vector<ChildResult>& runs,
                                  json& report, const Eigen::VectorXd* kappa_given) {
  const int n = parent.n;
  json kappa = nullptr;
  const Eigen::VectorXd kappa_g = kappa_given ? *kappa_given : PlantGravityBounds(parent);
  if (kappa_g.size() == n) kappa = std::vector<double>(kappa_g.data(), kappa_g.data() + n);
  report["kappa_g"] = kappa;
  if (n == 3) report["kappa_g_paper"] = std::vector<double>(paper::kKappaG, paper::kKappaG + 3);

  std::map<std::string, const ChildResult*> by_kind;
  json table = json::object();
  std::string text;
  char buf[512];
  text += "Controller study: " + parent.name + " (torque limits: " + parent.torque_limit + ")\n";
  if (!kappa.is_null())
    text += "kappa_g (max |g_i(q)|, dense grid): " + FmtVec(kappa, "%.4f") + " N m\n";
  text += "settling = first time after which |e_i| stays within " +
          Fmt(json(100 * parent.settle_tolerance), "%.0f") + "% of |e_i(0)|\n\n";
  std::snprintf(buf, sizeof(buf), "%-10s %-23s %-7s %-19s %-9s %-9s %-23s %-8s %-23s %-5s\n", "run",
                "settling j1..n [s]", "spread", "overshoot j1..n [%]", "IAE sum", "|e(T)|max",
                "peak |tau_cmd| j1..n", "t>max", "bound (22) j1..n", "held");
  text += buf;
  for (const auto& c : runs) {
    const std::string& label = c.spec.label;
    if (!c.failure.empty()) {
      text += label + ": FAILED: " + c.failure + "\n";
      table[label] = {{"failed", c.failure}};
      continue;
    }
    const Scenario& s = c.run->scenario;
    by_kind.emplace(s.controller.kind, &c);
    const json& sp = c.metrics["setpoint"];
    const json& tq = c.metrics["torque"];
    json row;
    row["controller"] = s.controller.kind;
    row["settling_time"] = sp["settling_time"];
    row["settling_spread"] = sp["settling_spread"];
    row["settling_time_all"] = sp["settling_time_all"];
    row["precision_time"] = sp["precision_time"];
    row["overshoot_percent"] = sp["overshoot_percent"];
    row["iae"] = sp["iae"];
    row["final_error"] = sp["final_error"];
    row["peak_abs_tau_cmd"] = tq["peak_abs_cmd"];
    row["fraction_cmd_above_limit"] = tq["fraction_cmd_above_limit"];
    row["sync_error_max"] = sp.value("sync_error_max", json(nullptr));
    double iae = 0, fin = 0, frac = 0;
    for (const auto& x : sp["iae"]) iae += x.get<double>();
    for (const auto& x : sp["final_error"]) fin = std::max(fin, std::fabs(x.get<double>()));
    for (const auto& x : tq["fraction_cmd_above_limit"]) frac = std::max(frac, x.get<double>());
    std::string bound_text = "-", held_text = "-";
    if (Saturated(s.controller.kind) && kappa_g.size() == n && n >= 2) {
      const json& p = s.controller.params;
      const Eigen::VectorXd kp = VecOr(p, "kp", n, 0), kd = VecOr(p, "kd", n, 0),
                            ke = VecOr(p, "ke", n, 0);
      const double lambda = p.value("lambda", 0.0);
      const Eigen::VectorXd bound = TorqueBound(kappa_g, kp, kd, ke, lambda);
      bool held = true;
      for (int j = 0; j < n; ++j)
        held = held && tq["peak_abs_cmd"][j].get<double>() <= bound[j] + 1e-9;
      row["bound_eq22"] = std::vector<double>(bound.data(), bound.data() + n);
      row["bound_eq22_held"] = held;
      bound_text = FmtVec(row["bound_eq22"], "%.2f");
      held_text = held ? "yes" : "NO";
    }
    table[label] = row;
    std::snprintf(buf, sizeof(buf),
                  "%-10s %-23s %-7s %-19s %-9.4f %-9.2e %-23s %-8.3f %-23s %-5s\n", label.c_str(),
                  FmtVec(sp["settling_time"], "%.3f").c_str(), Fmt(sp["settling_spread"]).c_str(),
                  FmtVec(sp["overshoot_percent"], "%.1f").c_str(), iae, fin,
                  FmtVec(tq["peak_abs_cmd"], "%.2f").c_str(), frac, bound_text.c_str(),
                  held_text.c_str());
    text += buf;
  }
  report["runs"] = table;

  // Claims ledger.
  json claims = json::array();
  auto settle_all = [&](const ChildResult* c) {
    return c->metrics["setpoint"]["settling_time_all"];
  };
  auto spread = [&](const ChildResult* c) { return c->metrics["setpoint"]["settling_spread"]; };
  auto slower = [](const json& a, const json& b) {  // a slower than b (never settling is slowest)
    if (a.is_null()) return !b.is_null();
    return !b.is_null() && a.get<double>() > b.get<double>();
  };
  const ChildResult* sofpd_s = by_kind.count("sofpd_s") ? by_kind["sofpd_s"] : nullptr;
  if (sofpd_s) {
    const json& row = table[sofpd_s->spec.label];
    bool in_limits = true;
    for (int j = 0; j < n; ++j)
      in_limits =
          in_limits && row["peak_abs_tau_cmd"][j].get<double>() <= sofpd_s->run->layout.tau_max[j];
    const bool held = row.value("bound_eq22_held", false);
    claims.push_back(Claim(
        "C1", "SOFPD+S keeps |tau_i| <= tau_max_i and within bound (22) at all times",
        "inside tau_max = [50 30 30] N m",
        "peak |tau| " + FmtVec(row["peak_abs_tau_cmd"], "%.2f") + " N m; bound (22) " +
            (row.contains("bound_eq22") ? FmtVec(row["bound_eq22"], "%.2f") : std::string("n/a")),
        in_limits && held));
    const json ts = settle_all(sofpd_s), sp = spread(sofpd_s);
    const bool together =
        !ts.is_null() && !sp.is_null() && sp.get<double>() <= 0.25 * ts.get<double>();
    claims.push_back(Claim("C3",
                           "SOFPD+S brings all joints to q_d together (rule: spread <= 25% of the "
                           "slowest joint's settling time)",
                           "all three at about 0.8 s",
                           "settling " + FmtVec(sofpd_s->metrics["setpoint"]["settling_time"]) +
                               " s, spread " + Fmt(sp) + " s",
                           together));
  }
  if (sofpd_s && by_kind.count("lopd_s")) {
    const ChildResult* l = by_kind["lopd_s"];
    std::string ratios;
    bool twice = true, exceeds = false;
    for (int j = 0; j < n; ++j) {
      const double a = l->metrics["torque"]["peak_abs_cmd"][j],
                   b = sofpd_s->metrics["torque"]["peak_abs_cmd"][j];
      const double ratio = b > 0 ? a / b : INFINITY;
      twice = twice && ratio >= 2.0;
      exceeds = exceeds || a > l->run->layout.tau_max[j];
      std::snprintf(buf, sizeof(buf), "%s%.2f", ratios.empty() ? "" : " ", ratio);
      ratios += buf;
    }
    claims.push_back(Claim("C2",
                           "LOPD+S needs more than about twice the SOFPD+S torque and exceeds "
                           "tau_max (rule: peak ratio >= 2 on every joint, tau_max exceeded)",
                           "more than 2x, far above tau_max",
                           "peak ratio LOPD+S/SOFPD+S per joint " + ratios + "; LOPD+S peak " +
                               FmtVec(l->metrics["torque"]["peak_abs_cmd"], "%.1f") + " N m",
                           twice && exceeds));
  }
  if (sofpd_s && by_kind.count("sopd")) {
    const ChildResult* c = by_kind["sopd"];
    const bool ok =
        slower(settle_all(c), settle_all(sofpd_s)) && slower(spread(c), spread(sofpd_s));
    claims.push_back(Claim("C4", "SOPD+ is slower and less synchronized than SOFPD+S",
                           "SOPD+ joints at about 2, 2.4, 3 s vs 0.8 s",
                           "SOPD+ settling " + FmtVec(c->metrics["setpoint"]["settling_time"]) +
                               " s (spread " + Fmt(spread(c)) + ") vs SOFPD+S " +
                               FmtVec(sofpd_s->metrics["setpoint"]["settling_time"]) +
                               " s (spread " + Fmt(spread(sofpd_s)) + ")",
                           ok));
  }
  if (sofpd_s && by_kind.count("sopd_s")) {
    const ChildResult* c = by_kind["sopd_s"];
    claims.push_back(Claim("C5", "SOPD+S reaches q_d later than SOFPD+S", "about 1 s vs 0.8 s",
                           "SOPD+S all joints by " + Fmt(settle_all(c)) + " s vs SOFPD+S " +
                               Fmt(settle_all(sofpd_s)) + " s",
                           slower(settle_all(c), settle_all(sofpd_s))));
  }
  if (sofpd_s && by_kind.count("sofpd")) {
    const ChildResult* c = by_kind["sofpd"];
    const bool ok =
        slower(settle_all(c), settle_all(sofpd_s)) || slower(spread(c), spread(sofpd_s));
    claims.push_back(Claim(
        "C6", "SOFPD+ is slower or less synchronized than SOFPD+S with the same gains",
        "faster response and better synchronization with the sync term",
        "SOFPD+ all by " + Fmt(settle_all(c)) + " s (spread " + Fmt(spread(c)) + ") vs SOFPD+S " +
            Fmt(settle_all(sofpd_s)) + " s (spread " + Fmt(spread(sofpd_s)) + ")",
        ok));
  }
  {
    std::string ours;
    bool all = true;
    for (const auto& c : runs) {
      if (!c.failure.empty()) {
        all = false;
        ours += (ours.empty() ? "" : "; ") + c.spec.label + " failed";
        continue;
      }
      double worst = 0;
      bool ok = true;
      for (const auto& t : c.metrics["setpoint"]["precision_time"]) {
        if (t.is_null())
          ok = false;
        else
          worst = std::max(worst, t.get<double>());
      }
      ok = ok && worst <= 10.0;
      all = all && ok;
      ours += (ours.empty() ? "" : "; ") + c.spec.label + " " +
              (ok ? Fmt(json(worst)) + " s" : std::string("not within 10 s"));
    }
    claims.push_back(Claim("S",
                           "every controller reaches |e| < " +
                               Fmt(json(parent.precision_band), "%g") +
                               " rad on every joint within 10 s and stays there",
                           "all stable (Theorem 1 / LaSalle)", ours, all));
  }
  report["claims"] = claims;
  text +=
      "\nClaims ledger (controller paper; times depend on the unpublished inertia, ordering is "
      "judged):\n";
  text += FormatClaims(claims);
  return text;
}

}  // namespace armbench
