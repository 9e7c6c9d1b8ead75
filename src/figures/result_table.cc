// SPDX-License-Identifier: MIT
#include "figures/result_table.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <regex>

#include "figures/report_page.h"

namespace armbench::figures {
using nlohmann::json;

const json* JsonAt(const json& root, const std::string& path) {
  const json* j = &root;
  // A key holding dots or brackets (an ensemble figure "setpoint.iae[0]") is quoted: ['...'].
  static const std::regex part(R"re(\['([^']*)'\]|([^.\[\]]+)|\[(\d+)\])re");
  for (auto it = std::sregex_iterator(path.begin(), path.end(), part); it != std::sregex_iterator();
       ++it) {
    const std::smatch& m = *it;
    if (m[1].matched || m[2].matched) {
      const std::string key = m[1].matched ? m[1].str() : m[2].str();
      if (!j->is_object() || !j->contains(key)) return nullptr;
      j = &(*j)[key];
    } else {
      const size_t i = std::stoul(m[3].str());
      if (!j->is_array() || i >= j->size()) return nullptr;
      j = &(*j)[i];
    }
  }
  return j;
}

TableCell NumberAt(const json& metrics, const std::string& path) {
  TableCell c;
  const json* v = JsonAt(metrics, path);
  if (!v || !v->is_number()) return Text(v && v->is_string() ? v->get<std::string>() : "-");
  c.number = true;
  c.value = v->get<double>();
  c.path = path;
  return c;
}

TableCell IntervalAt(const json& metrics, const std::string& path) {
  TableCell c = NumberAt(metrics, path + ".mean");
  const json* ci = JsonAt(metrics, path + ".ci95");
  if (c.number && ci && ci->is_array() && ci->size() == 2 && (*ci)[0].is_number() &&
      (*ci)[1].is_number()) {
    c.interval = true;
    c.low = (*ci)[0].get<double>(), c.high = (*ci)[1].get<double>();
    c.low_path = path + ".ci95[0]", c.high_path = path + ".ci95[1]";
  }
  return c;
}

TableCell Text(const std::string& text) {
  TableCell c;
  c.text = text;
  return c;
}

TableCell WithPaper(TableCell c, const json& metrics, const std::string& path) {
  const json* p = JsonAt(metrics, path);
  if (p && p->is_number()) {
    c.has_paper = true;
    c.paper = p->get<double>();
    c.paper_path = path;
  }
  return c;
}

TableCell WithDeviation(TableCell c, const json& figures) {
  const json* r = c.number && figures.is_object() && figures.contains(c.path)
                      ? &figures[c.path]
                      : nullptr;
  if (r && r->is_object() && r->value("value", json()).is_number() &&
      r->value("min", json()).is_number() && r->value("max", json()).is_number()) {
    const double v = (*r)["value"], lo = (*r)["min"], hi = (*r)["max"];
    c.has_deviation = true;
    c.deviation = std::max(hi - v, v - lo);
  }
  return c;
}

std::string Significant(double v, int digits) {
  if (!std::isfinite(v)) return std::isnan(v) ? "NaN" : (v > 0 ? "inf" : "-inf");
  char b[40];
  if (v == std::floor(v) && std::fabs(v) < 1e6) {  // a count or a whole number as itself
    std::snprintf(b, sizeof(b), "%.0f", v);
    return std::string(b) == "-0" ? "0" : b;
  }
  // Trailing zeros kept ("12.10", as a table prints its digits), a bare trailing point not.
  std::snprintf(b, sizeof(b), "%#.*g", digits, v);
  std::string s = b;
  const size_t e = s.find('e');
  const size_t end = e == std::string::npos ? s.size() : e;
  if (end > 0 && s[end - 1] == '.') s.erase(end - 1, 1);
  return s == "-0" || s == "-0.000" ? "0" : s;
}

namespace {

std::string Shortest(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "NaN" : (v > 0 ? "inf" : "-inf");
  char b[40];
  const auto r = std::to_chars(b, b + sizeof(b), v);
  return std::string(b, r.ptr);
}

std::string VerdictCss(const std::string& v) {
  if (v == "reproduced") return "reproduced";
  if (v == "not reproduced" || v == "contradicted") return "notrep";
  if (v.rfind("point estimate", 0) == 0) return "point";
  return v.empty() ? "" : "undecided";
}

std::string Span(double v, const std::string& path) {
  return "<span data-json=\"" + HtmlEscape(path) + "\">" + Significant(v) + "</span>";
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string Latex(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': case '%': case '$': case '#': case '_': case '{': case '}':
        o += std::string("\\") + c;
        break;
      case '~':
        o += "\\textasciitilde{}";
        break;
      case '^':
        o += "\\textasciicircum{}";
        break;
      case '\\':
        o += "\\textbackslash{}";
        break;
      case '<':
        o += "\\textless{}";
        break;
      case '>':
        o += "\\textgreater{}";
        break;
      default:
        o += c;
    }
  }
  return o;
}

// A number as LaTeX prints it: a minus sign in math mode, an exponent as \times 10^{k}.
std::string LatexNumber(double v) {
  std::string s = Significant(v);
  const size_t e = s.find('e');
  std::string mant = e == std::string::npos ? s : s.substr(0, e);
  std::string out = mant[0] == '-' ? "$-$" + mant.substr(1) : mant;
  if (e != std::string::npos)
    out += "$\\times 10^{" + std::to_string(std::atoi(s.c_str() + e + 1)) + "}$";
  return out;
}

}  // namespace

