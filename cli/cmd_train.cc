// `hpn train EXPERIENCE.jsonl... -o MODEL`: a model that ranks suggesters'
// candidates (learn/ranker.h), from what `hpn solve --experience` wrote:
// one group per suggester call of a solved run with two or more candidates
// of which the executed plan used one or more (docs/learning.md).
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.h"
#include "driver/pipeline.h"
#include "learn/ranker.h"

namespace hpn::cli {
namespace {

using json = nlohmann::json;

// Reads one file's groups; false with a `FILE:LINE: why` message.
bool read_groups(const std::string& file, std::vector<learn::RankGroup>* groups, size_t* calls,
                 std::string* error) {
  std::ifstream in(file);
  std::string line;
  size_t n = 0, width = groups->empty() ? 0 : groups->front().rows.front().size();
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      json j = json::parse(line);
      ++*calls;
      if (!j.at("solved").get<bool>()) continue;
      learn::RankGroup g;
      bool any = false;
      for (const auto& c : j.at("candidates")) {
        g.rows.push_back(c.at("features").get<std::vector<float>>());
        if (width == 0) width = g.rows.back().size();
        if (g.rows.back().size() != width) throw std::runtime_error("features of another length than before");
        any = any || c.at("used").get<bool>();
        g.labels.push_back(c.at("used").get<bool>() ? 1.0f : 0.0f);
      }
      if (any && g.rows.size() > 1) groups->push_back(std::move(g));
    } catch (const std::exception& e) {
      *error = file + ":" + std::to_string(n) + ": not a line of hpn solve --experience: " + e.what();
      return false;
    }
  }
  return true;
}

}  // namespace

int run_train(const Context&, const TrainOptions& o) {
  frontend::DiagEngine diags;
  auto fail = [&](const std::string& what) {
    diags.report(frontend::DiagKind::BadRecord, ir::SourceLoc::nowhere(), {what});
    std::cerr << diags.render_text(frontend::SourceManager{});
    return kExitInputError;
  };
  if (!driver::inputs_readable(o.files, diags)) {
    std::cerr << diags.render_text(frontend::SourceManager{});
    return kExitInputError;
  }
  std::vector<learn::RankGroup> groups;
  size_t calls = 0;
  for (const auto& f : o.files) {
    std::string error;
    if (!read_groups(f, &groups, &calls, &error)) return fail(error);
  }
  learn::TrainSettings s;
  s.seed = o.seed;
  s.rounds = static_cast<int>(o.rounds);
  std::string error;
  if (!learn::train_ranker(groups, s, o.out, &error)) return fail(error);
  std::cerr << "trained on " << ir::count_of(groups.size(), "suggester call") << " (of " << calls
            << " recorded) into " << o.out << "\n";
  return kExitOk;
}

}  // namespace hpn::cli
