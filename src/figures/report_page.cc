#include "figures/report_page.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "figures/palette.h"
#include "figures/series.h"

namespace armbench::figures {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kStyle = R"(
*,*::before,*::after{box-sizing:border-box}
body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;margin:2em auto;padding:0 1em;max-width:1250px;color:#222;background:#fff;line-height:1.4}
h1{font-size:1.6em;margin-bottom:.2em} h2{margin-top:1.6em;border-bottom:1px solid #ccc}
table{border-collapse:collapse;margin:.6em 0 1.2em;font-size:.9em;display:block;max-width:100%;overflow-x:auto}
th,td{border:1px solid #ccc;padding:.25em .5em;text-align:right;vertical-align:top}
td .paper{white-space:nowrap} td.nowrap span{white-space:nowrap} .scroll{overflow-x:auto;max-width:100%}
th{background:#f2f2f2} td.text,th.text{text-align:left}
.paper{color:#666} .reproduced{background:#d9f0d3} .notrep{background:#fbd5c8} .undecided{background:#fff2b3} .point{background:#dbe9f6}
.swatch{display:inline-block;width:.8em;height:.8em;margin-right:.35em;vertical-align:baseline;border:1px solid #444}
figure{margin:1em 0 2em} figure img{max-width:100%;border:1px solid #ddd} figcaption{font-size:.9em;color:#444}
code,pre{background:#f6f6f6;padding:.1em .3em;overflow-wrap:anywhere} pre{padding:.6em;overflow-x:auto;white-space:pre-wrap}
.note{color:#555;font-size:.9em}
)";

// Table cells show 6 significant digits; cells holding several values (one per joint) 4.
std::string Num(double v, int digits = 6) {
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

// Table 2 (or any object of per-joint arrays with a "paper" twin): one row per array, ours in
// each joint's cell and the paper's value beside it in grey.
std::string PaperTable(const json& t, const std::string& path) {
  std::string h;
  size_t n = 0;
  for (const auto& [k, v] : t.items())
    if (v.is_object())
      for (const auto& [s, a] : v.items())
        if (a.is_array()) n = std::max(n, a.size());
  if (n == 0) return "";
  h += "<table><tr><th class=\"text\">quantity</th>";
  for (size_t j = 1; j <= n; ++j) h += "<th>joint " + std::to_string(j) + "</th>";
  h += "</tr>\n";
  const json paper = t.value("paper", json::object());
  for (const auto& [k, v] : t.items()) {
    if (!v.is_object() || k == "paper" || k == "joints_holding") continue;
    // linear, sliding, improvement first (the paper's order), then any other row.
    std::vector<std::string> subs;
    for (const char* pref : {"linear", "sliding", "improvement_percent"})
      if (v.contains(pref)) subs.push_back(pref);
    for (const auto& [s, a] : v.items())
      if (std::find(subs.begin(), subs.end(), s) == subs.end()) subs.push_back(s);
    for (const std::string& s : subs) {
      const json& a = v[s];
      if (!a.is_array() || a.empty() || !a[0].is_number()) continue;
      std::string label = k + " " + s;
      if (t.contains(s) && t[s].is_string()) label += " (" + t[s].get<std::string>() + ")";
      h += "<tr><td class=\"text\">" + HtmlEscape(label) + "</td>";
      const json* p = paper.contains(k) && paper[k].contains(s) ? &paper[k][s] : nullptr;
      for (size_t j = 0; j < a.size(); ++j) {
        h += NumCell(a[j], Key(path, k + "." + s) + "[" + std::to_string(j) + "]");
        if (p && j < p->size() && (*p)[j].is_number())
          h.insert(h.size() - 5,
                   " <span class=\"paper\">[" + Num((*p)[j].get<double>()) + "]</span>");
      }
      h += "</tr>\n";
    }
  }
  if (paper.is_object())
    for (const auto& [k, v] : paper.items())
      if (v.is_object())
        for (const auto& [s, a] : v.items())
          if (!(t.contains(k) && t[k].contains(s)) && a.is_array()) {
            h +=
                "<tr class=\"paper\"><td class=\"text\">paper " + HtmlEscape(k + " " + s) + "</td>";
            for (const auto& x : a)
              h += "<td>" + (x.is_number() ? Num(x.get<double>()) : "-") + "</td>";
            h += "</tr>\n";
          }
  return h + "</table>\n<p class=\"note\">Ours in each cell, the paper's value in [grey].</p>\n";
}

// Per-joint quantities of one object (metrics.json tracking, torque, observers.<id>): one row
// per array (nested objects prefix their keys), one column per joint.
void JointRows(const json& o, const std::string& label, const std::string& path, std::string& h,
               size_t& n) {
  for (const auto& [k, v] : o.items()) {
    const std::string l = label.empty() ? k : label + " " + k, p = Key(path, k);
    if (v.is_object()) {
      JointRows(v, l, p, h, n);
      continue;
    }
    h += "<tr><td class=\"text\">" + HtmlEscape(l) + "</td>";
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

std::string JointTable(const json& o, const std::string& path) {
  std::string rows;
  size_t n = 0;
  JointRows(o, "", path, rows, n);
  std::string h = "<table><tr><th class=\"text\">quantity</th>";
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

// Runs as columns, quantities as rows (report.runs: a few runs, many per-joint quantities).
std::string ColumnsTable(const json& runs, const std::string& path) {
  std::vector<std::string> keys;
  std::set<std::string> seen;
  for (const auto& [name, r] : runs.items())
    if (r.is_object())
      for (const auto& [k, v] : r.items())
        if (seen.insert(k).second) keys.push_back(k);
  std::string h = "<table class=\"runs\"><tr><th class=\"text\">quantity (per joint)</th>";
  for (const auto& [name, r] : runs.items())
    h += "<th class=\"text\">" + Swatch(r.is_object() ? r.value("controller", name) : name) +
         HtmlEscape(name) + "</th>";
  h += "</tr>\n";
  for (const auto& k : keys) {
    h += "<tr><td class=\"text\">" + HtmlEscape(k) + "</td>";
    for (const auto& [name, r] : runs.items())
      h += "<td class=\"nowrap\">" +
           (r.is_object() && r.contains(k) ? CellContent(r[k], Key(path, name + "." + k)) : "") +
           "</td>";
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

// One row per entry of an object of objects (report.runs) or of an array (report.rows); one
// column per key (arrays shown joint by joint in one cell).
std::string RowsTable(const json& rows, const std::string& path) {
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
  std::string h = "<table><tr><th class=\"text\">run</th>";
  for (const auto& c : cols) h += "<th class=\"text\">" + HtmlEscape(c) + "</th>";
  h += "</tr>\n";
  for (const auto& [name, r] : list) {
    if (!r->is_object()) continue;
    const std::string who = r->value("controller", name);
    const std::string rp = rows.is_object() ? Key(path, name) : path + "[" + name + "]";
    h += "<tr><td class=\"text\">" + (rows.is_object() ? Swatch(who) : "") + HtmlEscape(name) +
         "</td>";
    for (const auto& c : cols) {
      if (!r->contains(c)) {
        h += "<td></td>";
        continue;
      }
      const json& v = (*r)[c];
      if (v.is_array()) {
        h += "<td>";
        for (size_t j = 0; j < v.size(); ++j)
          h += (j ? " " : "") +
               (v[j].is_number() ? "<span data-json=\"" +
                                       HtmlEscape(rp + "." + c + "[" + std::to_string(j) + "]") +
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
                   (v2[j].is_number()
                        ? "<span data-json=\"" +
                              HtmlEscape(rp + "." + c + "." + k2 + "[" + std::to_string(j) + "]") +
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
        h += NumCell(v, rp + "." + c);
      }
    }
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

// Every claims array anywhere in metrics.json, as a ledger.
void FindClaims(const json& j, const std::string& path,
                std::vector<std::pair<std::string, const json*>>& out) {
  if (!j.is_object()) return;
  for (const auto& [k, v] : j.items()) {
    if (k == "claims" && v.is_array())
      out.push_back({Key(path, k), &v});
    else if (v.is_object() && k != "runs")
      FindClaims(v, Key(path, k), out);
  }
}

std::string ClaimsTable(const json& claims) {
  std::vector<std::string> cols;
  std::set<std::string> seen;
  for (const char* k : {"id", "claim", "paper", "ours", "verdict"}) {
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
      h += "<td class=\"text" + cls + "\">" + HtmlEscape(text) + "</td>";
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
        cmd += (cmd.empty() ? "" : " ") + (a.is_string() ? a.get<std::string>() : a.dump());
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

void WriteAtomically(const fs::path& path, const std::string& content) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp);
    f << content;
    if (!f) throw std::runtime_error("report: cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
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

void WriteReportPage(const std::string& dir, const std::vector<std::string>& clips) {
  const fs::path d(dir);
  const json metrics = ReadJson((d / "metrics.json").string());
  const json scenario =
      fs::exists(d / "scenario.json") ? ReadJson((d / "scenario.json").string()) : json::object();
  const std::string name = scenario.value("name", metrics.value("name", d.filename().string()));
  std::string b = "<h1>armbench: " + HtmlEscape(name) + "</h1>\n";
  if (scenario.contains("description") && scenario["description"].is_string())
    b += "<p>" + HtmlEscape(scenario["description"].get<std::string>()) + "</p>\n";
  b += "<p class=\"note\">Contents: <a href=\"#tables\">tables</a> · <a "
       "href=\"#claims\">claims</a> · "
       "<a href=\"#figures\">figures</a> · <a href=\"#provenance\">provenance</a>. Every number "
       "comes from this directory's metrics.json; a single seed is a point estimate.</p>\n";
  b += "<h2 id=\"tables\">Tables</h2>\n";
  bool any_table = false;
  if (metrics.contains("table2") && metrics["table2"].is_object()) {
    b += "<h3>Table 2: torque estimation error [N m] and improvement [%], ours [paper]</h3>\n" +
         PaperTable(metrics["table2"], "table2");
    any_table = true;
  }
  const json report = metrics.value("report", json::object());
  if (report.is_object() && report.contains("runs") && report["runs"].is_object()) {
    b += "<h3>Controllers</h3>\n" + ColumnsTable(report["runs"], "report.runs");
    any_table = true;
  }
  if (report.is_object() && report.contains("rows") && report["rows"].is_array()) {
    b += "<h3>Sweep: one row per combination</h3>\n<div class=\"scroll\">" +
         RowsTable(report["rows"], "report.rows") + "</div>\n";
    any_table = true;
  }
  for (const char* k : {"tracking", "torque"})
    if (metrics.contains(k) && metrics[k].is_object()) {
      b += "<h3>" + std::string(k) + " (per joint, t &gt;= metrics.from)</h3>\n" +
           JointTable(metrics[k], k);
      any_table = true;
    }
  if (metrics.contains("observers") && metrics["observers"].is_object() &&
      !metrics["observers"].empty()) {
    for (const auto& [id, o] : metrics["observers"].items())
      if (o.is_object())
        b += "<h3>" + Swatch(id) + "observer " + HtmlEscape(id) + " (per joint)</h3>\n" +
             JointTable(o, "observers." + id);
    any_table = true;
  }
  if (!any_table) b += "<p>No tables in metrics.json.</p>\n";

  std::vector<std::pair<std::string, const json*>> ledgers;
  FindClaims(metrics, "", ledgers);
  b += "<h2 id=\"claims\">Claims ledger</h2>\n";
  if (ledgers.empty()) b += "<p>No claims for this result.</p>\n";
  for (const auto& [path, claims] : ledgers)
    b += "<p class=\"note\">metrics.json → " + HtmlEscape(path) + "</p>\n" + ClaimsTable(*claims);

  b += "<h2 id=\"figures\">Figures</h2>\n";
  const fs::path fj = d / "figures" / "figures.json";
  if (!fs::exists(fj)) {
    b += "<p>No figures drawn (run <code>armbench plot " + HtmlEscape(dir) + "</code>).</p>\n";
  } else {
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
  }
  std::vector<std::string> videos;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(d, ec))
    if (e.path().extension() == ".mp4") videos.push_back(e.path().filename().string());
  for (const auto& c : clips)
    if (fs::exists(c)) videos.push_back(fs::relative(fs::absolute(c), fs::absolute(d)).string());
  if (!videos.empty()) {
    b += "<h2 id=\"clips\">Clips</h2>\n";
    for (const auto& v : videos)
      b += "<p><video controls width=\"960\" src=\"" + HtmlEscape(v) + "\"></video><br><a href=\"" +
           HtmlEscape(v) + "\">" + HtmlEscape(v) + "</a></p>\n";
  }
  b += Provenance(scenario, metrics);
  WriteAtomically(d / "report.html", Page("armbench: " + name, b));
}

void WriteReportIndex(const std::string& index_dir, const std::vector<std::string>& result_dirs) {
  fs::create_directories(index_dir);
  std::string b = "<h1>armbench: reproduction reports</h1>\n<ul>\n";
  for (const auto& r : result_dirs) {
    const fs::path page = fs::path(r) / "report.html";
    if (!fs::exists(page)) continue;
    std::string name = fs::path(r).filename().string(), desc;
    if (fs::exists(fs::path(r) / "scenario.json")) {
      const json s = ReadJson((fs::path(r) / "scenario.json").string());
      name = s.value("name", name);
      desc = s.value("description", "");
    }
    b += "<li><a href=\"" +
         HtmlEscape(fs::relative(fs::absolute(page), fs::absolute(index_dir)).string()) + "\">" +
         HtmlEscape(name) + "</a> " + HtmlEscape(desc) + "</li>\n";
  }
  b += "</ul>\n<p class=\"note\">Observer study: er3_table2, er3_noise_study. Controller study: "
       "arm3_sim1..4, arm3_all, arm3_clamped.</p>\n";
  WriteAtomically(fs::path(index_dir) / "index.html", Page("armbench reports", b));
}

}  // namespace armbench::figures
