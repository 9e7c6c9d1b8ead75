// report.html of a result directory: the study's tables (ours beside the paper's), every claims
// ledger with its verdicts, the figures of DIR/figures/figures.json, the clips, and provenance
// (armbench and MuJoCo versions, seed, the command line when metrics.json has "invocation").
// Everything is rendered generically from metrics.json and scenario.json: a missing key omits
// that part of the page. Self-contained: plain HTML and CSS, figures as files beside it, no
// script, no network.
#pragma once

#include <string>
#include <vector>

namespace armbench::figures {

// Writes DIR/report.html (through a temporary file renamed when complete). clips: paths of MP4
// files to show (linked relative to DIR); *.mp4 files inside DIR are always shown.
void WriteReportPage(const std::string& dir, const std::vector<std::string>& clips);

// Writes index.html in `dir` linking the report.html of each result directory.
void WriteReportIndex(const std::string& index_dir, const std::vector<std::string>& result_dirs);

// HTML-escapes text (& < > ").
std::string HtmlEscape(const std::string& s);

}  // namespace armbench::figures
