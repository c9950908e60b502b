#pragma once
// Whole-file results (summary.json, calibration.json, tensile.json) are written under path + ".tmp"
// and renamed over path, so a reader never sees a half-written file and a failed write never
// leaves something that looks like a result.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace cobeam {

/// Throws UserError naming the path when the file cannot be written.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

/// The JSON indented by two spaces, with a final newline.
void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& json);

}  // namespace cobeam
