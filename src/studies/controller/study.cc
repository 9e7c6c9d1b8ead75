// SPDX-License-Identifier: MIT
// The controller study over the variants of one scenario (one controller each): the regulation
// metrics table, the a-priori torque bound of eq. (22) each controller states (and whether it
// held), and the claims ledger C1-C6 plus the stability check (S).
// Absolute settling times depend on the arm's inertia, which the paper does not give; the
// ordering claims are judged on ordering, and the paper's seconds are shown beside ours.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>

#include "core/error.h"
#include "core/number_text.h"
#include "math/synchronization.h"
#include "model/gravity_bound.h"
#include "references/setpoint.h"
#include "scenario/json_path.h"
#include "studies/claims.h"
#include "studies/controller/claim_rules.h"
#include "studies/controller/controller_study.h"
#include "studies/controller/paper_values.h"
#include "studies/controller/regulation_measures.h"
#include "studies/controller/robustness/controller_robustness.h"
#include "studies/controller/setpoint_draws.h"
#include "studies/paper_setup.h"
#include "studies/study.h"

namespace armbench {
using nlohmann::json;

namespace {

std::string Fmt(const json& v, const char* fmt = "%.3f") {
  if (v.is_null()) return "never";
  return ReadableNumber(fmt, v.get<double>());
}

std::string FmtVec(const json& v, const char* fmt = "%.3f") {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " ") + Fmt(x, fmt);
  return s;
}

// ---- load-time shape --------------------------------------------------------------------

void ControllerAccepts(const Scenario& s, const std::string& file) {
  const bool single = s.variants.is_null() && s.sweep.is_null();
  if (s.variants.is_null())
    throw InputError(file, "report",
                     "controller_study needs variants (one controller each, setpoint reference); "
                     "this scenario has " +
                         std::string(single ? "a single run" : "a sweep") +
                         "; use report none, or observer_table2 / sweep where they apply");
  // Every variant, with its set applied as the batch applies it, regulates to a set-point.
  // (An override that does not apply is the batch's error to report, with its own message.)
  for (const auto& v : s.variants) {
    if (!v.is_object() || !v.contains("name") || !v["name"].is_string()) continue;
    json doc = s.raw;
    try {
      if (v.contains("set") && v["set"].is_object())
        for (auto it = v["set"].begin(); it != v["set"].end(); ++it)
          SetJsonPath(doc, it.key(), it.value(), file);
    } catch (const InputError&) {
      continue;
    }
    if (!(doc.contains("reference") && doc["reference"].is_object() &&
          doc["reference"].contains("kind") && doc["reference"]["kind"].is_string() &&
          IsSetpointKind(doc["reference"]["kind"].get<std::string>())))
      throw InputError(file + ": variants " + v["name"].get<std::string>(), "report",
                       "controller_study needs a setpoint reference in every variant");
  }
}

// ---- per run ----------------------------------------------------------------------------

// The synchronization error and the headline settling criterion (studies/controller/
// regulation_measures.h): from the stream made for the run, else from its kept record.
json MeasuresOf(const RunView& run) {
  if (const auto* stream = dynamic_cast<const RegulationMeasures*>(run.stream))
    return stream->Finish();
  return RegulationMeasures::Of(run.record, run.scenario.timestep, {PaperMatchedBand()},
                                claim_rules::kCoupledErrorLambda);
}

// kappa_g of eq. (8) of each plant of the batch, computed once on a copy of the run's plant
// model: n <= 3 on the dense grid of 73 points per joint (exact at this density), a larger arm
// on the densest grid of at most kMaxGridPoints points (at least 4 per joint) then the compass
// refinement of GravityBounds: a sampled maximum over [-pi, pi)^n, which contains every
// joint's range, so the bound is at least the sup over the ranges.
constexpr double kMaxGridPoints = 3e5;

int GravityGridSamples(int n) {
  if (n <= 3) return 73;
  return std::max(4, static_cast<int>(std::floor(std::pow(kMaxGridPoints, 1.0 / n))));
}

class GravityBoundsOnce {
 public:
  Eigen::VectorXd Get(const RunView& run) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = done_.find(run.scenario.model);
    if (it != done_.end()) return it->second;
    NominalDynamics plant(MjModelPtr(mj_copyModel(nullptr, run.plant.get())),
                          FrictionParams::Zero(run.scenario.n));
    return done_[run.scenario.model] = GravityBounds(plant, GravityGridSamples(run.scenario.n));
  }

