// SPDX-License-Identifier: MIT
// text_scan.hpp — tiny allocation-free helpers for the line parsers.
#pragma once

#include <charconv>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace odomice::recording {

inline std::size_t leading_spaces(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && s[i] == ' ') ++i;
  return i;
}

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

inline void skip_spaces(const char*& p, const char* end) {
  while (p < end && (*p == ' ' || *p == '\t')) ++p;
}

// Parses a decimal integer at p (optional '-'), advancing p; nullopt if none.
template <class T>
inline std::optional<T> parse_int(const char*& p, const char* end, int base = 10) {
  T v{};
  const auto [q, ec] = std::from_chars(p, end, v, base);
  if (ec != std::errc() || q == p) return std::nullopt;
  p = q;
  return v;
}

// The whole of `s` (trimmed) as an integer, or nullopt.
template <class T>
inline std::optional<T> parse_whole_int(std::string_view s, int base = 10) {
  s = trim(s);
  const char* p = s.data();
  const char* end = p + s.size();
  auto v = parse_int<T>(p, end, base);
  if (!v || p != end) return std::nullopt;
  return v;
}

// "key: value # comment" → key and raw value; nullopt when the line is not a
// mapping entry. The value keeps quotes; see yaml_scalar().
struct KeyValue {
  std::string_view key;
  std::string_view value;
};

inline std::optional<KeyValue> split_key(std::string_view s) {
  // A key ends at the first ": " or at a final ':'.
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '"' || c == '\'' || c == '#' || c == '[' || c == '{') return std::nullopt;
    if (c == ':' && (i + 1 == s.size() || s[i + 1] == ' ')) {
      if (i == 0) return std::nullopt;
      return KeyValue{trim(s.substr(0, i)), trim(s.substr(i + 1))};
    }
  }
  return std::nullopt;
}

// A YAML scalar as text: "double quoted" (with \" \\ \n \t escapes),
// 'single quoted' ('' is a quote) or plain (a " #" comment is cut off).
// nullopt for an unterminated quote.
inline std::optional<std::string> yaml_scalar(std::string_view v) {
  v = trim(v);
  std::string out;
  if (!v.empty() && v.front() == '"') {
    for (std::size_t i = 1; i < v.size(); ++i) {
      const char c = v[i];
      if (c == '"') return out;
      if (c == '\\' && i + 1 < v.size()) {
        const char e = v[++i];
        switch (e) {
          case 'n': out += '\n'; break;
          case 't': out += '\t'; break;
          case '0': out += '\0'; break;
          default: out += e; break;  // \" \\ \/ and anything else verbatim
        }
      } else {
        out += c;
      }
    }
    return std::nullopt;
  }
  if (!v.empty() && v.front() == '\'') {
    for (std::size_t i = 1; i < v.size(); ++i) {
      if (v[i] == '\'') {
        if (i + 1 < v.size() && v[i + 1] == '\'') {
          out += '\'';
          ++i;
          continue;
        }
        return out;
      }
      out += v[i];
    }
    return std::nullopt;
  }
  if (v.starts_with("#")) return std::string();  // only a comment
  const auto hash = v.find(" #");
  if (hash != std::string_view::npos) v = trim(v.substr(0, hash));
  if (v == "~" || v == "null") v = {};
  return std::string(v);
}

}  // namespace odomice::recording
