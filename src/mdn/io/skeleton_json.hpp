// Skeleton <-> JSON, for model sidecars: joints (name, parent, offset, channels), End Sites and
// the unit. Parsing validates like the Skeleton constructor and reports InputError with `where`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "mdn/core/skeleton.hpp"

namespace mdn {

nlohmann::json skeleton_to_json(const Skeleton& s);
Skeleton skeleton_from_json(const nlohmann::json& j, const std::string& where);

/// Reads a JSON file (InputError with the file name for missing files and syntax errors).
nlohmann::json read_json_file(const std::string& path);
void write_json_file(const std::string& path, const nlohmann::json& j);

}  // namespace mdn