 private:
  std::mutex mutex_;
  std::map<std::string, Eigen::VectorXd> done_;
};

PostRunHook ControllerAnalysis(const Scenario&) {
  auto bounds = std::make_shared<GravityBoundsOnce>();
  PostRunHook hook([bounds](const RunView& run, RunAnalysis& out) {
    const int n = run.scenario.n;
    if (run.setpoint && n >= 2) {
      const json m = MeasuresOf(run);
      const json& band = m["bands"][0];
      out.metrics["setpoint"]["sync_error_max"] = m["sync_error_max"];
      out.metrics["setpoint"]["settling_matched"] = {
          {"criterion", "|e_i| <= " + band["label"].get<std::string>()},
          {"settling_time", band["settling_time"]},
          {"settling_time_all", band["settling_time_all"]},
          {"settling_spread", band["settling_spread"]}};
    }
    const Eigen::VectorXd kappa = bounds->Get(run);
    out.study["kappa_g"] = kappa.size() == n ? VectorJson(kappa) : json(nullptr);
    std::optional<Eigen::VectorXd> bound;
    if (kappa.size() == n && n >= 2) bound = run.controller.TorqueBound(kappa);
    out.study["bound_eq22"] = bound ? VectorJson(*bound) : json(nullptr);
  });
  hook.needs_record = false;  // the synchronization error streams
  hook.stream = [](const PreparedRun& run) -> std::unique_ptr<RowAccumulator> {
    if (!run.reference->IsSetpoint() || run.scenario.n < 2) return nullptr;
    return std::make_unique<RegulationMeasures>(run.record_layout, run.scenario.timestep,
                                                std::vector<SettleBand>{PaperMatchedBand()},
                                                claim_rules::kCoupledErrorLambda);
  };
  return hook;
}

// ---- the table ---------------------------------------------------------------------------

// One run's row of the table (report.runs.<label>) and its printed line.
json TableRow(const ChildResult& c, std::string& text) {
  const int n = c.scenario.n;
  const json& sp = c.metrics["setpoint"];
  const json& tq = c.metrics["torque"];
  json row;
  row["controller"] = c.scenario.controller.kind;
  row["settling_time"] = sp["settling_time"];
  row["settling_spread"] = sp["settling_spread"];
  row["settling_time_all"] = sp["settling_time_all"];
  if (sp.contains("settling_matched")) {  // the headline criterion, flat: one page row each
    row["settling_time_matched"] = sp["settling_matched"]["settling_time"];
    row["settling_time_all_matched"] = sp["settling_matched"]["settling_time_all"];
    row["settling_spread_matched"] = sp["settling_matched"]["settling_spread"];
  }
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
  const json bound = c.study.value("bound_eq22", json(nullptr));
  if (!bound.is_null()) {
    bool held = true;
    for (int j = 0; j < n; ++j)
      held = held && tq["peak_abs_cmd"][j].get<double>() <= bound[j].get<double>() + 1e-9;
    row["bound_eq22"] = bound;
    row["bound_eq22_held"] = held;
    bound_text = FmtVec(row["bound_eq22"], "%.2f");
    held_text = held ? "yes" : "NO";
  }
  char buf[512];
  std::snprintf(buf, sizeof(buf), "%-10s %-23s %-7s %-19s %-9.4f %-9.2e %-23s %-8.3f %-23s %-5s\n",
                c.spec.label.c_str(), FmtVec(sp["settling_time"], "%.3f").c_str(),
                Fmt(sp["settling_spread"]).c_str(), FmtVec(sp["overshoot_percent"], "%.1f").c_str(),
                iae, fin, FmtVec(tq["peak_abs_cmd"], "%.2f").c_str(), frac, bound_text.c_str(),
                held_text.c_str());
  text += buf;
  return row;
}

// ---- settling times under the headline criterion -----------------------------------------

// What the paper says of each controller's arrival at q_d (section 4), in its own terms.
std::string PaperArrival(const std::string& kind) {
  if (kind == "sofpd_s") return "all three joints at q_d at about 0.8 s (sim. 2, 3)";
  if (kind == "sopd") return "joints at q_d at about 2, 2.4 and 3 s (sim. 2)";
  if (kind == "sopd_s") return "all three at about 1 s (sim. 3)";
  if (kind == "lopd_s") return "convergence speed similar to SOFPD+S (sim. 1; no seconds)";
  if (kind == "sofpd") return "slower response than SOFPD+S (sim. 4; no seconds)";
  return "-";
}

