// SPDX-License-Identifier: MIT
// Strict JSON reading for scenario files and --set values: nesting deeper than kMaxJsonDepth,
// a key repeated within one object and ill-formed UTF-8 are bad input, reported as one line
// (nlohmann would accept duplicate keys silently, keeping the last one).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace armbench {

constexpr int kMaxJsonDepth = 64;
constexpr size_t kMaxScenarioFileBytes = 16u << 20;  // 16 MiB; the committed ones are < 10 KB

// Parses `text` (comments allowed). Throws InputError "<origin>: <what>" on a syntax error,
// too deep nesting or a duplicate key.
nlohmann::json ParseJsonStrict(const std::string& text, const std::string& origin);

// Like ParseJsonStrict, but returns nullopt on a plain syntax error (for --set values, where
// text that is not JSON is taken as a string). Depth and duplicate keys still throw.
std::optional<nlohmann::json> TryParseJsonStrict(const std::string& text,
                                                 const std::string& origin);

}  // namespace armbench
