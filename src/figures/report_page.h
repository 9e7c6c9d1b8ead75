// SPDX-License-Identifier: MIT
// report.html of a result directory: the study's tables (ours beside the paper's), every claims
// ledger with its verdicts, the figures of DIR/figures/figures.json, the clips, and provenance
// (armbench and MuJoCo versions, seed, the command line when metrics.json has "invocation").
// Everything is rendered generically from metrics.json and scenario.json: a missing key omits
// that part of the page. Self-contained: plain HTML and CSS, figures as files beside it, no
// script, no network.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "figures/result_table.h"

namespace armbench::figures {

// Writes DIR/report.html (through a temporary file renamed when complete). clips: paths of MP4
// files to show (linked relative to DIR); *.mp4 files inside DIR are always shown. `tables`:
// the study's tables of the result (StudyInfo::tables), shown first under "Tables".
void WriteReportPage(const std::string& dir, const std::vector<std::string>& clips,
                     const std::vector<ResultTable>& tables = {});

// Writes index.html in `dir` linking the report.html of each result directory once, under the
// heading of its scenario.json "report" (`sections`: report value -> heading, in order; any
// other under "Other results"), with what it is over (one seed, N seeds, draws, a sweep) and
// the count of the paper's claims per verdict.
void WriteReportIndex(const std::string& index_dir, const std::vector<std::string>& result_dirs,
                      std::vector<std::pair<std::string, std::string>> sections);

// HTML-escapes text (& < > ").
std::string HtmlEscape(const std::string& s);

}  // namespace armbench::figures
