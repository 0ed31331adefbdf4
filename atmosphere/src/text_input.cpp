// Bounded reading of text files and bounded excerpts for messages
// (text_input.h).
#include "atmosphere/text_input.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace atmosphere {
namespace {

// The system's limit on a path's length (Linux's PATH_MAX): a path up to it is
// quoted whole (it is what the user gave), a longer one names no file and is
// quoted as an excerpt.
constexpr std::size_t kMaxPathBytes = 4096;

// "16 MiB (16777216 bytes)", or "300 bytes" for a limit below a KiB.
std::string size_text(std::size_t bytes) {
  const std::string exact = std::to_string(bytes) + " bytes";
  if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0) {
    return std::to_string(bytes >> 20) + " MiB (" + exact + ")";
  }
  if (bytes >= 1024 && bytes % 1024 == 0) {
    return std::to_string(bytes >> 10) + " KiB (" + exact + ")";
  }
  return exact;
}

bool is_continuation(unsigned char c) { return (c & 0xC0) == 0x80; }

// The characters a control character (or a quote or backslash when `quoted`) is
// written as; empty: the byte is written as it is.
std::string escape_of(unsigned char c, bool quoted) {
  switch (c) {
    case '\n':
      return "\\n";
    case '\t':
      return "\\t";
    case '\r':
      return "\\r";
    case '"':
      return quoted ? "\\\"" : "";
    case '\\':
      return quoted ? "\\\\" : "";
    default:
      break;
  }
  if (c < 0x20 || c == 0x7F) {
    char text[8];
    std::snprintf(text, sizeof text, "\\u%04x", static_cast<unsigned>(c));
    return text;
  }
  return "";
}

}  // namespace

Result<std::string> read_text_file(const std::string& path, std::string_view what,
                                   std::size_t max_bytes) {
  if (path.size() > kMaxPathBytes) {
    return Error{"cannot read " + std::string(what) + " \"" + excerpt(path) + "\": the path has " +
                 std::to_string(path.size()) + " bytes, more than the system's limit of " +
                 std::to_string(kMaxPathBytes)};
  }
  const std::string cannot =
      "cannot read " + std::string(what) + " \"" + excerpt(path, kMaxPathBytes) + "\": ";
  const std::string over =
      cannot + "larger than the limit of " + size_text(max_bytes) + " for a " + std::string(what);
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) return Error{cannot + "it is a directory"};
  // A regular file's size is known: refuse a large one without reading it.
  if (std::filesystem::is_regular_file(status)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > max_bytes)
      return Error{over + " (it has " + std::to_string(size) + " bytes)"};
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{cannot + (errno != 0 ? std::strerror(errno) : "cannot be opened")};
  // Read in chunks, checking the limit as the text grows: a FIFO, a device or a
  // file that grows while it is read has no size to check beforehand.
  std::string text;
  char chunk[1 << 16];
  while (in) {
    in.read(chunk, sizeof chunk);
    const auto n = static_cast<std::size_t>(in.gcount());
    if (text.size() + n > max_bytes) {
      return Error{over + " (read " + std::to_string(text.size() + n) + " bytes before stopping)"};
    }
    text.append(chunk, n);
  }
  if (in.bad()) return Error{cannot + (errno != 0 ? std::strerror(errno) : "read error")};
  return text;
}

std::string excerpt(std::string_view text, std::size_t max_chars) {
  // The characters shown for the code point starting at byte `i`, and its
  // length in bytes.
  const auto piece_at = [&](std::size_t i, std::size_t* length) {
    std::size_t n = 1;
    while (n < 4 && i + n < text.size() && is_continuation(static_cast<unsigned char>(text[i + n])))
      ++n;
    *length = n;
    const std::string escaped = escape_of(static_cast<unsigned char>(text[i]), false);
    return escaped.empty() ? std::string(text.substr(i, n)) : escaped;
  };
  // First pass: does the whole text fit in max_chars? (Stops at max_chars + 1.)
  std::size_t chars = 0;
  for (std::size_t i = 0, n = 0; i < text.size() && chars <= max_chars; i += n) {
    const std::string piece = piece_at(i, &n);
    chars += piece.size() == n ? 1 : piece.size();  // an escape counts its characters
  }
  const bool fits = chars <= max_chars;
  const std::size_t budget = fits ? max_chars : (max_chars > 3 ? max_chars - 3 : 0);
  std::string out;
  chars = 0;
  for (std::size_t i = 0, n = 0; i < text.size(); i += n) {
    const std::string piece = piece_at(i, &n);
    const std::size_t width = piece.size() == n ? 1 : piece.size();
    if (chars + width > budget) break;
    out += piece;
    chars += width;
  }
  if (!fits) out += "...";
  return out;
}

namespace text_input_detail {

void append_quoted(std::string_view text, std::size_t limit, std::string& out) {
  out += '"';
  for (std::size_t i = 0; i < text.size() && out.size() <= limit; ++i) {
    const std::string escaped = escape_of(static_cast<unsigned char>(text[i]), true);
    if (escaped.empty()) {
      out += text[i];
    } else {
      out += escaped;
    }
  }
  out += '"';
}

}  // namespace text_input_detail
}  // namespace atmosphere
