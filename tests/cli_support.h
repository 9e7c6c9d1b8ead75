// SPDX-License-Identifier: MIT
// Helpers for tests that run the armbench binary: a scratch directory and a command runner
// that captures exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>
#include "build_info.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace armbench::testing {

// A fresh directory under the system temp dir, removed at scope exit.
class ScratchDir {
 public:
  ScratchDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "armbench-test-XXXXXX").string();
    path_ = mkdtemp(tmpl.data());
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void WriteFile(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
}

// A result file without the record of how it was made (metrics.json's "invocation", the
// command lines heading report.txt), for comparing the results of two command lines.
inline std::string ReadResultFile(const std::string& path) {
  std::string text = ReadFile(path);
  const std::string name = std::filesystem::path(path).filename().string();
  if (name == "report.txt" && text.rfind("command:", 0) == 0)
    return text.substr(text.find("\n\n") + 2);
  if (name != "metrics.json" || text.empty()) return text;
  std::string out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)  // drop the "invocation" object (dump(2))
    if (line.rfind("  \"invocation\": {", 0) == 0) {
      while (std::getline(in, line) && line.rfind("  }", 0) != 0) {
      }
    } else {
      out += line + "\n";
    }
  return out;
}

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

// Runs `armbench <args>` (args are passed to the shell as written), after `prefix` (e.g.
// "cd DIR && HOME=X " or "ulimit -f 8; ").
inline CliResult RunArmbench(const std::string& args, const std::string& prefix = "") {
  ScratchDir io;
  const std::string cmd = prefix + std::string(ARMBENCH_EXE) + " " + args + " >" + (io / "out") +
                          " 2>" + (io / "err") + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadFile(io / "out");
  r.err = ReadFile(io / "err");
  return r;
}

}  // namespace armbench::testing
