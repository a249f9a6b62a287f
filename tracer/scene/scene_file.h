#pragma once
// Scene files: JSON, described in docs/scene-format.md and checked against docs/scene.schema.json (which
// is embedded in the binary). Loading gives a validated SceneDescription with every name resolved to an
// index, every path made absolute and every OBJ mesh read.
//
// Every problem throws tt::Error with one complete message:
//   <file>:<line>:<column>: malformed JSON: <reason>
//   <file>: <key path>: <what was there>; expected <what is allowed>   e.g. shapes[3].radius: got -1; ...
//   <file>: shapes[3].raduis: unknown key 'raduis' (did you mean 'radius'?); valid keys here: ...
//   <file>: shapes[3].material: undefined material 'gold'; defined materials: chrome, floor
#include <string>

#include <nlohmann/json.hpp>

#include "tracer/scene/mesh_limit.h"
#include "tracer/scene/scene_description.h"

namespace tt {

// Reads, parses, validates and resolves the scene file at `path`; relative paths inside it are taken
// from the file's folder. All of its meshes together may hold at most `mesh_limit` triangles and as many
// vertices (tracer/scene/mesh_limit.h); the one that would pass it throws Error with its size and key path.
SceneDescription load_scene_file(const std::string& path, uint64_t mesh_limit = kDefaultMeshLimit);

// The same for a document already parsed: `file` names it in messages, `dir` is the folder relative
// paths start from.
SceneDescription parse_scene(const nlohmann::json& document, const std::string& file, const std::string& dir,
                             uint64_t mesh_limit = kDefaultMeshLimit);

// Parses JSON text; a syntax error throws Error "<file>:<line>:<column>: malformed JSON: <reason>", and
// so does an object that repeats a key (JSON would silently keep the last one).
nlohmann::json parse_json_text(const std::string& text, const std::string& file);

}  // namespace tt
