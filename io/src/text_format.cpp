#include "text_format.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <system_error>

#include "polyseg/io/output_error.hpp"

namespace polyseg::io::detail {

void append_shortest(std::string& text, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  text.append(buffer, result.ptr);
}

void append_base64(std::string& text, const void* bytes, std::size_t size) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* in = static_cast<const unsigned char*>(bytes);
  std::size_t at = text.size();
  text.resize(at + 4 * ((size + 2) / 3));
  std::size_t i = 0;
  for (; i + 3 <= size; i += 3) {
    const unsigned triple = (unsigned{in[i]} << 16) | (unsigned{in[i + 1]} << 8) | in[i + 2];
    text[at++] = kAlphabet[(triple >> 18) & 63];
    text[at++] = kAlphabet[(triple >> 12) & 63];
    text[at++] = kAlphabet[(triple >> 6) & 63];
    text[at++] = kAlphabet[triple & 63];
  }
  if (i < size) {
    const bool two = i + 1 < size;
    const unsigned triple = (unsigned{in[i]} << 16) | (two ? unsigned{in[i + 1]} << 8 : 0u);
    text[at++] = kAlphabet[(triple >> 18) & 63];
    text[at++] = kAlphabet[(triple >> 12) & 63];
    text[at++] = two ? kAlphabet[(triple >> 6) & 63] : '=';
    text[at++] = '=';
  }
}

bool parse_double(std::string_view text, double& value) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r'))
    text.remove_suffix(1);
  if (text.empty()) return false;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  return result.ec == std::errc() && result.ptr == text.data() + text.size();
}

bool is_plain_field(std::string_view text, bool allow_empty) {
  if (text.empty()) return allow_empty;
  return text.find_first_of(",\"#\r\n") == std::string_view::npos;
}

std::string xml_escape(std::string_view text) {
  std::string escaped;
  for (char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      case '\'':
        escaped += "&apos;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

void write_file(const std::filesystem::path& file, const std::string& content) {
  std::error_code error;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), error);
  std::ofstream stream(file, std::ios::binary | std::ios::trunc);
  stream << content;
  stream.flush();
  if (!stream) {
    const std::string reason = std::strerror(errno);
    stream.close();
    std::filesystem::remove(file, error);  // a full disk leaves no partial file behind
    throw OutputError("cannot write '" + file.string() + "': " + reason);
  }
}

void replace_file(const std::filesystem::path& file, const std::string& content) {
  std::filesystem::path temporary = file;
  temporary += ".tmp";
  write_file(temporary, content);
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if (error)
    throw OutputError("cannot rename '" + temporary.string() + "' to '" + file.string() +
                      "': " + error.message());
}

}  // namespace polyseg::io::detail