// The headline row (criterion matched to how the paper reads its figures) and the 2 % row of
// every successful run.
std::string SettlingSection(const Scenario& parent, const std::vector<ChildResult>& runs) {
  const SettleBand headline = PaperMatchedBand();
  std::string text =
      "\nSettling times. Headline criterion: |e_i| <= " + headline.label +
      ", chosen to match how the paper reads \"reaches q_d\"\noff error plots spanning pi rad "
      "(1e-2 rad is where such a curve meets its zero line). Second row:\nwithin " +
      Fmt(json(100 * parent.settle_tolerance), "%.0f") +
      "% of |e_i(0)|, the criterion of the table above and of the claims.\n";
  char buf[512];
  std::snprintf(buf, sizeof(buf), "%-10s %-9s %-23s %-8s %s\n", "run", "criterion",
                "settling j1..n [s]", "all [s]", "paper's wording");
  text += buf;
  for (const auto& c : runs) {
    if (!c.failure.empty()) continue;
    const json& sp = c.metrics["setpoint"];
    if (sp.contains("settling_matched")) {
      const json& m = sp["settling_matched"];
      std::snprintf(buf, sizeof(buf), "%-10s %-9s %-23s %-8s %s\n", c.spec.label.c_str(),
                    headline.label.c_str(), FmtVec(m["settling_time"]).c_str(),
                    Fmt(m["settling_time_all"]).c_str(),
                    PaperArrival(c.scenario.controller.kind).c_str());
      text += buf;
    }
    const std::string band = Fmt(json(100 * parent.settle_tolerance), "%.0f") + "%";
    std::snprintf(buf, sizeof(buf), "%-10s %-9s %-23s %s\n",
                  sp.contains("settling_matched") ? "" : c.spec.label.c_str(), band.c_str(),
                  FmtVec(sp["settling_time"]).c_str(), Fmt(sp["settling_time_all"]).c_str());
    text += buf;
  }
  return text;
}

// ---- the claims (data; formatted last) ----------------------------------------------------

struct Ledger {
  int n;
  std::map<std::string, const ChildResult*> by_kind;  // successful runs by controller
  const json& table;
  const ChildResult* Kind(const char* kind) const {
    auto it = by_kind.find(kind);
    return it == by_kind.end() ? nullptr : it->second;
  }
};

json SettleAll(const ChildResult* c) { return c->metrics["setpoint"]["settling_time_all"]; }
json Spread(const ChildResult* c) { return c->metrics["setpoint"]["settling_spread"]; }
json SettleEach(const ChildResult* c) { return c->metrics["setpoint"]["settling_time"]; }
// "; at |e_i| <= 1e-2 rad: t1 t2 t3 s" (the headline criterion) of c, and "vs t1 t2 t3 s" of
// `versus` when given; "" without it.
std::string AtHeadline(const ChildResult* c, const ChildResult* versus = nullptr) {
  const json& sp = c->metrics["setpoint"];
  if (!sp.contains("settling_matched")) return "";
  std::string s = "; at " + sp["settling_matched"]["criterion"].get<std::string>() + ": " +
                  FmtVec(sp["settling_matched"]["settling_time"]) + " s";
  if (versus && versus->metrics["setpoint"].contains("settling_matched"))
    s += " vs " + FmtVec(versus->metrics["setpoint"]["settling_matched"]["settling_time"]) + " s";
  return s;
}
std::string Percent(double fraction) { return Fmt(json(100 * fraction), "%g") + "%"; }
// The run's settling band as the rules name it ("2%"): metrics.settle_tolerance.
std::string Band(const ChildResult* c) { return Percent(c->scenario.settle_tolerance); }
bool Slower(const json& a, const json& b) { return claim_rules::Worse(a, b); }
std::string Seconds(double t) { return Fmt(json(t), "%g"); }
std::string PaperTauMax() {
  std::string s;
  for (double t : paper::kTauMax) s += (s.empty() ? "" : " ") + Seconds(t);
  return "[" + s + "]";
}

