// SPDX-License-Identifier: MIT
#include "figures/report_page.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "core/atomic_output.h"
#include "core/error.h"
#include "figures/palette.h"
#include "figures/result_table.h"
#include "figures/series.h"

namespace armbench::figures {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kStyle = R"(
*,*::before,*::after{box-sizing:border-box}
body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;margin:2em auto;padding:0 1em;max-width:1250px;color:#222;background:#fff;line-height:1.4}
h1{font-size:1.6em;margin-bottom:.2em} h2{margin-top:1.6em;border-bottom:1px solid #ccc}
table.claims td:nth-child(2){min-width:14em} table{border-collapse:collapse;margin:.6em 0 1.2em;font-size:.9em;display:block;max-width:100%;overflow-x:auto}
th,td{border:1px solid #ccc;padding:.25em .5em;text-align:right;vertical-align:top}
td .paper{white-space:nowrap} td.nowrap span{white-space:nowrap} .scroll{overflow-x:auto;max-width:100%}
th{background:#f2f2f2} td.text,th.text{text-align:left}
.paper{color:#666} .spread{color:#6a3d9a;white-space:nowrap} .reproduced{background:#d9f0d3} .notrep{background:#fbd5c8} .undecided{background:#fff2b3} .point{background:#dbe9f6}
.swatch{display:inline-block;width:.8em;height:.8em;margin-right:.35em;vertical-align:baseline;border:1px solid #444}
figure{margin:1em 0 2em} figure img{max-width:100%;border:1px solid #ddd} figcaption{font-size:.9em;color:#444}
code,pre{background:#f6f6f6;padding:.1em .3em;overflow-wrap:anywhere} pre{padding:.6em;overflow-x:auto;white-space:pre-wrap}
.ci{white-space:nowrap} table.study caption{text-align:left;font-weight:bold;padding:.2em 0} .note{color:#555;font-size:.9em} li{margin:.4em 0} .counts{font-size:.9em;color:#333} td.unit{color:#555;white-space:nowrap}
)";

// Table cells show 4 significant digits, as a paper prints them (metrics.json has every digit).
std::string Num(double v, int digits = 4) {
  char b[32];
  if (!std::isfinite(v)) return std::isnan(v) ? "NaN" : (v > 0 ? "inf" : "-inf");
  std::snprintf(b, sizeof(b), "%.*g", digits, v);
  std::string s = b;
  if (s == "-0") s = "0";
  return s;
}

// A numeric cell that names the metrics.json value it shows (tests compare the two).
std::string NumCell(const json& v, const std::string& path, const char* cls = nullptr) {
  std::string c = cls ? std::string(" class=\"") + cls + "\"" : "";
  if (v.is_boolean()) return "<td" + c + ">" + (v.get<bool>() ? "yes" : "no") + "</td>";
  if (!v.is_number()) return "<td" + c + ">" + (v.is_null() ? "-" : HtmlEscape(v.dump())) + "</td>";
  return "<td" + c + " data-json=\"" + HtmlEscape(path) + "\">" + Num(v.get<double>()) + "</td>";
}

std::string Swatch(const std::string& id) {
  return "<span class=\"swatch\" style=\"background:" + std::string(ColourOf(id).hex) +
         "\"></span>";
}

std::string Key(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// A metrics.json field name as a label: words, not identifiers ("rms_error" -> "RMS error",
// "improvement_percent_from_rows" -> "improvement % from rows").
std::string Label(const std::string& field) {
  std::string out, word;
  auto flush = [&] {
    if (word.empty()) return;
    const std::string w = word == "rms"       ? "RMS"
                          : word == "iae"     ? "IAE"
                          : word == "percent" ? "%"
                          : word == "abs"     ? "absolute"
                          : word == "cmd"     ? "command"
                          : word == "fd"      ? "finite difference"
                                              : word;
    out += (out.empty() ? "" : " ") + w;
    word.clear();
  };
  for (char c : field) {
    if (c == '_' || c == ' ') {
      flush();
    } else {
      word += c;
    }
  }
  flush();
  return out;
}

// The unit metrics.json's "units" lists for a quantity's path ("report.runs.sofpd_s.iae[2]"):
// indices are dropped and a "*" of a pattern stands for one path segment. "1" (dimensionless)
// shows as "-"; a quantity with no listed unit (a flag, a name, a count) shows nothing.
std::string UnitOf(const json& units, const std::string& path) {
  if (!units.is_object()) return "";
  auto segments = [](const std::string& p) {
    std::vector<std::string> out(1);
    for (char c : p) {
      if (c == '[') break;  // a per-joint index: the unit is the array's
      if (c == '.')
        out.emplace_back();
      else
        out.back() += c;
    }
    return out;
  };
  const std::vector<std::string> want = segments(path);
  for (const auto& [pattern, unit] : units.items()) {
    const std::vector<std::string> have = segments(pattern);
    if (have.size() != want.size() || !unit.is_string()) continue;
    bool match = true;
    for (size_t i = 0; i < have.size() && match; ++i) match = have[i] == "*" || have[i] == want[i];
    if (match) return unit.get<std::string>() == "1" ? "-" : unit.get<std::string>();
  }
  return "";
}

std::string UnitCell(const json& units, const std::string& path) {
  return "<td class=\"text unit\">" + HtmlEscape(UnitOf(units, path)) + "</td>";
}

// Per-joint quantities of one object (metrics.json tracking, torque, observers.<id>): one row
// per array (nested objects prefix their keys), one column per joint.
void JointRows(const json& o, const std::string& label, const std::string& path, const json& units,
               std::string& h, size_t& n) {
  for (const auto& [k, v] : o.items()) {
    const std::string l = label.empty() ? Label(k) : label + " " + Label(k), p = Key(path, k);
    if (v.is_object()) {
      JointRows(v, l, p, units, h, n);
      continue;
    }
    if (v.is_string()) continue;  // a name (an observer's kind) is in the table's heading
    h += "<tr><td class=\"text\">" + HtmlEscape(l) + "</td>" + UnitCell(units, p);
    if (v.is_array()) {
      n = std::max(n, v.size());
      for (size_t j = 0; j < v.size(); ++j) h += NumCell(v[j], p + "[" + std::to_string(j) + "]");
    } else {
      h += v.is_string() ? "<td class=\"text\">" + HtmlEscape(v.get<std::string>()) + "</td>"
                         : NumCell(v, p);
    }
    h += "</tr>\n";
  }
}

std::string JointTable(const json& o, const std::string& path, const json& units) {
  std::string rows;
  size_t n = 0;
  JointRows(o, "", path, units, rows, n);
  std::string h = "<table><tr><th class=\"text\">quantity</th><th class=\"text\">unit</th>";
  for (size_t j = 1; j <= n; ++j) h += "<th>joint " + std::to_string(j) + "</th>";
  return h + "</tr>\n" + rows + "</table>\n";
}

// A cell's content for one value: numbers tagged with their metrics.json path, arrays joint by
// joint on one line, nested objects one "key: value" line each.
std::string CellContent(const json& v, const std::string& p) {
  auto num = [&](const json& x, const std::string& xp) {
    return x.is_number()
               ? "<span data-json=\"" + HtmlEscape(xp) + "\">" + Num(x.get<double>(), 4) + "</span>"
           : x.is_boolean() ? std::string(x.get<bool>() ? "yes" : "no")
           : x.is_string()  ? HtmlEscape(x.get<std::string>())
                            : HtmlEscape(x.dump());
  };
  if (v.is_array()) {
    std::string h;
    for (size_t j = 0; j < v.size(); ++j)
      h += (j ? " " : "") + num(v[j], p + "[" + std::to_string(j) + "]");
    return h;
  }
  if (v.is_object()) {
    std::string h;
    for (const auto& [k, x] : v.items())
      h += HtmlEscape(k) + ": " + CellContent(x, Key(p, k)) + "<br>";
    return h;
  }
  return num(v, p);
}

// Runs as columns, quantities as rows (report.runs: a few runs, many per-joint quantities), with
// each quantity's unit. The "controller" row only where a column's controller differs from its
// name (it colours the column's swatch either way).
std::string ColumnsTable(const json& runs, const std::string& path, const json& units) {
  std::vector<std::string> keys;
  std::set<std::string> seen;
  bool renamed = false;
  for (const auto& [name, r] : runs.items())
    if (r.is_object()) {
      renamed = renamed || r.value("controller", name) != name;
      for (const auto& [k, v] : r.items())
        if (seen.insert(k).second && (k != "controller" || renamed)) keys.push_back(k);
    }
  if (renamed && std::find(keys.begin(), keys.end(), "controller") == keys.end())
    keys.insert(keys.begin(), "controller");
  std::string h =
      "<table class=\"runs\"><tr><th class=\"text\">quantity</th><th class=\"text\">unit</th>";
  for (const auto& [name, r] : runs.items())
    h += "<th class=\"text\">" + Swatch(r.is_object() ? r.value("controller", name) : name) +
         HtmlEscape(name) + "</th>";
  h += "</tr>\n";
  for (const auto& k : keys) {
    h += "<tr><td class=\"text\">" + HtmlEscape(Label(k)) + "</td>" +
         UnitCell(units, Key(path, "*." + k));
    for (const auto& [name, r] : runs.items())
      h += "<td class=\"nowrap\">" +
           (r.is_object() && r.contains(k) ? CellContent(r[k], Key(path, name + "." + k)) : "") +
           "</td>";
    h += "</tr>\n";
  }
  return h +
         "</table>\n<p class=\"note\">A cell with several numbers lists them joint by joint "
         "(joint 1 first); an empty cell: the quantity does not apply to that controller.</p>\n";
}

std::string VerdictClass(const std::string& v);

// A sweep-of-ensembles cell's claim: {"verdict": ..., "counts": {"reproduced": 4, ...,
// "of": "joints"}}, shown as its verdict (coloured) and the counts in words.
bool IsVerdictWithCounts(const json& v) {
  return v.is_object() && v.contains("verdict") && v["verdict"].is_string() &&
         v.contains("counts") && v["counts"].is_object();
}

std::string VerdictCountsCell(const json& v, const std::string& path) {
  const std::string verdict = v["verdict"].get<std::string>();
  const json& k = v["counts"];
  std::string h = "<td class=\"text " + VerdictClass(verdict) + "\">" + HtmlEscape(verdict) +
                  "<br><span class=\"counts\">";
  double total = 0;
  bool first = true;
  for (const char* part : {"reproduced", "undecided", "contradicted"}) {
    if (!k.contains(part) || !k[part].is_number()) continue;
    total += k[part].get<double>();
    h += std::string(first ? "" : ", ") + "<span data-json=\"" +
         HtmlEscape(path + ".counts." + part) + "\">" + Num(k[part].get<double>()) + "</span> " +
         part;
    first = false;
  }
  if (k.contains("of") && k["of"].is_string())
    h += " (of " + Num(total) + " " + HtmlEscape(k["of"].get<std::string>()) + ")";
  return h + "</span></td>";
}

// One cell of RowsTable: a verdict with its counts, numbers joint by joint (an object's
// entries one a line), text, or a number; `at` its path in metrics.json.
std::string RowCell(const json& v, const std::string& at) {
  std::string h;
  if (IsVerdictWithCounts(v)) {
    h += VerdictCountsCell(v, at);
  } else if (v.is_array()) {
    h += "<td>";
    for (size_t j = 0; j < v.size(); ++j)
      h += (j ? " " : "") + (v[j].is_number() ? "<span data-json=\"" +
                                                    HtmlEscape(at + "[" + std::to_string(j) + "]") +
                                                    "\">" + Num(v[j].get<double>()) + "</span>"
                                              : HtmlEscape(v[j].dump()));
    h += "</td>";
  } else if (v.is_object()) {
    h += "<td class=\"text\">";
    for (const auto& [k2, v2] : v.items()) {
      h += HtmlEscape(k2) + ": ";
      if (v2.is_array()) {
        for (size_t j = 0; j < v2.size(); ++j)
          h += (j ? " " : "") +
               (v2[j].is_number() ? "<span data-json=\"" +
                                        HtmlEscape(at + "." + k2 + "[" + std::to_string(j) + "]") +
                                        "\">" + Num(v2[j].get<double>()) + "</span>"
                                  : HtmlEscape(v2[j].dump()));
      } else {
        h += HtmlEscape(v2.is_string() ? v2.get<std::string>() : v2.dump());
      }
      h += "<br>";
    }
    h += "</td>";
  } else if (v.is_string()) {
    h += "<td class=\"text\">" + HtmlEscape(v.get<std::string>()) + "</td>";
  } else {
    h += NumCell(v, at);
  }
  return h;
}

// One row per entry of an object of objects (report.runs) or of an array (report.rows); one
// column per key (arrays shown joint by joint in one cell).
std::string RowsTable(const json& rows, const std::string& path,
                      const std::vector<std::string>& axis_order = {}) {
  std::vector<std::string> cols;
  std::set<std::string> seen;
  auto add_keys = [&](const json& r) {
    for (const auto& [k, v] : r.items())
      if (seen.insert(k).second) cols.push_back(k);
  };
  std::vector<std::pair<std::string, const json*>> list;
  if (rows.is_object())
    for (const auto& [k, v] : rows.items()) list.push_back({k, &v});
  else
    for (size_t i = 0; i < rows.size(); ++i) list.push_back({std::to_string(i), &rows[i]});
  for (const auto& [name, r] : list)
    if (r->is_object()) add_keys(*r);
  // A sweep's rows name their cell by "axes": one column per axis instead of a row number.
  std::vector<std::string> axes = axis_order;  // the scenario's order, then any other
  for (const auto& [name, r] : list)
    if (r->is_object() && r->contains("axes") && (*r)["axes"].is_object())
      for (const auto& [a, x] : (*r)["axes"].items())
        if (std::find(axes.begin(), axes.end(), a) == axes.end()) axes.push_back(a);
  if (!axes.empty()) cols.erase(std::find(cols.begin(), cols.end(), "axes"));
  std::string h = "<table><tr>";
  if (axes.empty()) h += "<th class=\"text\">run</th>";
  for (const auto& a : axes) h += "<th class=\"text\">" + HtmlEscape(a) + "</th>";
  for (const auto& c : cols) h += "<th class=\"text\">" + HtmlEscape(c) + "</th>";
  h += "</tr>\n";
  for (const auto& [name, r] : list) {
    if (!r->is_object()) continue;
    const std::string who = r->value("controller", name);
    const std::string rp = rows.is_object() ? Key(path, name) : path + "[" + name + "]";
    h += "<tr>";
    if (axes.empty())
      h += "<td class=\"text\">" + (rows.is_object() ? Swatch(who) : "") + HtmlEscape(name) +
           "</td>";
    for (const auto& a : axes) {
      const json x = r->value("axes", json::object()).value(a, json());
      h += "<td>" + HtmlEscape(x.is_string() ? x.get<std::string>() : x.dump()) + "</td>";
    }
    for (const auto& c : cols) h += r->contains(c) ? RowCell((*r)[c], rp + "." + c) : "<td></td>";
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

std::string VerdictClass(const std::string& v) {
  if (v == "reproduced") return "reproduced";
  if (v == "not reproduced" || v == "contradicted") return "notrep";
  if (v.rfind("point estimate", 0) == 0) return "point";  // one run repeated: no verdict
  return "undecided";
}

// Every claims array anywhere in metrics.json, as a ledger (`name` "comparisons": the
// comparisons beyond the paper, kept apart).
void FindClaims(const json& j, const std::string& path,
                std::vector<std::pair<std::string, const json*>>& out,
                const std::string& name = "claims") {
  if (!j.is_object()) return;
  for (const auto& [k, v] : j.items()) {
    if (k == name && v.is_array())
      out.push_back({Key(path, k), &v});
    else if (v.is_object() && k != "runs")
      FindClaims(v, Key(path, k), out, name);
  }
}

// A claim's field as text: numbers with 4 significant digits (the field is prose, metrics.json
// has every digit), lists as [a, b, c], objects (the first failing draw) one "key: value" line
// each; never raw JSON.
std::string ClaimValueText(const json& v) {
  if (v.is_string()) return HtmlEscape(v.get<std::string>());
  if (v.is_number()) return Num(v.get<double>(), 4);
  std::string h;
  if (v.is_array()) {
    for (const auto& item : v) h += (h.empty() ? "" : ", ") + ClaimValueText(item);
    return h.empty() ? "none" : "[" + h + "]";
  }
  if (v.is_object()) {
    // A string inside (a rerun command line) as code, which may wrap anywhere.
    for (const auto& [k, item] : v.items())
      h += (h.empty() ? "" : "<br>") + HtmlEscape(k) + ": " +
           (item.is_string() ? "<code>" + ClaimValueText(item) + "</code>" : ClaimValueText(item));
    return h;
  }
  return HtmlEscape(v.dump());
}

std::string ClaimsTable(const json& claims) {
  std::vector<std::string> cols;
  std::set<std::string> seen;
  for (const char* k : {"id", "claim", "rule", "paper", "ours", "verdict"}) {
    for (const auto& c : claims)
      if (c.is_object() && c.contains(k) && seen.insert(k).second) cols.push_back(k);
  }
  for (const auto& c : claims)
    if (c.is_object())
      for (const auto& [k, v] : c.items())
        if (seen.insert(k).second) cols.push_back(k);
  std::string h = "<table class=\"claims\"><tr>";
  for (const auto& c : cols) h += "<th class=\"text\">" + HtmlEscape(c) + "</th>";
  h += "</tr>\n";
  for (const auto& c : claims) {
    if (!c.is_object()) continue;
    h += "<tr>";
    for (const auto& k : cols) {
      if (!c.contains(k)) {
        h += "<td></td>";
        continue;
      }
      const json& v = c[k];
      const std::string text = v.is_string() ? v.get<std::string>() : v.dump();
      const std::string cls = k == "verdict" ? " " + VerdictClass(text) : "";
      // Lists (failing replicates) and objects (the first failing draw) as text that wraps,
      // not one unbreakable line of JSON.
      h += "<td class=\"text" + cls + "\">" + ClaimValueText(v) + "</td>";
    }
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

// A provenance value as text: a string as itself, an object (model_sha256: one hash per model)
// as "name: value" lines, an array as its items; never raw JSON.
std::string ProvenanceText(const json& v) {
  if (v.is_string()) return HtmlEscape(v.get<std::string>());
  std::string h;
  if (v.is_object()) {
    for (const auto& [k, item] : v.items())
      h +=
          (h.empty() ? "" : "<br>") + HtmlEscape(k) + ": <code>" + ProvenanceText(item) + "</code>";
    return h.empty() ? "none" : h;
  }
  if (v.is_array()) {
    for (const auto& item : v) h += (h.empty() ? "" : ", ") + ProvenanceText(item);
    return h.empty() ? "none" : h;
  }
  return HtmlEscape(v.dump());  // a number or a boolean reads as text already
}

// An argument as a shell reads it back: as is when it is plain, else in single quotes (a --set
// with JSON), so the command line on the page can be pasted into a shell.
std::string ShellWord(const std::string& a) {
  if (!a.empty() && a.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                        "0123456789_./=:,+-@%") == std::string::npos)
    return a;
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string Provenance(const json& scenario, const json& metrics) {
  std::string h = "<h2 id=\"provenance\">Provenance</h2>\n<table>";
  auto row = [&](const std::string& k, const std::string& v) {
    h +=
        "<tr><th class=\"text\">" + HtmlEscape(k) + "</th><td class=\"text\">" + v + "</td></tr>\n";
  };
  const json prov = scenario.value("provenance", json::object());
  for (const auto& [k, v] : prov.items()) row(k, ProvenanceText(v));
  if (scenario.contains("seed")) row("seed", HtmlEscape(scenario["seed"].dump()));
  if (scenario.contains("duration")) row("duration [s]", HtmlEscape(scenario["duration"].dump()));
  if (scenario.contains("timestep")) row("timestep [s]", HtmlEscape(scenario["timestep"].dump()));
  if (metrics.contains("invocation") && metrics["invocation"].is_object()) {
    const json& inv = metrics["invocation"];
    if (inv.contains("argv") && inv["argv"].is_array()) {
      std::string cmd;
      for (const auto& a : inv["argv"])
        cmd +=
            (cmd.empty() ? "" : " ") + ShellWord(a.is_string() ? a.get<std::string>() : a.dump());
      row("command line", "<code>" + HtmlEscape(cmd) + "</code>");
    }
    if (inv.contains("sets") && inv["sets"].is_array()) {
      std::string s;
      for (const auto& a : inv["sets"])
        s += "<code>" + HtmlEscape(a.is_string() ? a.get<std::string>() : a.dump()) + "</code><br>";
      row("--set overrides", s.empty() ? "none" : s);
    }
  }
  row("rerun", "<code>armbench run scenario.json</code> in this directory repeats the run exactly");
  return h + "</table>\n";
}

// The names of a sweep's axes in the scenario's order (the first varies slowest).
std::vector<std::string> SweepAxes(const json& scenario) {
  std::vector<std::string> names;
  for (const auto& a : scenario.value("sweep", json::object()).value("axes", json::array()))
    if (a.is_object() && a.contains("name") && a["name"].is_string())
      names.push_back(a["name"].get<std::string>());
  return names;
}

// Under a sweep's table: what each axis sets (its scenario paths) and what each claim column
// states (the claims ledger of the first cell, e.g. runs.<cell>.table2_ensemble.claims).
std::string SweepNotes(const json& scenario, const json& metrics) {
  std::string h;
  const json axes = scenario.value("sweep", json::object()).value("axes", json::array());
  for (const auto& a : axes) {
    if (!a.is_object() || !a.contains("name")) continue;
    std::string paths;
    for (const auto& p : a.value("paths", json::array()))
      if (p.is_string())
        paths += (paths.empty() ? "" : ", ") + ("<code>" + HtmlEscape(p) + "</code>");
    h += "<li>" + HtmlEscape(a["name"].is_string() ? a["name"].get<std::string>() : "") +
         (paths.empty() ? "" : " sets " + paths) + "</li>\n";
  }
  std::vector<std::pair<std::string, const json*>> ledgers;
  if (metrics.contains("runs") && metrics["runs"].is_object() && !metrics["runs"].empty())
    FindClaims(metrics["runs"].begin().value(), "", ledgers);
  const json rows = metrics.value("report", json::object()).value("rows", json::array());
  const json first = rows.empty() ? json::object() : rows[0];
  std::set<std::string> said;  // claims the table has a column for, once each
  for (const auto& [where, claims] : ledgers)
    for (const auto& c : *claims)
      if (c.is_object() && c.contains("id") && c["id"].is_string() && c.contains("claim") &&
          c["claim"].is_string() && first.is_object() &&
          first.contains(c["id"].get<std::string>()) &&
          said.insert(c["id"].get<std::string>()).second)
        h += "<li>" + HtmlEscape(c["id"].get<std::string>()) + ": " +
             HtmlEscape(c["claim"].get<std::string>()) +
             (c.contains("rule") && c["rule"].is_string()
                  ? " (rule: " + HtmlEscape(c["rule"].get<std::string>()) + ")"
                  : "") +
             "</li>\n";
  return h.empty() ? "" : "<ul class=\"note\">\n" + h + "</ul>\n";
}

std::string Page(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" +
         HtmlEscape(title) + "</title>\n<style>" + kStyle + "</style></head>\n<body>\n" + body +
         "</body></html>\n";
}

}  // namespace

std::string HtmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

namespace {

// The page's title, the scenario's description, a table of contents and how to read intervals.
std::string PageIntro(const std::string& name, const json& scenario, const json& metrics) {
  std::string b = "<h1>armbench: " + HtmlEscape(name) + "</h1>\n";
  if (scenario.contains("description") && scenario["description"].is_string())
    b += "<p>" + HtmlEscape(scenario["description"].get<std::string>()) + "</p>\n";
  const json ensemble = metrics.value("ensemble", json::object());
  const std::string uncertainty =
      ensemble.contains("replicates") && ensemble["replicates"].is_number()
          ? "intervals are 95 % over the " + ensemble["replicates"].dump() +
                " replicates (metrics.json ensemble)"
          : "a single seed is a point estimate";
  b += "<p class=\"note\">Contents: <a href=\"#tables\">tables</a> · <a "
       "href=\"#claims\">claims</a> · "
       "<a href=\"#figures\">figures</a> · <a href=\"#provenance\">provenance</a>. Every number "
       "comes from this directory's metrics.json; " +
       uncertainty + ".</p>\n";
  return b;
}

// The study's tables, then report.runs, report.rows, tracking, torque and every observer.
std::string TablesSection(const fs::path& d, const json& scenario, const json& metrics,
                          const std::vector<ResultTable>& tables) {
  std::string b = "<h2 id=\"tables\">Tables</h2>\n";
  const json units = metrics.value("units", json::object());
  bool any_table = !tables.empty();
  for (const ResultTable& t : tables) {
    b += TableHtml(t);
    if (fs::exists(d / "tables" / (t.id + ".csv")))
      b += "<p class=\"note\">For a paper: <a href=\"tables/" + HtmlEscape(t.id) + ".csv\">" +
           HtmlEscape(t.id) + ".csv</a> (every digit), <a href=\"tables/" + HtmlEscape(t.id) +
           ".tex\">" + HtmlEscape(t.id) + ".tex</a> (LaTeX booktabs, 4 significant digits).</p>\n";
  }
  const json report = metrics.value("report", json::object());
  if (report.is_object() && report.contains("runs") && report["runs"].is_object()) {
    b += "<h3>Controllers</h3>\n" + ColumnsTable(report["runs"], "report.runs", units);
    any_table = true;
  }
  if (report.is_object() && report.contains("rows") && report["rows"].is_array()) {
    b += "<h3>Sweep: one row per combination</h3>\n<div class=\"scroll\">" +
         RowsTable(report["rows"], "report.rows", SweepAxes(scenario)) + "</div>\n" +
         SweepNotes(scenario, metrics);
    any_table = true;
  }
  for (const char* k : {"tracking", "torque"})
    if (metrics.contains(k) && metrics[k].is_object()) {
      b += "<h3>" + std::string(k) + " (per joint, t &gt;= metrics.from)</h3>\n" +
           JointTable(metrics[k], k, units);
      any_table = true;
    }
  if (metrics.contains("observers") && metrics["observers"].is_object() &&
      !metrics["observers"].empty()) {
    for (const auto& [id, o] : metrics["observers"].items())
      if (o.is_object())
        b += "<h3>" + Swatch(id) + "observer " + HtmlEscape(id) +
             (o.contains("kind") && o["kind"].is_string() && o["kind"].get<std::string>() != id
                  ? " (kind " + HtmlEscape(o["kind"].get<std::string>()) + ")"
                  : "") +
             ", per joint</h3>\n" + JointTable(o, "observers." + id, units);
    any_table = true;
  }
  if (!any_table) b += "<p>No tables in metrics.json.</p>\n";
  return b;
}

// The paper's claims, then the comparisons beyond the paper, kept apart.
std::string ClaimsSection(const json& metrics) {
  std::vector<std::pair<std::string, const json*>> ledgers, comparisons;
  FindClaims(metrics, "", ledgers);
  FindClaims(metrics, "", comparisons, "comparisons");
  std::string b = "<h2 id=\"claims\">Claims ledger: the paper's claims</h2>\n";
  if (ledgers.empty()) b += "<p>No claims for this result.</p>\n";
  for (const auto& [path, claims] : ledgers)
    b += "<p class=\"note\">metrics.json → " + HtmlEscape(path) + "</p>\n" + ClaimsTable(*claims);
  if (!comparisons.empty()) {
    b += "<h2 id=\"comparisons\">Comparisons beyond the paper</h2>\n<p class=\"note\">Further "
         "observers or controllers against the paper's baseline, judged by the same rule; not "
         "claims of the paper and not counted with them.</p>\n";
    for (const auto& [path, claims] : comparisons)
      b += "<p class=\"note\">metrics.json → " + HtmlEscape(path) + "</p>\n" + ClaimsTable(*claims);
  }
  return b;
}

// Every figure of figures/figures.json with its caption and files.
std::string FiguresSection(const fs::path& d, const std::string& dir) {
  std::string b = "<h2 id=\"figures\">Figures</h2>\n";
  const fs::path fj = d / "figures" / "figures.json";
  if (!fs::exists(fj))
    return b + "<p>No figures drawn (run <code>armbench plot " + HtmlEscape(dir) +
           "</code>).</p>\n";
  for (const auto& f : ReadJson(fj.string())) {
    const std::string stem = f.value("stem", "");
    b += "<figure id=\"fig-" + HtmlEscape(stem) + "\"><h3>" + HtmlEscape(f.value("title", stem)) +
         "</h3>\n<img src=\"figures/" + HtmlEscape(f.value("svg", stem + ".svg")) + "\" alt=\"" +
         HtmlEscape(f.value("title", stem)) + "\">\n<figcaption>" +
         HtmlEscape(f.value("caption", "")) + " Files: <a href=\"figures/" +
         HtmlEscape(f.value("png", "")) + "\">PNG</a>, <a href=\"figures/" +
         HtmlEscape(f.value("svg", "")) + "\">SVG</a>, <a href=\"figures/" +
         HtmlEscape(f.value("script", "")) + "\">gnuplot script</a>";
    for (const auto& dat : f.value("data", json::array()))
      b += ", <a href=\"figures/" + HtmlEscape(dat.get<std::string>()) + "\">" +
           HtmlEscape(dat.get<std::string>()) + "</a>";
    b += ".</figcaption></figure>\n";
  }
  return b;
}

// The result's own MP4 files and the clips given, those that exist.
std::string ClipsSection(const fs::path& d, const std::vector<std::string>& clips) {
  std::vector<std::string> videos;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(d, ec))
    if (e.path().extension() == ".mp4") videos.push_back(e.path().filename().string());
  for (const auto& c : clips)
    if (fs::exists(c, ec))
      videos.push_back(fs::relative(fs::absolute(c), fs::absolute(d)).string());
  if (videos.empty()) return "";
  std::string b = "<h2 id=\"clips\">Clips</h2>\n";
  for (const auto& v : videos)
    b += "<p><video controls width=\"960\" src=\"" + HtmlEscape(v) + "\"></video><br><a href=\"" +
         HtmlEscape(v) + "\">" + HtmlEscape(v) + "</a></p>\n";
  return b;
}

}  // namespace

void WriteReportPage(const std::string& dir, const std::vector<std::string>& clips,
                     const std::vector<ResultTable>& tables) {
  const fs::path d(dir);
  const json metrics = ReadJson((d / "metrics.json").string());
  const json scenario =
      fs::exists(d / "scenario.json") ? ReadJson((d / "scenario.json").string()) : json::object();
  const std::string name = scenario.value("name", metrics.value("name", d.filename().string()));
  const std::string b = PageIntro(name, scenario, metrics) +
                        TablesSection(d, scenario, metrics, tables) + ClaimsSection(metrics) +
                        FiguresSection(d, dir) + ClipsSection(d, clips) +
                        Provenance(scenario, metrics);
  WriteFileAtomically((d / "report.html").string(), Page("armbench: " + name, b));
}

void WriteReportIndex(const std::string& index_dir, const std::vector<std::string>& result_dirs,
                      std::vector<std::pair<std::string, std::string>> sections) {
  std::error_code ec;
  fs::create_directories(index_dir, ec);
  if (ec) throw WriteFailed(index_dir + ": cannot create directory: " + ec.message());
  sections.push_back({"", "Other results"});
  std::map<std::string, std::string> items;  // section -> its list items
  std::set<std::string> listed;              // each result directory once
  for (const auto& r : result_dirs) {
    const fs::path page = fs::path(r) / "report.html";
    if (!fs::exists(page, ec)) {  // said, never dropped silently: a typo'd directory shows here
      std::fprintf(stderr, "armbench: index: %s not listed: no report.html%s\n", r.c_str(),
                   ec && ec != std::errc::no_such_file_or_directory
                       ? (" (" + ec.message() + ")").c_str()
                       : "");
      continue;
    }
    if (!listed.insert(fs::weakly_canonical(r).string()).second) continue;
    const std::string dir_name = fs::path(r).filename().string();
    std::string name = dir_name, desc, kind;
    if (fs::exists(fs::path(r) / "scenario.json")) {
      const json s = ReadJson((fs::path(r) / "scenario.json").string());
      name = s.value("name", name);
      // Two results of one scenario (the one-seed run beside its round-off check) differ by
      // directory: the link says which.
      if (name != dir_name) name = dir_name + " (" + name + ")";
      desc = s.value("description", "");
      kind = s.value("report", "");
    }
    if (std::none_of(sections.begin(), sections.end(),
                     [&](const auto& x) { return x.first == kind; }))
      kind = "";
    // The verdicts of the page's claims ledgers, counted, so the index says what reproduced.
    std::map<std::string, int> verdicts;
    std::string over = "one seed";
    if (fs::exists(fs::path(r) / "metrics.json")) {
      std::vector<std::pair<std::string, const json*>> ledgers;
      const json m = ReadJson((fs::path(r) / "metrics.json").string());
      const json e = m.value("ensemble", json::object());
      if (e.contains("setpoint_draws") && e["setpoint_draws"].is_number() &&
          e["setpoint_draws"].get<int>() > 0)
        over = e["setpoint_draws"].dump() + " setpoint draws";
      else if (e.contains("replicates") && e["replicates"].is_number())
        over = e["replicates"].dump() + " seeds";
      if (m.contains("report") && m["report"].is_object() && m["report"].contains("rows"))
        over = "a sweep";
      FindClaims(m, "", ledgers);
      for (const auto& [where, claims] : ledgers)
        for (const auto& c : *claims)
          if (c.is_object() && c.contains("verdict") && c["verdict"].is_string())
            ++verdicts[c["verdict"].get<std::string>()];
    }
    std::string tally;
    for (const auto& [v, n] : verdicts)
      tally += (tally.empty() ? "" : ", ") + std::string("<span class=\"") + VerdictClass(v) +
               "\">" + std::to_string(n) + " " + HtmlEscape(v) + "</span>";
    items[kind] += "<li><a href=\"" +
                   HtmlEscape(fs::relative(fs::absolute(page), fs::absolute(index_dir)).string()) +
                   "\">" + HtmlEscape(name) + "</a>" + " <span class=\"note\">(" + over +
                   (tally.empty() ? "" : "; the paper's claims: " + tally) + ")</span>" + "<br>" +
                   HtmlEscape(desc) + "</li>\n";
  }
  std::string b = "<h1>armbench: reproduction reports</h1>\n";
  for (const auto& [kind, title] : sections)
    if (items.count(kind))
      b += "<h2>" + HtmlEscape(title) + "</h2>\n<ul>\n" + items[kind] + "</ul>\n";
  if (items.empty()) b += "<p>No report.html in the directories given.</p>\n";
  b += "<p class=\"note\">Each page shows its study's tables beside the paper's, the claims "
       "ledger with verdicts, the figures and provenance. Over seeds or draws the verdicts are "
       "three-valued (reproduced, undecided, contradicted, from 95 % intervals); a result of one "
       "seed is a point estimate.</p>\n";
  WriteFileAtomically((fs::path(index_dir) / "index.html").string(), Page("armbench reports", b));
}

}  // namespace armbench::figures
