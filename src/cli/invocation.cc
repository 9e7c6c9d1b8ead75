// SPDX-License-Identifier: MIT
#include "cli/invocation.h"

namespace armbench {

std::string ShellCommandLine(const std::vector<std::string>& argv) {
  std::string line;
  for (const std::string& w : argv) {
    if (!line.empty()) line += ' ';
    const bool plain = !w.empty() && w.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789_-+=./:,@%") == std::string::npos;
    if (plain) {
      line += w;
      continue;
    }
    line += '\'';
    for (char c : w) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += '\'';
  }
  return line;
}

nlohmann::json InvocationJson(const RunArgs& a) {
  return {{"argv", a.argv}, {"sets", a.sets}, {"cwd", a.cwd}};
}

std::string InvocationHeader(const RunArgs& a) {
  std::string sets;
  for (const std::string& s : a.sets) sets += (sets.empty() ? "" : " ") + ShellCommandLine({s});
  return "command:   " + ShellCommandLine(a.argv) + "\ndirectory: " + a.cwd +
         "\noverrides: " + (sets.empty() ? "none" : sets) + "\n\n";
}

}  // namespace armbench
