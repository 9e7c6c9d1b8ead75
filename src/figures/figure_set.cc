// SPDX-License-Identifier: MIT
#include "figures/figure_set.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/directory_commit.h"
#include "core/error.h"
#include "core/temp_paths.h"
#include "core/temp_registry.h"
#include "core/write_file.h"

namespace armbench::figures {
namespace fs = std::filesystem;

namespace {

constexpr int kParallelGnuplots = 2;

bool OnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  std::string d;
  while (std::getline(dirs, d, ':'))
    if (!d.empty() && access((fs::path(d) / program).c_str(), X_OK) == 0) return true;
  return false;
}

// Starts `gnuplot <script>` in dir with stderr into <script>.log; returns the pid.
pid_t StartGnuplot(const std::string& dir, const std::string& script) {
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("figures: cannot start gnuplot (fork failed)");
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(127);
    const std::string log = script + ".log";
    if (!std::freopen(log.c_str(), "w", stderr)) _exit(127);
    if (!std::freopen("/dev/null", "w", stdout)) _exit(127);
    execlp("gnuplot", "gnuplot", script.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::string GpQuote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::string GpLabel(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"')
      q += "\\\"";
    else if (c == '\\')
      q += "\\\\";
    else if (std::string("_^{}@&~").find(c) != std::string::npos)
      q += std::string("\\\\") + c;
    else
      q += c;
  }
  return q + "\"";
}

FigureSet::FigureSet(const std::string& result_dir)
    : dir_((fs::path(result_dir) / "figures").string()) {
  RemoveStaleTemporaries(dir_);
  tmp_ = CreateTemporaryDir(dir_);
}

FigureSet::~FigureSet() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(tmp_, ec);
  ReleaseTemporary(tmp_);
}

void FigureSet::WriteData(const std::string& name, const std::vector<std::string>& header,
                          const std::vector<std::vector<double>>& columns, int block_column) const {
  std::string f = "#";
  for (const auto& h : header) f += " " + h;
  f += "\n";
  const size_t rows = columns.empty() ? 0 : columns[0].size();
  char buf[40];
  for (size_t r = 0; r < rows; ++r) {
    if (block_column >= 0 && r > 0 && columns[block_column][r] != columns[block_column][r - 1])
      f += "\n\n";
    for (size_t c = 0; c < columns.size(); ++c) {
      const double v = columns[c][r];
      if (std::isnan(v))
        std::snprintf(buf, sizeof(buf), "NaN");
      else if (v == std::floor(v) && std::fabs(v) < 1e15)
        std::snprintf(buf, sizeof(buf), "%.0f", v);
      else
        std::snprintf(buf, sizeof(buf), "%.10g", v);
      f += (c ? " " : "");
      f += buf;
    }
    f += "\n";
  }
  WriteText(name, f);
}

void FigureSet::WriteText(const std::string& name, const std::string& content) const {
  WriteNewFile((fs::path(tmp_) / name).string(), (fs::path(dir_) / name).string(), content);
}

void FigureSet::Add(Figure figure, const std::string& body, int width, int height) {
  std::string s = "# " + figure.title + "\n# Drawn by armbench from";
  for (const auto& d : figure.data) s += " " + d;
  s += ". Edit and redraw in this directory: gnuplot " + figure.stem + ".gp\n";
  char size[64];
  std::snprintf(size, sizeof(size), "size %d,%d", width, height);
  s += "do for [fmt in \"png svg\"] {\n";
  s += "  if (fmt eq \"png\") {\n    set terminal pngcairo " + std::string(size) +
       " enhanced font \"DejaVu Sans,11\"\n  } else {\n    set terminal svg " + size +
       " enhanced font \"DejaVu Sans,11\" background \"#ffffff\"\n  }\n";
  s += "  set output " + GpQuote(figure.stem + ".") + ".fmt\n  reset\n";
  s += "  set encoding utf8\n  set datafile commentschars \"#\"\n";
  s += "  set grid lc rgb \"#dddddd\"\n  set key box opaque samplen 2\n";
  std::istringstream lines(body);
  std::string line;
  while (std::getline(lines, line)) s += "  " + line + "\n";
  s += "  unset multiplot\n  unset output\n}\n";
  WriteText(figure.stem + ".gp", s);
  figures_.push_back(std::move(figure));
}

void FigureSet::DrawAll() const {
  if (!OnPath("gnuplot"))
    throw InputError("gnuplot: not found on PATH; install Debian's gnuplot-nox (tools/setup.sh)");
  std::vector<std::pair<pid_t, std::string>> running;
  std::string failures;
  auto wait_one = [&] {
    int status = 0;
    const pid_t pid = wait(&status);
    for (size_t i = 0; i < running.size(); ++i) {
      if (running[i].first != pid) continue;
      const std::string script = running[i].second;
      running.erase(running.begin() + static_cast<long>(i));
      const std::string log = (fs::path(tmp_) / (script + ".log")).string();
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        failures += "figures: gnuplot " + script + " failed: " + ReadAll(log);
      } else {
        std::error_code ec;  // an empty log is removed; one with warnings is kept beside
        if (fs::file_size(log, ec) == 0 && !ec) fs::remove(log, ec);
      }
      return;
    }
  };
  for (const auto& f : figures_) {
    while (static_cast<int>(running.size()) >= kParallelGnuplots) wait_one();
    running.emplace_back(StartGnuplot(tmp_, f.stem + ".gp"), f.stem + ".gp");
  }
  while (!running.empty()) wait_one();
  if (!failures.empty()) throw RunFailed(failures);  // exit 3: the figures could not be drawn

  nlohmann::json list = nlohmann::json::array();
  for (const auto& f : figures_)
    list.push_back({{"stem", f.stem},
                    {"title", f.title},
                    {"caption", f.caption},
                    {"png", f.stem + ".png"},
                    {"svg", f.stem + ".svg"},
                    {"script", f.stem + ".gp"},
                    {"data", f.data}});
  WriteText("figures.json", list.dump(2) + "\n");
}

void FigureSet::Commit() {
  CommitDirectory(tmp_, dir_);
  committed_ = true;
}

}  // namespace armbench::figures
