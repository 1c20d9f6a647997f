#pragma once
// Internal helpers of the writers: number formatting and base64, name checks, atomic file
// replacement.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace polyseg::io::detail {

/// Appends the shortest decimal form of a finite double that reads back exactly.
void append_shortest(std::string& text, double value);

/// Appends the base64 encoding (RFC 4648, padded) of `size` bytes.
void append_base64(std::string& text, const void* bytes, std::size_t size);

/// Parses a whole string as a double; false if it is not one.
bool parse_double(std::string_view text, double& value);

/// True if text has none of ',', '"', '#', '\r', '\n' and is not empty (when required).
bool is_plain_field(std::string_view text, bool allow_empty);

/// &, <, >, " and ' replaced by their XML entities.
std::string xml_escape(std::string_view text);

/// Writes content to file in place (removing it again when the write fails). Creates missing
/// parent directories. Throws OutputError naming the file.
void write_file(const std::filesystem::path& file, const std::string& content);

/// Writes content to <file>.tmp, then renames it over file (atomic on POSIX file systems).
/// Creates missing parent directories. Throws OutputError naming the file.
void replace_file(const std::filesystem::path& file, const std::string& content);

}  // namespace polyseg::io::detail