json C1(const Ledger& l, const ChildResult* sofpd_s) {
  const json& row = l.table[sofpd_s->spec.label];
  bool in_limits = true;
  for (int j = 0; j < l.n; ++j)
    in_limits = in_limits && row["peak_abs_tau_cmd"][j].get<double>() <= sofpd_s->layout.tau_max[j];
  const bool held = row.value("bound_eq22_held", false);
  if (!row.contains("bound_eq22") || row["bound_eq22"].is_null()) {
    // Without kappa_g there is no bound to hold: the claim is not evaluated, not failed.
    ClaimRecord c;
    c.id = "C1";
    c.claim = "SOFPD+S keeps |tau_i| <= tau_max_i and within bound (22) at all times";
    c.paper = "inside tau_max = " + PaperTauMax() + " N m";
    c.ours = "peak |tau| " + FmtVec(row["peak_abs_tau_cmd"], "%.2f") + " N m; bound (22) n/a";
    c.verdict = "not evaluated";
    return c.ToJson();
  }
  return Claim(
      "C1", "SOFPD+S keeps |tau_i| <= tau_max_i and within bound (22) at all times",
      "inside tau_max = " + PaperTauMax() + " N m",
      "peak |tau| " + FmtVec(row["peak_abs_tau_cmd"], "%.2f") + " N m; bound (22) " +
          (row.contains("bound_eq22") ? FmtVec(row["bound_eq22"], "%.2f") : std::string("n/a")),
      in_limits && held);
}

json C3(const ChildResult* sofpd_s) {
  const json ts = SettleAll(sofpd_s), sp = Spread(sofpd_s);
  return Claim("C3", "SOFPD+S brings all joints to q_d together",
               "spread of the joints' settling times (" + Band(sofpd_s) +
                   " band) <= " + Percent(claim_rules::kC3SpreadFraction) +
                   " of the slowest joint's; the paper gives no tolerance for \"together\": " +
                   Percent(claim_rules::kC3SpreadFraction) + " and the " + Band(sofpd_s) +
                   " band are armbench's",
               "all three at about " + Seconds(paper::kSofpdSSettle) + " s",
               "settling " + FmtVec(SettleEach(sofpd_s)) + " s, spread " + Fmt(sp) + " s" +
                   AtHeadline(sofpd_s),
               claim_rules::SettlesTogether(sp, ts));
}

json C2(const Ledger& l, const ChildResult* lopd_s, const ChildResult* sofpd_s) {
  std::string ratios;
  bool twice = true, exceeds = false;
  char buf[64];
  for (int j = 0; j < l.n; ++j) {
    const double a = lopd_s->metrics["torque"]["peak_abs_cmd"][j],
                 b = sofpd_s->metrics["torque"]["peak_abs_cmd"][j];
    const double ratio = b > 0 ? a / b : INFINITY;
    twice = twice && ratio >= claim_rules::kC2TorqueFactor;
    exceeds = exceeds || a > lopd_s->layout.tau_max[j];
    std::snprintf(buf, sizeof(buf), "%s%.2f", ratios.empty() ? "" : " ", ratio);
    ratios += buf;
  }
  return Claim("C2", "LOPD+S needs more than about twice the SOFPD+S torque and exceeds tau_max",
               "ratio of the peaks |tau_cmd| over the run >= " +
                   Fmt(json(claim_rules::kC2TorqueFactor), "%g") +
                   " on every joint, and LOPD+S above tau_max; \"about 2 times or more\" is the "
                   "paper's, reading it as >= " +
                   Fmt(json(claim_rules::kC2TorqueFactor), "%g") +
                   " and comparing peaks (LOPD+S's at t = 0, SOFPD+S's later) are armbench's",
               "more than 2x, far above tau_max",
               "peak ratio LOPD+S/SOFPD+S per joint " + ratios + "; LOPD+S peak " +
                   FmtVec(lopd_s->metrics["torque"]["peak_abs_cmd"], "%.1f") + " N m",
               twice && exceeds);
}

