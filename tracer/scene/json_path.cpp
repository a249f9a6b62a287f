#include "tracer/scene/json_path.h"

#include <algorithm>

namespace tt {

JsonPath child(JsonPath path, std::string key) {
  path.push_back({std::move(key), -1});
  return path;
}

JsonPath child(JsonPath path, size_t index) {
  path.push_back({"", int64_t(index)});
  return path;
}

std::string format_path(const JsonPath& path) {
  if (path.empty()) return "(top level)";
  std::string s;
  for (const JsonStep& step : path) {
    if (step.index >= 0) {
      s += '[';
      s += std::to_string(step.index);
      s += ']';
    } else {
      if (!s.empty()) s += '.';
      s += step.key;
    }
  }
  return s;
}

std::string describe_value(const nlohmann::json& value, size_t max_chars) {
  std::string s = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (s.size() > max_chars) s = s.substr(0, max_chars) + "...";
  return s;
}

size_t edit_distance(std::string_view a, std::string_view b) {
  // Three rows of the dynamic-programming table: the transposition step looks two rows back.
  const size_t n = b.size();
  std::vector<size_t> prev2(n + 1), prev(n + 1), cur(n + 1);
  for (size_t j = 0; j <= n; ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= n; ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) cur[j] = std::min(cur[j], prev2[j - 2] + 1);
    }
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return prev[n];
}

std::optional<std::string> nearest_name(std::string_view word, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  size_t best_d = 1 + word.size() / 3;
  for (const std::string& c : candidates) {
    const size_t d = edit_distance(word, c);
    if (d <= best_d && (!best || d < best_d)) {
      best = c;
      best_d = d;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  auto near = nearest_name(word, candidates);
  return near ? " (did you mean '" + *near + "'?)" : "";
}

std::string join_names(const std::vector<std::string>& names) {
  if (names.empty()) return "(none)";
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace tt
