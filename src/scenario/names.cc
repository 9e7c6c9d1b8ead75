// SPDX-License-Identifier: MIT
#include "scenario/names.h"

#include <cstdio>

#include "core/error.h"

namespace armbench {
namespace {

bool InAlphabet(unsigned char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '+' || c == '=' || c == '-';
}

std::string Printable(unsigned char c) {
  if (c >= 0x21 && c < 0x7f) return std::string("'") + static_cast<char>(c) + "'";
  char buf[16];
  std::snprintf(buf, sizeof(buf), "byte 0x%02x", c);
  return buf;
}

// The name as it may be shown on one line: control and non-ASCII bytes escaped, cut to 60.
std::string Shown(const std::string& name) {
  std::string s;
  for (unsigned char c : name) {
    if (s.size() > 60) return s + "...";
    if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\') {
      s += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02x", c);
      s += buf;
    }
  }
  return s;
}

}  // namespace

std::string NameProblem(const std::string& name, size_t max_length) {
  if (name.empty()) return "is empty";
  if (name.size() > max_length)
    return "has " + std::to_string(name.size()) + " characters (at most " +
           std::to_string(max_length) + ")";
  if (name[0] == '.' || name[0] == '-') return std::string("starts with '") + name[0] + "'";
  for (unsigned char c : name)
    if (!InAlphabet(c)) return "contains " + Printable(c);
  return "";
}

void CheckName(const std::string& name, const std::string& file, const std::string& path,
               size_t max_length) {
  const std::string why = NameProblem(name, max_length);
  if (why.empty()) return;
  throw InputError(file, path,
                   "expected a name of 1.." + std::to_string(max_length) +
                       " characters from [A-Za-z0-9._+=-] not starting with '.' or '-', got \"" +
                       Shown(name) + "\", which " + why);
}

std::string SafeName(const std::string& text) {
  std::string s;
  for (unsigned char c : text) s += InAlphabet(c) ? static_cast<char>(c) : '_';
  if (s.empty() || s[0] == '.' || s[0] == '-') s = "_" + s;
  return s;
}

bool IsValidUtf8(const std::string& text) {
  const auto* p = reinterpret_cast<const unsigned char*>(text.data());
  const size_t n = text.size();
  for (size_t i = 0; i < n;) {
    const unsigned char c = p[i];
    size_t len;
    unsigned cp;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      len = 2, cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3, cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4, cp = c & 0x07;
    } else {
      return false;
    }
    if (i + len > n) return false;
    for (size_t k = 1; k < len; ++k) {
      if ((p[i + k] & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (p[i + k] & 0x3F);
    }
    // Overlong forms, surrogates and code points beyond U+10FFFF are ill-formed.
    if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) ||
        (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF)
      return false;
    i += len;
  }
  return true;
}

}  // namespace armbench
