// The HTML viewer: one self-contained page (inline SVG, CSS and script, no
// network, no other file) showing a run — the world with a timeline, the
// HPN tree, the statistics — or, for `hpn render --html`, a world alone.
// The page's template, style and script are cli/viewer/, embedded in the
// binary at build time (cli/viewer/embed.cmake); docs/viewer.md describes
// the page and the document it carries.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "cli/viewer_record.h"
#include "planner/hpn.h"
#include "planner/task.h"

namespace hpn::cli {

extern const char* const kViewerHtml;
extern const char* const kViewerCss;
extern const char* const kViewerJs;

// The document the page shows; `run` is null for a world alone.
nlohmann::ordered_json viewer_document(const planner::RunResult* run, const planner::Task& task,
                                       const RunRecorder& rec);
// The page, with the document inlined.
std::string viewer_page(const nlohmann::ordered_json& doc);

}  // namespace hpn::cli