std::string TableHtml(const ResultTable& t) {
  std::string h = "<table class=\"study\" id=\"table-" + HtmlEscape(t.id) + "\"><caption>" +
                  HtmlEscape(t.title) + "</caption>\n<tr>";
  for (size_t c = 0; c < t.header.size(); ++c)
    h += std::string("<th") + (c == 0 ? " class=\"text\"" : "") + ">" + HtmlEscape(t.header[c]) +
         "</th>";
  h += "</tr>\n";
  for (const auto& row : t.rows) {
    h += "<tr>";
    for (size_t c = 0; c < row.size(); ++c) {
      const TableCell& x = row[c];
      const std::string css = VerdictCss(x.verdict);
      h += "<td class=\"" + std::string(x.number ? "num" : "text") + (css.empty() ? "" : " " + css) +
           "\">";
      if (x.number) {
        h += Span(x.value, x.path);
        if (x.has_deviation) {  // two digits: a bound on the round-off, not a measurement
          char d[32];
          std::snprintf(d, sizeof(d), "%.2g", x.deviation);
          h += " <span class=\"spread\">&plusmn;" + std::string(d) + "</span>";
        }
        if (x.interval)
          h += "<br><span class=\"ci\">[" + Span(x.low, x.low_path) + ", " +
               Span(x.high, x.high_path) + "]</span>";
        if (x.has_paper)
          h += "<br><span class=\"paper\">paper " + Span(x.paper, x.paper_path) + "</span>";
      } else {
        h += HtmlEscape(x.text);
      }
      h += "</td>";
    }
    h += "</tr>\n";
  }
  h += "</table>\n";
  if (!t.note.empty()) h += "<p class=\"note\">" + HtmlEscape(t.note) + "</p>\n";
  return h;
}

std::string TableCsv(const ResultTable& t) {
  const size_t n = t.header.size();
  std::vector<bool> ci(n, false), paper(n, false), deviation(n, false);
  for (const auto& row : t.rows)
    for (size_t c = 0; c < row.size() && c < n; ++c) {
      ci[c] = ci[c] || row[c].interval;
      paper[c] = paper[c] || row[c].has_paper;
      deviation[c] = deviation[c] || row[c].has_deviation;
    }
  std::string s;
  for (size_t c = 0; c < n; ++c) {
    s += (c ? "," : "") + CsvField(t.header[c]);
    if (ci[c]) s += "," + CsvField(t.header[c] + " ci95 low") + "," + CsvField(t.header[c] + " ci95 high");
    if (paper[c]) s += "," + CsvField(t.header[c] + " paper");
    if (deviation[c]) s += "," + CsvField(t.header[c] + " roundoff deviation");
  }
  s += "\n";
  for (const auto& row : t.rows) {
    for (size_t c = 0; c < n; ++c) {
      const TableCell x = c < row.size() ? row[c] : TableCell{};
      s += (c ? "," : "") + (x.number ? Shortest(x.value) : CsvField(x.text));
      if (ci[c]) s += x.interval ? "," + Shortest(x.low) + "," + Shortest(x.high) : ",,";
      if (paper[c]) s += x.has_paper ? "," + Shortest(x.paper) : ",";
      if (deviation[c]) s += x.has_deviation ? "," + Shortest(x.deviation) : ",";
    }
    s += "\n";
  }
  return s;
}

std::string TableLatex(const ResultTable& t) {
  std::string s = "% armbench: " + t.title + "\n% Needs \\usepackage{booktabs}. Cells: mean [95 % "
                  "interval low, high], the paper's value in parentheses; 4 significant digits "
                  "(every digit: " + t.id + ".csv).\n";
  s += "\\begin{table}[htbp]\n\\centering\n\\small\n\\caption{" + Latex(t.title) + "}\n\\label{tab:" +
       t.id + "}\n\\begin{tabular}{l";
  for (size_t c = 1; c < t.header.size(); ++c) s += "r";
  s += "}\n\\toprule\n";
  for (size_t c = 0; c < t.header.size(); ++c) s += (c ? " & " : "") + Latex(t.header[c]);
  s += " \\\\\n\\midrule\n";
  for (const auto& row : t.rows) {
    for (size_t c = 0; c < t.header.size(); ++c) {
      const TableCell x = c < row.size() ? row[c] : TableCell{};
      std::string cell = x.number ? LatexNumber(x.value) : Latex(x.text);
      if (x.has_deviation) cell += " $\\pm$" + LatexNumber(x.deviation);
      if (x.interval) cell += " [" + LatexNumber(x.low) + ", " + LatexNumber(x.high) + "]";
      if (x.has_paper) cell += " (" + LatexNumber(x.paper) + ")";
      s += (c ? " & " : "") + cell;
    }
    s += " \\\\\n";
  }
  s += "\\bottomrule\n\\end{tabular}\n";
  if (!t.note.empty()) s += "\\par\\smallskip\\footnotesize " + Latex(t.note) + "\n";
  return s + "\\end{table}\n";
}

}  // namespace armbench::figures
