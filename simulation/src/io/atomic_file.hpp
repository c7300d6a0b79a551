#pragma once
// Internal: replace a file atomically (write PATH.tmp, then rename over PATH), so that a reader
// or a crash sees either the old complete file or the new complete one, never a partial one.
#include <filesystem>
#include <string_view>

namespace inundate::sim::io::detail {

// PATH + ".tmp" in the same directory (rename is atomic only within one file system).
std::filesystem::path temp_path_for(const std::filesystem::path& path);

// Renames `tmp` over `path`. With `durable`, first forces tmp's contents to disk (fsync) and
// afterwards the directory entry, so that the new file survives a power cut as well as a crash.
// Throws std::runtime_error naming `path`; `tmp` is removed on failure.
void commit_file(const std::filesystem::path& tmp, const std::filesystem::path& path, bool durable);

// Writes `text` to PATH.tmp and commits it over `path` (not durable: for regenerable sidecars).
void write_text_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace inundate::sim::io::detail
