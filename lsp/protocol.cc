// JSON-RPC framing, URIs and positions (see protocol.h).
#include "lsp/protocol.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace hpn::lsp {

std::optional<std::string> read_message(std::istream& in, std::string* error, size_t max_bytes) {
  error->clear();
  long long length = -1;
  bool any_header = false;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) {
      if (!any_header) continue;  // stray blank lines between messages
      if (length < 0) {
        *error = "a message without a Content-Length header";
        return std::string();
      }
      std::string body(static_cast<size_t>(std::min<long long>(length, static_cast<long long>(max_bytes))),
                       '\0');
      in.read(body.data(), static_cast<std::streamsize>(body.size()));
      if (static_cast<size_t>(in.gcount()) != body.size()) return std::nullopt;
      if (static_cast<size_t>(length) > max_bytes) {
        in.ignore(length - static_cast<long long>(max_bytes));
        *error = "a message of " + std::to_string(length) + " bytes, over the limit";
        return std::string();
      }
      return body;
    }
    any_header = true;
    std::string lower = line;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    const std::string key = "content-length:";
    if (lower.compare(0, key.size(), key) == 0) {
      try {
        length = std::stoll(line.substr(key.size()));
      } catch (...) {
        length = -1;
      }
      if (length < 0) length = -1;
    }
  }
  return std::nullopt;
}

void write_message(std::ostream& out, const json& msg) {
  std::string body = msg.dump(-1, ' ', false, json::error_handler_t::replace);
  out << "Content-Length: " << body.size() << "\r\n\r\n" << body;
  out.flush();
}

namespace {
int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}
}  // namespace

std::string normal_path(const std::string& path) {
  std::error_code ec;
  return std::filesystem::absolute(path, ec).lexically_normal().string();
}

std::string uri_to_path(const std::string& uri) {
  const std::string scheme = "file://";
  std::string rest;
  if (uri.compare(0, scheme.size(), scheme) == 0) {
    rest = uri.substr(scheme.size());
    size_t slash = rest.find('/');
    rest = slash == std::string::npos ? "/" : rest.substr(slash);  // drop an authority
  } else {
    std::string safe;
    for (char c : uri) safe += std::isalnum(static_cast<unsigned char>(c)) || c == '.' ? c : '_';
    rest = "/nonexistent/" + safe;
  }
  std::string out;
  for (size_t i = 0; i < rest.size(); ++i) {
    if (rest[i] == '%' && i + 2 < rest.size() && hex(rest[i + 1]) >= 0 && hex(rest[i + 2]) >= 0) {
      out += static_cast<char>(hex(rest[i + 1]) * 16 + hex(rest[i + 2]));
      i += 2;
    } else {
      out += rest[i];
    }
  }
  return normal_path(out);
}

std::string path_to_uri(const std::string& path) {
  static const char* digits = "0123456789ABCDEF";
  std::string out = "file://";
  for (unsigned char c : normal_path(path)) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += digits[c >> 4];
      out += digits[c & 15];
    }
  }
  return out;
}

namespace {
// UTF-16 code units of the UTF-8 bytes [begin, end) of s.
uint32_t utf16_units(const std::string& s, uint32_t begin, uint32_t end) {
  uint32_t n = 0;
  for (uint32_t i = begin; i < end && i < s.size();) {
    auto c = static_cast<unsigned char>(s[i]);
    uint32_t len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 1;
    n += len == 4 ? 2 : 1;
    i += len;
  }
  return n;
}
}  // namespace

Position position_of(const frontend::SourceFile& f, uint32_t offset) {
  offset = std::min<uint32_t>(offset, static_cast<uint32_t>(f.text.size()));
  auto it = std::upper_bound(f.line_starts.begin(), f.line_starts.end(), offset);
  uint32_t line = static_cast<uint32_t>(it - f.line_starts.begin()) - 1;
  return {line, utf16_units(f.text, f.line_starts[line], offset)};
}

uint32_t offset_of(const frontend::SourceFile& f, Position p) {
  if (f.line_starts.empty()) return 0;
  if (p.line >= f.line_starts.size()) return static_cast<uint32_t>(f.text.size());
  uint32_t i = f.line_starts[p.line];
  uint32_t end =
      p.line + 1 < f.line_starts.size() ? f.line_starts[p.line + 1] : static_cast<uint32_t>(f.text.size());
  uint32_t units = 0;
  while (i < end && units < p.character && f.text[i] != '\n') {
    auto c = static_cast<unsigned char>(f.text[i]);
    uint32_t len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 1;
    units += len == 4 ? 2 : 1;
    i = std::min(i + len, end);
  }
  return i;
}

json range_json(const frontend::SourceFile& f, uint32_t offset, uint32_t length) {
  Position a = position_of(f, offset), b = position_of(f, offset + length);
  return {{"start", {{"line", a.line}, {"character", a.character}}},
          {"end", {{"line", b.line}, {"character", b.character}}}};
}

Position position_from(const json& j) {
  Position p;
  if (j.is_object()) {
    if (j.contains("line") && j["line"].is_number_unsigned()) p.line = j["line"].get<uint32_t>();
    if (j.contains("character") && j["character"].is_number_unsigned())
      p.character = j["character"].get<uint32_t>();
  }
  return p;
}

}  // namespace hpn::lsp
