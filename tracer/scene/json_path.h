#pragma once
// Helpers for messages about JSON documents: key paths in the form `shapes[3].material`, short renderings
// of offending values, and "did you mean" suggestions by edit distance.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace tt {

// One step into a document: an object key, or (when index >= 0) an array element.
struct JsonStep {
  std::string key;
  int64_t index = -1;
};
using JsonPath = std::vector<JsonStep>;

JsonPath child(JsonPath path, std::string key);
JsonPath child(JsonPath path, size_t index);

// `shapes[3].material`; the empty path (the document itself) reads "(top level)".
std::string format_path(const JsonPath& path);

// The value as compact JSON, cut to about `max_chars` with "..." so a huge array stays readable.
std::string describe_value(const nlohmann::json& value, size_t max_chars = 60);

// Optimal-string-alignment distance: insertions, deletions, substitutions and adjacent transpositions
// each cost 1, so the common typo "raduis" is one step from "radius".
size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `word`, if it is close enough to be a plausible typo: at most
// 1 + |word| / 3 edits (a third of the letters wrong is the most a reader still recognises).
std::optional<std::string> nearest_name(std::string_view word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "" when nothing is close.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

// "a, b, c", or "(none)" for an empty list.
std::string join_names(const std::vector<std::string>& names);

}  // namespace tt
