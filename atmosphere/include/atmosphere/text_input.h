// Reading the text files the library and its tools take (parameter files, fog
// files, a sweep's spec, manifest and state), with the limits that keep a
// hostile or mistaken input cheap: a size limit checked while reading, a
// nesting limit checked before a JSON document is built, and bounded excerpts
// of values in messages (docs/parameters.md, "Limits").
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "atmosphere/result.h"

namespace atmosphere {

// A parameter or fog file: 16 MiB. The largest valid file is a few spectral
// tables; a table at 0.01 nm steps over 360-830 nm is about 1 MB.
inline constexpr std::size_t kMaxParameterFileBytes = std::size_t{16} << 20;

// Arrays and objects nested in one another in any JSON document the library
// or the tools read (check_json_syntax in params.h applies it). The deepest
// valid document is a sweep manifest: its points, their parameters and a
// spectral table in them, under 10 levels; 100 leaves room and keeps the
// recursive work on the document (copies, messages) far from the stack's end.
inline constexpr int kMaxJsonNestingDepth = 100;

// The most characters of a value or key a message quotes.
inline constexpr std::size_t kMaxExcerptChars = 80;

// The whole of the file at `path`, read in chunks and stopped as soon as it
// exceeds `max_bytes`, so that a FIFO, a device (/dev/zero) or a growing file
// is bounded too. `what` names the file in messages ("parameter file"): e.g.
// `cannot read parameter file "p.json": it is a directory`, or `...: larger
// than the limit of 16 MiB (16777216 bytes) for a parameter file (read
// 16842752 bytes before stopping)`; a missing or unreadable file gets the
// system's reason.
Result<std::string> read_text_file(const std::string& path, std::string_view what,
                                   std::size_t max_bytes);

// `text` itself if it has at most `max_chars` characters (UTF-8 code points),
// else its first max_chars - 3 followed by "..." (never splitting a code point).
// Control characters are written as JSON escapes (\n, \u0001), so an excerpt
// stays on one line.
std::string excerpt(std::string_view text, std::size_t max_chars = kMaxExcerptChars);

// A JSON value's text as nlohmann's dump() writes it (compact), at most
// `max_chars` characters (as excerpt()),
// built without serializing more of the value than it shows: the cost is
// proportional to max_chars, whatever the size of the value. `Json` is an
// nlohmann::basic_json (json or ordered_json); this header does not include it.
template <class Json>
std::string json_excerpt(const Json& value, std::size_t max_chars = kMaxExcerptChars);

// --- Implementation -----------------------------------------------------------

namespace text_input_detail {

// Appends `text` JSON-quoted ("...", with escapes) to `out`, stopping once `out`
// is longer than `limit` bytes.
void append_quoted(std::string_view text, std::size_t limit, std::string& out);

template <class Json>
void append_json(const Json& value, std::size_t limit, std::string& out) {
  // Each level adds at least one character, so the recursion is at most `limit`
  // deep whatever the value's nesting.
  if (out.size() > limit) return;
  if (value.is_object()) {
    out += '{';
    bool first = true;
    for (auto it = value.begin(); it != value.end() && out.size() <= limit; ++it) {
      if (!first) out += ',';
      first = false;
      append_quoted(it.key(), limit, out);
      out += ':';
      append_json(it.value(), limit, out);
    }
    out += '}';
  } else if (value.is_array()) {
    out += '[';
    bool first = true;
    for (auto it = value.begin(); it != value.end() && out.size() <= limit; ++it) {
      if (!first) out += ',';
      first = false;
      append_json(*it, limit, out);
    }
    out += ']';
  } else if (value.is_string()) {
    append_quoted(value.template get_ref<const typename Json::string_t&>(), limit, out);
  } else {
    out += value.dump();  // a number, a boolean or null: a few characters
  }
}

}  // namespace text_input_detail

template <class Json>
std::string json_excerpt(const Json& value, std::size_t max_chars) {
  std::string text;
  // A little more than shown, so that excerpt() knows whether to cut (4 bytes
  // per code point at most).
  text_input_detail::append_json(value, 4 * max_chars + 4, text);
  return excerpt(text, max_chars);
}

}  // namespace atmosphere
