#pragma once
#include <filesystem>

namespace oac {

// Root of the shipped data (mjcf/, scenarios/, tools/): $OACBENCH_DATA_DIR if set,
// else the source tree the binary was built from.
std::filesystem::path data_dir();
// The checkout this binary was built from (for provenance: its git revision).
std::filesystem::path source_dir();
inline std::filesystem::path mjcf_dir() { return data_dir() / "mjcf"; }
inline std::filesystem::path scenarios_dir() { return data_dir() / "scenarios"; }
inline std::filesystem::path tools_dir() { return data_dir() / "tools"; }

// Reads a whole text file; throws std::runtime_error naming the path on failure.
std::string read_text_file(const std::filesystem::path& path);

// Writes a file atomically (temporary file in the same folder, then rename), so a
// reader or a killed process never sees half of it.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

}  // namespace oac
