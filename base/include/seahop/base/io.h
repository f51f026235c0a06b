#pragma once
// Output helpers shared by every command: nothing half-written, no NaN in JSON.
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace seahop {

// Writes `content` to `path` through a temporary file in the same folder and a rename, so a reader never
// sees a partial file and an existing file survives a failed write. Throws std::runtime_error on I/O failure.
void write_file_atomic(const std::string& path, const std::string& content);

// Creates the folder (and parents) if missing. Throws InputError if it cannot.
void ensure_directory(const std::string& path);

// A finite double as JSON, or null (never NaN/inf in output files).
nlohmann::json finite_or_null(double v);

// Pretty JSON text with a trailing newline.
std::string dump_json(const nlohmann::json& j);

}  // namespace seahop