json C4(const ChildResult* sopd, const ChildResult* sofpd_s) {
  std::string paper;
  for (double t : paper::kSopdSettle) paper += (paper.empty() ? "" : ", ") + Seconds(t);
  return Claim(
      "C4", "SOPD+ is slower and less synchronized than SOFPD+S",
      "SOPD+'s slowest joint settles later and its settling spread is larger (" + Band(sofpd_s) +
          " band); measuring synchronization by the spread, not by E of eq. (11), is armbench's",
      "SOPD+ joints at about " + paper + " s vs " + Seconds(paper::kSofpdSSettle) + " s",
      "SOPD+ settling " + FmtVec(SettleEach(sopd)) + " s (spread " + Fmt(Spread(sopd)) +
          ") vs SOFPD+S " + FmtVec(SettleEach(sofpd_s)) + " s (spread " + Fmt(Spread(sofpd_s)) +
          ")" + AtHeadline(sopd, sofpd_s),
      Slower(SettleAll(sopd), SettleAll(sofpd_s)) && Slower(Spread(sopd), Spread(sofpd_s)));
}

json C5(const ChildResult* sopd_s, const ChildResult* sofpd_s) {
  return Claim(
      "C5", "SOPD+S reaches q_d later than SOFPD+S",
      "SOPD+S's slowest joint settles later (" + Band(sofpd_s) + " band; the band is armbench's)",
      "about " + Seconds(paper::kSopdSSettle) + " s vs " + Seconds(paper::kSofpdSSettle) + " s",
      "SOPD+S all joints by " + Fmt(SettleAll(sopd_s)) + " s vs SOFPD+S " +
          Fmt(SettleAll(sofpd_s)) + " s" + AtHeadline(sopd_s, sofpd_s),
      Slower(SettleAll(sopd_s), SettleAll(sofpd_s)));
}

json C6(const ChildResult* sofpd, const ChildResult* sofpd_s) {
  return Claim(
      "C6", "SOFPD+ is slower or less synchronized than SOFPD+S with the same gains",
      "SOFPD+'s slowest joint settles later or its settling spread is larger (" + Band(sofpd_s) +
          " band; the band and the spread as the measure are armbench's)",
      "faster response and better synchronization with the sync term",
      "SOFPD+ all by " + Fmt(SettleAll(sofpd)) + " s (spread " + Fmt(Spread(sofpd)) +
          ") vs SOFPD+S " + Fmt(SettleAll(sofpd_s)) + " s (spread " + Fmt(Spread(sofpd_s)) + ")",
      Slower(SettleAll(sofpd), SettleAll(sofpd_s)) || Slower(Spread(sofpd), Spread(sofpd_s)));
}

// S: every run within the precision band on every joint by 10 s, and staying there.
json Stability(const Scenario& parent, const std::vector<ChildResult>& runs) {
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
  return Claim("S",
               "every controller reaches |e| < " + Fmt(json(parent.precision_band), "%g") +
                   " rad on every joint within 10 s and stays there",
               "all stable (Theorem 1 / LaSalle)", ours, all);
}

json Claims(const Scenario& parent, const std::vector<ChildResult>& runs, const Ledger& l) {
  json claims = json::array();
  const ChildResult* sofpd_s = l.Kind("sofpd_s");
  if (sofpd_s) {
    claims.push_back(C1(l, sofpd_s));
    claims.push_back(C3(sofpd_s));
    if (const ChildResult* c = l.Kind("lopd_s")) claims.push_back(C2(l, c, sofpd_s));
    if (const ChildResult* c = l.Kind("sopd")) claims.push_back(C4(c, sofpd_s));
    if (const ChildResult* c = l.Kind("sopd_s")) claims.push_back(C5(c, sofpd_s));
    if (const ChildResult* c = l.Kind("sofpd")) claims.push_back(C6(c, sofpd_s));
  }
  claims.push_back(Stability(parent, runs));
  return claims;
}

// The plant's kappa_g as the runs' analysis found it (null when none succeeded).
json KappaOf(const std::vector<ChildResult>& runs) {
  for (const auto& c : runs)
    if (c.failure.empty() && c.study.contains("kappa_g")) return c.study["kappa_g"];
  return nullptr;
}

std::string ControllerReport(const Scenario& parent, const std::vector<ChildResult>& runs,
                             json& metrics, ResultTree&) {
  json report;
  const std::string text = ControllerStudyReport(parent, runs, report);
  metrics["report"] = report;
  return text;
}

void ControllerFigures(const std::string& dir, const json& metrics, const figures::FigureOptions& o,
                       figures::FigureSet& set) {
  const json report = metrics.value("report", json::object());
  if (report.contains("runs")) figures::AddControllerFigures(dir, o, set);
}

}  // namespace

