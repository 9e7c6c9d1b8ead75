// SPDX-License-Identifier: MIT
#include "core/number_text.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace armbench {

std::string ReadableNumber(const char* format, double v) {
  std::string fmt = format;
  if (!(std::fabs(v) < kFixedPointLimit) && std::isfinite(v)) {
    size_t at = 0;  // the conversion's '%' (not a literal "%%")
    while ((at = fmt.find('%', at)) != std::string::npos && at + 1 < fmt.size() &&
           fmt[at + 1] == '%')
      at += 2;
    const size_t f = at == std::string::npos ? at : fmt.find('f', at);
    if (f != std::string::npos) {
      const size_t dot = fmt.find('.', at);
      std::string width = fmt.substr(at + 1, (dot < f ? dot : f) - at - 1);
      int precision = dot < f ? std::atoi(fmt.c_str() + dot + 1) : 6;
      if (precision < 4) precision = 4;
      fmt = fmt.substr(0, at) + "%#" + width + "." + std::to_string(precision) + "g" +
            fmt.substr(f + 1);
    }
  }
  char buf[128];
  std::snprintf(buf, sizeof(buf), fmt.c_str(), v);
  return buf;
}

std::string FormatForReading(double v, int decimals) {
  const std::string fmt = "%." + std::to_string(decimals) + "f";
  return ReadableNumber(fmt.c_str(), v);
}

}  // namespace armbench
