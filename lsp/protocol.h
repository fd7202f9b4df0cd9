// The Language Server Protocol's plumbing: JSON-RPC messages framed by
// Content-Length headers over a byte stream, file URIs to paths and back,
// and byte offsets to LSP positions (0-based lines, UTF-16 code units).
#pragma once
#include <cstdint>
#include <istream>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "frontend/source.h"

namespace hpn::lsp {

using json = nlohmann::json;

// JSON-RPC and LSP error codes.
constexpr int kParseError = -32700;
constexpr int kInvalidRequest = -32600;
constexpr int kMethodNotFound = -32601;
constexpr int kInvalidParams = -32602;
constexpr int kInternalError = -32603;
constexpr int kServerNotInitialized = -32002;
constexpr int kRequestFailed = -32803;

// One framed message's body; nullopt at the end of the stream. A header
// block without a usable Content-Length is skipped; `error` then says why.
// Bodies over `max_bytes` are read and dropped (error set).
std::optional<std::string> read_message(std::istream& in, std::string* error, size_t max_bytes = 64u << 20);
void write_message(std::ostream& out, const json& msg);

// file:///a%20b/c.hpn <-> /a b/c.hpn. Other schemes map to a path under
// /nonexistent/ so that they never meet a real file.
std::string uri_to_path(const std::string& uri);
std::string path_to_uri(const std::string& path);
// Absolute and lexically normal: the key of documents and overlays.
std::string normal_path(const std::string& path);

struct Position {
  uint32_t line = 0, character = 0;
};
Position position_of(const frontend::SourceFile& f, uint32_t offset);
uint32_t offset_of(const frontend::SourceFile& f, Position p);  // clamped to the text
json range_json(const frontend::SourceFile& f, uint32_t offset, uint32_t length);
Position position_from(const json& j);  // {line, character}, missing fields as 0

}  // namespace hpn::lsp
