// The candidate ranking model over XGBoost's C API (ranker.h).
#include "learn/ranker.h"

#include <xgboost/c_api.h>

#include <fstream>
#include <sstream>

namespace hpn::learn {
namespace {

// A DMatrix of rows, freed with its scope.
struct Matrix {
  DMatrixHandle h = nullptr;
  ~Matrix() {
    if (h) XGDMatrixFree(h);
  }
};

bool make_matrix(const std::vector<std::vector<float>>& rows, Matrix* m) {
  size_t cols = rows.empty() ? 0 : rows[0].size();
  std::vector<float> flat;
  flat.reserve(rows.size() * cols);
  for (const auto& r : rows) flat.insert(flat.end(), r.begin(), r.end());
  return XGDMatrixCreateFromMat(flat.data(), rows.size(), cols, -1e30f, &m->h) == 0;
}

std::string last_error() { return std::string("xgboost: ") + XGBGetLastError(); }

}  // namespace

bool train_ranker(const std::vector<RankGroup>& groups, const TrainSettings& s, const std::string& path,
                  std::string* error) {
  std::vector<std::vector<float>> rows;
  std::vector<float> labels;
  std::vector<unsigned> sizes;
  for (const auto& g : groups) {
    rows.insert(rows.end(), g.rows.begin(), g.rows.end());
    labels.insert(labels.end(), g.labels.begin(), g.labels.end());
    sizes.push_back(static_cast<unsigned>(g.rows.size()));
  }
  if (rows.empty()) {
    *error = "no suggester call with a candidate the executed plan used, among two or more";
    return false;
  }
  Matrix m;
  BoosterHandle b = nullptr;
  bool ok = make_matrix(rows, &m) && XGDMatrixSetFloatInfo(m.h, "label", labels.data(), labels.size()) == 0 &&
            XGDMatrixSetUIntInfo(m.h, "group", sizes.data(), sizes.size()) == 0 &&
            XGBoosterCreate(&m.h, 1, &b) == 0;
  const std::string seed = std::to_string(s.seed), depth = std::to_string(s.max_depth);
  for (auto [k, v] : {std::pair<const char*, const char*>{"objective", "rank:pairwise"},
                      {"nthread", "1"},
                      {"tree_method", "exact"},
                      {"eta", "0.3"},
                      {"max_depth", depth.c_str()},
                      {"seed", seed.c_str()},
                      {"verbosity", "0"}})
    ok = ok && XGBoosterSetParam(b, k, v) == 0;
  for (int i = 0; ok && i < s.rounds; ++i) ok = XGBoosterUpdateOneIter(b, i, m.h) == 0;
  bst_ulong len = 0;
  const char* data = nullptr;
  ok = ok && XGBoosterSaveModelToBuffer(b, R"({"format": "json"})", &len, &data) == 0;
  if (!ok) *error = last_error();
  if (ok) {
    std::ofstream out(path, std::ios::binary);
    out.write(data, static_cast<std::streamsize>(len));
    if (!out) {
      *error = "cannot write '" + path + "'";
      ok = false;
    }
  }
  if (b) XGBoosterFree(b);
  return ok;
}

Ranker::~Ranker() {
  if (booster_) XGBoosterFree(booster_);
}

bool Ranker::load(const std::string& path, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = "cannot read '" + path + "'";
    return false;
  }
  std::stringstream text;
  text << in.rdbuf();
  std::string bytes = text.str();
  BoosterHandle b = nullptr;
  if (XGBoosterCreate(nullptr, 0, &b) != 0 || XGBoosterSetParam(b, "nthread", "1") != 0 ||
      XGBoosterLoadModelFromBuffer(b, bytes.data(), bytes.size()) != 0) {
    *error = "'" + path + "' is not a model hpn train wrote (" + last_error() + ")";
    if (b) XGBoosterFree(b);
    return false;
  }
  booster_ = b;
  return true;
}

std::vector<double> Ranker::score(const std::vector<std::vector<float>>& rows) const {
  std::vector<double> out(rows.size(), 0);
  Matrix m;
  if (!booster_ || rows.empty() || !make_matrix(rows, &m)) return out;
  bst_ulong len = 0;
  const float* result = nullptr;
  if (XGBoosterPredict(booster_, m.h, 0, 0, 0, &len, &result) != 0) return out;
  for (size_t i = 0; i < rows.size() && i < len; ++i) out[i] = result[i];
  return out;
}

}  // namespace hpn::learn