std::string ControllerStudyReport(const Scenario& parent, const std::vector<ChildResult>& runs,
                                  json& report) {
  const int n = parent.n;
  const json kappa = KappaOf(runs);
  report["kappa_g"] = kappa;
  const bool paper_setup = n == 3 && RunsModel(parent, kControllerPaperModelSha256);
  if (paper_setup)
    report["kappa_g_paper"] = std::vector<double>(paper::kKappaG, paper::kKappaG + 3);

  std::string text;
  char buf[512];
  text += "Controller study: " + parent.name + " (torque limits: " + parent.torque_limit + ")\n";
  if (!kappa.is_null())
    text += std::string("kappa_g (max |g_i(q)|, ") +
            (n <= 3 ? "dense grid" : "sampled grid + local refinement") +
            "): " + FmtVec(kappa, "%.4f") + " N m\n";
  text += "settling = first time after which |e_i| stays within " +
          Fmt(json(100 * parent.settle_tolerance), "%.0f") + "% of |e_i(0)|\n\n";
  std::snprintf(buf, sizeof(buf), "%-10s %-23s %-7s %-19s %-9s %-9s %-23s %-8s %-23s %-5s\n", "run",
                "settling j1..n [s]", "spread", "overshoot j1..n [%]", "IAE sum", "|e(T)|max",
                "peak |tau_cmd| j1..n", "t>max", "bound (22) j1..n", "held");
  text += buf;
  json table = json::object();
  std::map<std::string, const ChildResult*> by_kind;
  for (const auto& c : runs) {
    if (!c.failure.empty()) {
      text += c.spec.label + ": FAILED: " + c.failure + "\n";
      table[c.spec.label] = {{"failed", c.failure}};
      continue;
    }
    by_kind.emplace(c.scenario.controller.kind, &c);
    table[c.spec.label] = TableRow(c, text);
  }
  report["runs"] = table;
  report["settling_headline"] = {
      {"criterion", "|e_i| <= " + PaperMatchedBand().label},
      {"why",
       "the paper reads \"reaches q_d\" off error plots spanning pi rad; the 2% band of the "
       "table and the claims stays in settling_time"}};
  text += SettlingSection(parent, runs);
  const json claims = Claims(parent, runs, Ledger{n, by_kind, table});
  if (!paper_setup) {
    report["claims"] = json::array();
    report["comparisons"] = AsComparisons(claims);
    report["setup"] = NotPaperSetupNote("models/arm3.xml", "controllers");
    text += "\nComparisons, " + report["setup"].get<std::string>() + ":\n";
    return text + FormatClaims(report["comparisons"], "comparisons");
  }
  report["claims"] = claims;
  text +=
      "\nClaims ledger (controller paper; times depend on the unpublished inertia, ordering is "
      "judged;\n`armbench robustness` scores C2-C6 under the settling, synchronization and "
      "torque choices\nthe paper leaves open):\n";
  text += FormatClaims(claims);
  return text;
}

const StudyInfo& ControllerStudyInfo() {
  static const StudyInfo info{
      "controller_study",
      "controller study: one variant per controller, set-point regulation, claims C1-C6 and S",
      &ControllerAccepts,
      "none",
      &ControllerAnalysis,
      &ControllerReport,
      nullptr,
      &ControllerDrawsReport,
      &ControllerFigures,
      &ControllerStudyUnits,
      &ControllerTables,
      {"scenarios/arm3_sim1.json", "scenarios/arm3_sim2.json", "scenarios/arm3_sim3.json",
       "scenarios/arm3_sim4.json", "scenarios/arm3_all.json", "scenarios/arm3_clamped.json",
       "scenarios/arm3_random_setpoints.json", "scenarios/ur5e_controller.json"},
      {"arm3_sim1.json", "arm3_sim2.json", "arm3_sim3.json", "arm3_sim4.json", "arm3_clamped.json"},
      ControllerHeadline(),
      "Controller study (SOFPD+S vs LOPD+S, SOPD+, SOPD+S, SOFPD+ on the 3-DOF arm)",
      nullptr,
      {"controller", &ControllerInitScenario},
      {SetpointDrawsSection()},
      &robustness::ControllerRobustnessCommand};
  return info;
}

}  // namespace armbench
