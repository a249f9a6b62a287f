#include "tracer/scene/scene_schema.h"

// GCC 12 warns falsely inside libstdc++ code that valijson's headers inline: -Wrestrict in string
// concatenation (GCC bug 105329) and, under the sanitizers, -Wmaybe-uninitialized in std::regex (GCC bug
// 105562). The warnings are about library code, not this file.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#define VALIJSON_USE_EXCEPTIONS 1
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/utils/nlohmann_json_utils.hpp>
#include <valijson/validator.hpp>

#include <memory>
#include <set>

#include "texture/core/error.h"
#include "tracer/scene/scene_schema_text.h"

namespace tt {

using nlohmann::json;

const json& scene_schema() {
  static const json schema = json::parse(embedded::kSceneSchema);
  return schema;
}

namespace {

const valijson::Schema& compiled_schema() {
  static const std::unique_ptr<valijson::Schema> schema = [] {
    auto s = std::make_unique<valijson::Schema>();
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    valijson::adapters::NlohmannJsonAdapter adapter(scene_schema());
    parser.populateSchema(adapter, *s);
    return s;
  }();
  return *schema;
}

// ---- Walking the schema alongside the document --------------------------------------------------
// Only the constructs docs/scene.schema.json uses are followed: $ref into #/definitions, properties,
// items, and allOf of if/then whose `if` tests `type`, `required` and `const`.

const json* resolve(const json* node) {
  for (int hops = 0; node && node->is_object() && node->contains("$ref") && hops < 16; ++hops)
    node = &scene_schema().at(json::json_pointer(node->at("$ref").get<std::string>().substr(1)));
  return node;
}

bool type_matches(const std::string& type, const json& v) {
  if (type == "string") return v.is_string();
  if (type == "array") return v.is_array();
  if (type == "object") return v.is_object();
  if (type == "number") return v.is_number();
  if (type == "integer") return v.is_number_integer();
  if (type == "boolean") return v.is_boolean();
  return v.is_null();
}

bool condition_holds(const json& cond, const json* inst) {
  if (!inst) return false;
  if (cond.contains("type") && !type_matches(cond["type"].get<std::string>(), *inst)) return false;
  if (cond.contains("required"))
    for (const json& k : cond["required"])
      if (!inst->is_object() || !inst->contains(k.get<std::string>())) return false;
  if (cond.contains("properties") && inst->is_object())
    for (const auto& [k, sub] : cond["properties"].items())
      if (inst->contains(k) && sub.contains("const") && (*inst)[k] != sub["const"]) return false;
  return true;
}

// The `then` schemas that apply to `inst` under `node`.
std::vector<const json*> active_branches(const json* node, const json* inst) {
  std::vector<const json*> out;
  auto consider = [&](const json& s) {
    if (s.contains("if") && s.contains("then") && condition_holds(s["if"], inst)) out.push_back(resolve(&s["then"]));
  };
  consider(*node);
  if (node->contains("allOf"))
    for (const json& s : (*node)["allOf"]) consider(*resolve(&s));
  return out;
}

const json* property_node(const json* node, const json* inst, const std::string& key) {
  node = resolve(node);
  if (!node || !node->is_object()) return nullptr;
  if (node->contains("properties") && (*node)["properties"].contains(key)) return resolve(&(*node)["properties"][key]);
  for (const json* b : active_branches(node, inst))
    if (const json* r = property_node(b, inst, key)) return r;
  return nullptr;
}

const json* items_node(const json* node) {
  node = resolve(node);
  if (!node || !node->is_object() || !node->contains("items")) return nullptr;
  return resolve(&(*node)["items"]);
}

void collect_keys(const json* node, const json* inst, std::set<std::string>& keys) {
  node = resolve(node);
  if (!node || !node->is_object()) return;
  if (node->contains("properties"))
    for (const auto& [k, v] : (*node)["properties"].items()) keys.insert(k);
  for (const json* b : active_branches(node, inst)) collect_keys(b, inst, keys);
}

struct Located {
  const json* node = nullptr;  // schema for the value at the path (nullptr: the schema has none)
  const json* inst = nullptr;  // the value itself (nullptr: absent)
};

Located locate(const json& document, const JsonPath& path) {
  Located at{resolve(&scene_schema()), &document};
  for (const JsonStep& step : path) {
    if (step.index >= 0) {
      at.node = at.node ? items_node(at.node) : nullptr;
      at.inst = at.inst && at.inst->is_array() && size_t(step.index) < at.inst->size() ? &(*at.inst)[size_t(step.index)]
                                                                                       : nullptr;
    } else {
      at.node = at.node ? property_node(at.node, at.inst, step.key) : nullptr;
      at.inst = at.inst && at.inst->is_object() && at.inst->contains(step.key) ? &(*at.inst)[step.key] : nullptr;
    }
  }
  return at;
}

std::string expectation(const json* node) {
  if (!node) return "a valid value";
  if (node->contains("description")) return (*node)["description"].get<std::string>();
  if (node->contains("const")) return "the value " + (*node)["const"].dump();
  if (node->contains("enum")) {
    std::vector<std::string> names;
    for (const json& e : (*node)["enum"]) names.push_back(e.is_string() ? e.get<std::string>() : e.dump());
    return "one of " + join_names(names);
  }
  if (node->contains("type") && (*node)["type"].is_string()) {
    const std::string t = (*node)["type"].get<std::string>();
    return (t == "integer" || t == "array" || t == "object" ? "an " : "a ") + t;
  }
  return "a valid value";
}

// valijson's context is {"<root>", "[shapes]", "[3]", ...}; whether "[3]" is an index or a key named
// "3" depends on what the document holds there.
JsonPath to_path(const std::vector<std::string>& context, const json& document) {
  JsonPath path;
  const json* inst = &document;
  for (size_t i = 1; i < context.size(); ++i) {
    std::string s = context[i];
    if (s.size() >= 2 && s.front() == '[' && s.back() == ']') s = s.substr(1, s.size() - 2);
    if (inst && inst->is_array()) {
      const size_t idx = std::stoul(s);
      path = child(path, idx);
      inst = idx < inst->size() ? &(*inst)[idx] : nullptr;
    } else {
      path = child(path, s);
      inst = inst && inst->is_object() && inst->contains(s) ? &(*inst)[s] : nullptr;
    }
  }
  return path;
}

// The quoted name at the end of a valijson message such as "... constraints: 'raduis'."
std::string quoted_tail(const std::string& text) {
  const size_t end = text.rfind('\'');
  const size_t begin = end == std::string::npos || end == 0 ? std::string::npos : text.rfind('\'', end - 1);
  return begin == std::string::npos ? "" : text.substr(begin + 1, end - begin - 1);
}

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

SchemaProblem translate(const std::vector<std::string>& context, const std::string& what, const json& document) {
  JsonPath path = to_path(context, document);
  const Located at = locate(document, path);
  if (starts_with(what, "Object contains a property that could not be validated")) {
    const std::string key = quoted_tail(what);
    const std::vector<std::string> keys = allowed_keys(document, path);
    return {child(path, key),
            "unknown key '" + key + "'" + did_you_mean(key, keys) + "; valid keys here: " + join_names(keys)};
  }
  if (starts_with(what, "Missing required property")) {
    const std::string key = quoted_tail(what);
    return {path, "missing required key '" + key + "' (" + expectation(property_node(at.node, at.inst, key)) + ")"};
  }
  const std::string got = at.inst ? describe_value(*at.inst) : "nothing";
  std::string hint;
  if (at.inst && at.inst->is_string() && at.node && at.node->contains("enum")) {
    std::vector<std::string> names;
    for (const json& e : (*at.node)["enum"])
      if (e.is_string()) names.push_back(e.get<std::string>());
    hint = did_you_mean(at.inst->get<std::string>(), names);
  }
  return {path, "got " + got + "; expected " + expectation(at.node) + hint};
}

}  // namespace

std::vector<std::string> allowed_keys(const json& document, const JsonPath& path) {
  const Located at = locate(document, path);
  std::set<std::string> keys;
  collect_keys(at.node, at.inst, keys);
  return {keys.begin(), keys.end()};
}

std::optional<SchemaProblem> check_scene_schema(const json& document) {
  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter adapter(document);
  if (validator.validate(compiled_schema(), adapter, &results)) return std::nullopt;
  // valijson reports a failure at the leaf first, then once more at every enclosing level; the first of
  // the deepest errors is the one a person has to fix. An unknown key counts one level below its object
  // (where it is), so a misspelt required key reads "unknown key 'raduis'", not "missing 'radius'".
  auto depth = [](const valijson::ValidationResults::Error& e) {
    return e.context.size() + (starts_with(e.description, "Object contains a property") ? 1 : 0);
  };
  valijson::ValidationResults::Error best;
  bool have = false;
  for (const auto& error : results)
    if (!have || depth(error) > depth(best)) {
      best = error;
      have = true;
    }
  if (!have) return SchemaProblem{{}, "does not match the scene schema"};
  return translate(best.context, best.description, document);
}

}  // namespace tt
