// Reading `hpn record`'s JSON lines (records.h).
#include "learn/records.h"

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace hpn::learn {
namespace {

using json = nlohmann::json;

// A malformed line: thrown inside the reader, caught once with its place.
struct Bad {
  std::string what;
  size_t col = 1;
};

const json& field(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key)) throw Bad{std::string("expected a field \"") + key + "\""};
  return j.at(key);
}

std::string text_of(const json& j, const char* what) {
  if (!j.is_string()) throw Bad{std::string("expected ") + what + " as a string, found " + j.dump()};
  return j.get<std::string>();
}

std::vector<std::string> names_of(const json& j, const char* what) {
  if (!j.is_array()) throw Bad{std::string("expected ") + what + " as an array, found " + j.dump()};
  std::vector<std::string> out;
  for (const auto& e : j) out.push_back(text_of(e, what));
  return out;
}

bool is_region(const Episode& ep, const std::string& name) {
  return std::find(ep.regions.begin(), ep.regions.end(), name) != ep.regions.end();
}

// False for a literal over a named region, which learning leaves out.
bool literal_of(const json& j, const Episode& ep, Literal* out) {
  if (!j.is_array() || j.size() != 3)
    throw Bad{"expected a literal as [fluent, [args], value], found " + j.dump()};
  Literal& l = *out;
  l.fluent = text_of(j[0], "a fluent name");
  l.args = names_of(j[1], "a literal's arguments");
  bool region = false;
  for (const auto& a : l.args) {
    if (is_region(ep, a))
      region = true;
    else if (!ep.object_type.count(a))
      throw Bad{"'" + a + "' is not an object of the header"};
  }
  if (j[2].is_boolean()) {
    if (!j[2].get<bool>()) throw Bad{"a false literal is not recorded: " + j.dump()};
    l.value = "true";
    l.boolean = true;
  } else if (j[2].is_null()) {
    l.value = "nothing";
  } else {
    l.value = text_of(j[2], "a literal's value");
    if (is_region(ep, l.value))
      region = true;
    else if (!ep.object_type.count(l.value))
      throw Bad{"value '" + l.value + "' is not an object of the header"};
  }
  return !region;
}

std::vector<Literal> literals_of(const json& j, const Episode& ep, size_t* skipped) {
  if (!j.is_array()) throw Bad{"expected literals as an array, found " + j.dump()};
  std::vector<Literal> out;
  for (const auto& e : j) {
    Literal l;
    if (literal_of(e, ep, &l))
      out.push_back(std::move(l));
    else
      ++*skipped;
  }
  std::sort(out.begin(), out.end());
  return out;
}

// False for a step that takes a named region or a value no name denotes
// (a suggester's); a name the header does not declare is an error.
bool step_of(const json& prim, const json& args, const Episode& ep, Step* s) {
  s->prim = text_of(prim, "a primitive's name");
  s->args = names_of(args, "a primitive's arguments");
  bool symbolic = true;
  for (const auto& a : s->args) {
    if (ep.object_type.count(a)) continue;
    if (is_identifier(a) && !is_region(ep, a)) throw Bad{"'" + a + "' is not an object of the header"};
    symbolic = false;
  }
  return symbolic;
}

void read_header(const json& h, Records* out, Episode* ep) {
  if (!h.is_object() || !h.contains("hpn_record"))
    throw Bad{"expected the header of `hpn record` (a line with \"hpn_record\") first"};
  if (field(h, "hpn_record") != 1) throw Bad{"unknown record version " + field(h, "hpn_record").dump()};
  ep->domain = text_of(field(h, "domain"), "the domain");
  ep->problem = text_of(field(h, "problem"), "the problem");
  for (const auto& t : field(h, "types")) {
    if (!t.is_array() || t.size() != 2) throw Bad{"expected a type as [name, parent], found " + t.dump()};
    std::string name = text_of(t[0], "a type name");
    std::string parent = t[1].is_null() ? "" : text_of(t[1], "a parent type");
    auto [it, fresh] = out->type_parent.emplace(name, parent);
    if (fresh)
      out->types.push_back(name);
    else if (it->second != parent)
      throw Bad{std::string("type '")
                    .append(name)
                    .append("' has parent '")
                    .append(parent)
                    .append("' here and '")
                    .append(it->second)
                    .append("' in an earlier file")};
  }
  for (const auto& [name, parent] : out->type_parent) {
    if (!parent.empty() && !out->type_parent.count(parent))
      throw Bad{std::string("type '")
                    .append(name)
                    .append("' has the undeclared parent '")
                    .append(parent)
                    .append("'")};
    std::set<std::string> up;
    for (std::string t = name; !t.empty(); t = out->type_parent.at(t)) {
      if (!up.insert(t).second) throw Bad{std::string("type '").append(name).append("' is its own ancestor")};
    }
  }
  for (const auto& o : field(h, "objects")) {
    if (!o.is_array() || o.size() != 2) throw Bad{"expected an object as [name, type], found " + o.dump()};
    std::string name = text_of(o[0], "an object name"), type = text_of(o[1], "an object's type");
    if (!out->type_parent.count(type))
      throw Bad{std::string("object '")
                    .append(name)
                    .append("' has the undeclared type '")
                    .append(type)
                    .append("'")};
    if (ep->object_type.emplace(name, type).second) ep->objects.push_back(name);
  }
  if (h.contains("regions")) ep->regions = names_of(h.at("regions"), "a region's name");
}

}  // namespace

bool read_records(const std::string& file, const std::string& text, Records* out, RecordError* error) {
  std::istringstream in(text);
  std::string line;
  size_t n = 0;
  Episode ep;
  ep.file = file;
  bool header = false;
  try {
    while (std::getline(in, line)) {
      ++n;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      json j;
      try {
        j = json::parse(line);
      } catch (const json::parse_error& e) {
        std::string why = e.what();
        auto colon = why.find("syntax error");
        throw Bad{colon == std::string::npos ? why : why.substr(colon), e.byte > 0 ? e.byte : 1};
      }
      if (!header) {
        read_header(j, out, &ep);
        header = true;
        continue;
      }
      Transition t;
      const json& prim = field(j, "prim");
      bool symbolic = step_of(prim, field(j, "args"), ep, &t.step);
      size_t skipped = 0;
      t.before = literals_of(field(j, "before"), ep, &skipped);
      t.after = literals_of(field(j, "after"), ep, &skipped);
      if (j.contains("refused")) {
        for (const auto& r : field(j, "refused")) {
          if (!r.is_array() || r.size() != 2)
            throw Bad{"expected a refused step as [prim, [args]], found " + r.dump()};
          Step s;
          if (step_of(r[0], r[1], ep, &s)) t.refused.push_back(std::move(s));
        }
      }
      if (!symbolic) {
        ++out->skipped_transitions;
        continue;
      }
      out->skipped_literals += skipped;
      t.episode = out->episodes.size();
      t.line = n;
      out->transitions.push_back(std::move(t));
    }
  } catch (const json::exception& e) {  // a field of the wrong kind nlohmann itself refused
    *error = RecordError{n, 1, e.what()};
    return false;
  } catch (const Bad& b) {
    *error = RecordError{n, b.col, b.what};
    return false;
  }
  if (!header) {
    *error = RecordError{1, 1, "expected the header of `hpn record`, found an empty file"};
    return false;
  }
  out->episodes.push_back(std::move(ep));
  return true;
}

}  // namespace hpn::learn
