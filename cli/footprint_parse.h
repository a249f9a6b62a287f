#pragma once
// The `lookup` line format: "u v dudx dvdx dudy dvdy", six numbers separated by blanks. nan and inf are
// accepted (degenerate footprints are valid input). Blank lines and lines starting with '#' are skipped.
#include <optional>
#include <string>

#include "texture/core/footprint.h"

namespace tt {

// Parses one line; nullopt for a blank or comment line. Throws Error "<source> line N: ..." for anything
// that is not exactly six numbers.
std::optional<Footprint> parse_footprint_line(const std::string& line, const std::string& source, long line_no);

}  // namespace tt
