#pragma once
// The scene file's JSON Schema (docs/scene.schema.json, draft-07, embedded in the binary at build time)
// and its enforcement with valijson. A violation comes back as one problem in the project's terms: the
// key path of the offending value and a sentence saying what was there and what was expected, built from
// the schema's own "description" of that value (so the schema stays the one source of truth).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tracer/scene/json_path.h"

namespace tt {

struct SchemaProblem {
  JsonPath path;        // where: the offending value, the unknown key, or the object missing a key
  std::string message;  // what, without file or path: "got -1; expected a radius > 0"
};

// The embedded schema, parsed once.
const nlohmann::json& scene_schema();

// Validates a scene document against the schema. Returns the most specific violation (the deepest key
// path valijson reports), or nothing when the document conforms.
std::optional<SchemaProblem> check_scene_schema(const nlohmann::json& document);

// The keys the schema allows in the object at `path` of `document` (a shape's keys depend on its type).
std::vector<std::string> allowed_keys(const nlohmann::json& document, const JsonPath& path);

}  // namespace tt
