// SPDX-License-Identifier: MIT
// The figures of one result directory: data files and gnuplot scripts written into
// DIR/figures/, then drawn by gnuplot as <stem>.png and <stem>.svg beside them, so a user can
// restyle a figure by editing <stem>.gp and running `gnuplot <stem>.gp` in that directory.
// DIR/figures/figures.json lists every figure (stem, title, caption, files) for the report page.
// Everything is written into a temporary "DIR/figures.tmp-<pid>-<random>" that Commit() puts
// in place of DIR/figures (core/directory_commit.h): a failed drawing (a full disk, a gnuplot
// error) leaves the earlier figures as they were.
#pragma once

#include <string>
#include <vector>

namespace armbench::figures {

struct Figure {
  std::string stem;               // file name without extension, e.g. "fig2_torque"
  std::string title;              // one line, shown above the figure on the report page
  std::string caption;            // what is drawn, from which data, and how to read it
  std::vector<std::string> data;  // data files the script reads
};

class FigureSet {
 public:
  // Creates the temporary (InputError naming DIR/figures when it cannot, WriteFailed on a
  // full disk).
  explicit FigureSet(const std::string& result_dir);
  ~FigureSet();  // removes the temporary unless committed
  FigureSet(const FigureSet&) = delete;
  FigureSet& operator=(const FigureSet&) = delete;

  // Writes a whitespace-separated data file: one comment line naming the columns, then rows.
  // columns[c][r]; all columns the same length. Numbers with 10 significant digits, except
  // integral values (counts), which are written exactly.
  // block_column >= 0: two blank lines wherever that column's value changes, so gnuplot's
  // `index i` selects one block (e.g. one joint).
  void WriteData(const std::string& name, const std::vector<std::string>& header,
                 const std::vector<std::vector<double>>& columns, int block_column = -1) const;
  void WriteText(const std::string& name, const std::string& content) const;

  // Adds a figure whose gnuplot commands are `body` (run once for PNG, once for SVG, after a
  // `reset`), drawn at width x height px.
  void Add(Figure figure, const std::string& body, int width, int height);

  // Runs gnuplot on every script (two at a time) and writes figures.json. Throws
  // std::runtime_error with gnuplot's message when a script fails, InputError when gnuplot is
  // not installed.
  void DrawAll() const;
  // Replaces DIR/figures with the drawn figures (RunFailed when they cannot be moved there).
  void Commit();

  const std::vector<Figure>& figures() const { return figures_; }
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;  // DIR/figures, as the user sees it
  std::string tmp_;  // where the files are written until Commit
  bool committed_ = false;
  std::vector<Figure> figures_;
};

// Quotes s for a gnuplot string literal ("..." with \" and \\ escaped), e.g. a file name.
std::string GpQuote(const std::string& s);
// Same for text shown in an enhanced-text title, label or key: _ ^ { } @ & ~ are shown
// literally (not as sub/superscripts), so "sofpd_s" reads "sofpd_s".
std::string GpLabel(const std::string& s);

}  // namespace armbench::figures
