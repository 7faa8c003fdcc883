#include "eval/defense_model.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace sslkit::eval {

using nlohmann::json;

namespace {

[[noreturn]] void bad(const std::string& where, const std::string& what) { throw DataError(what, where); }

std::string str(const json& j, const char* key, const std::string& where, bool required) {
  if (!j.contains(key)) {
    if (required) bad(where, std::string("missing field '") + key + "'");
    return "";
  }
  if (!j[key].is_string()) bad(where, std::string("field '") + key + "' must be a string");
  return j[key].get<std::string>();
}

bool valid_name(const std::string& n) {
  if (n.empty() || n.size() > 64) return false;
  return std::all_of(n.begin(), n.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
  });
}

}  // namespace

DefenseModel DefenseModel::from_json(const json& j, const std::string& where) {
  if (!j.is_object()) bad(where, "a defence model must be a JSON object");
  static const char* keys[] = {"sslkit_defense_model", "name", "style", "description", "basis",
                               "rules", "position_sigma", "defense", "fit"};
  for (auto it = j.begin(); it != j.end(); ++it)
    if (std::find_if(std::begin(keys), std::end(keys), [&](const char* k) { return it.key() == k; }) ==
        std::end(keys))
      bad(where, "unknown field '" + it.key() + "'");
  if (!j.contains("sslkit_defense_model") || !j["sslkit_defense_model"].is_number_integer() ||
      j["sslkit_defense_model"].get<int>() != kFormatVersion)
    bad(where, "field 'sslkit_defense_model' must be 1 (the format version)");
  DefenseModel m;
  m.name = str(j, "name", where, true);
  if (!valid_name(m.name)) bad(where, "field 'name' must be 1-64 characters of a-z, 0-9, '-', '_', '.'");
  m.style = str(j, "style", where, false);
  m.description = str(j, "description", where, false);
  m.basis = str(j, "basis", where, false);
  if (j.contains("rules")) {
    m.rules = str(j, "rules", where, false);
    if (!RuleSet::named(m.rules)) bad(where, "field 'rules': unknown rule set '" + m.rules + "' (2017, div-a, div-b)");
  }
  if (j.contains("position_sigma")) {
    if (!j["position_sigma"].is_number()) bad(where, "field 'position_sigma' must be a number");
    m.position_sigma = j["position_sigma"].get<double>();
    if (!(m.position_sigma >= 0 && m.position_sigma <= 1)) bad(where, "field 'position_sigma' must lie in [0, 1] m");
  }
  if (!j.contains("defense")) bad(where, "missing field 'defense'");
  m.defense = plan::DefenseSetup::from_json(j["defense"], where + ": defense");
  return m;
}

json DefenseModel::to_json() const {
  json j = {{"sslkit_defense_model", kFormatVersion}, {"name", name}, {"rules", rules},
            {"position_sigma", position_sigma}, {"defense", defense.to_json()}};
  if (!style.empty()) j["style"] = style;
  if (!description.empty()) j["description"] = description;
  if (!basis.empty()) j["basis"] = basis;
  return j;
}

// builtin_model_names / builtin_model_text: generated from data/defense-models (builtin_models.cpp).

OpponentModel opponent_from_json(const json& j, const std::string& source) {
  auto m = std::make_shared<DefenseModel>(DefenseModel::from_json(j, source));
  OpponentModel o;
  o.name = m->name;
  o.source = source;
  o.content = j;
  o.hash = content_hash(j);
  o.model = std::move(m);
  return o;
}

const DefenseModel& defense_model_of(const OpponentModel& o) {
  if (!o.model) throw Error("opponent model not parsed", o.source);
  return *o.model;
}

namespace {

json parse_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError(std::string("cannot open: ") + std::strerror(errno), path);
  in.seekg(0, std::ios::end);
  auto size = static_cast<std::streamoff>(in.tellg());
  if (size > (std::streamoff{16} << 20)) throw DataError("a defence model larger than 16 MiB", path);
  in.seekg(0);
  std::string text(static_cast<std::size_t>(std::max<std::streamoff>(0, size)), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw DataError(std::string("invalid JSON: ") + e.what(), path + ": byte " + std::to_string(e.byte));
  }
}

OpponentModel builtin(const std::string& name) {
  const char* text = builtin_model_text(name);
  if (!text) {
    std::string all;
    for (const auto& n : builtin_model_names()) all += (all.empty() ? "" : ", ") + n;
    throw UsageError("no built-in defence model '" + name + "' (" + all + ")", "--opponents");
  }
  return opponent_from_json(json::parse(text), "builtin:" + name);
}

}  // namespace

std::vector<OpponentModel> load_opponents(const std::vector<std::string>& specs) {
  std::vector<OpponentModel> out;
  auto add_builtins = [&] {
    for (const auto& n : builtin_model_names()) out.push_back(builtin(n));
  };
  if (specs.empty()) add_builtins();
  namespace fs = std::filesystem;
  for (const auto& s : specs) {
    if (s == "builtin") {
      add_builtins();
    } else if (s.rfind("builtin:", 0) == 0) {
      out.push_back(builtin(s.substr(8)));
    } else if (fs::is_directory(s)) {
      std::vector<std::string> files;
      for (const auto& e : fs::directory_iterator(s))
        if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path().string());
      std::sort(files.begin(), files.end());
      if (files.empty()) throw UsageError("no *.json defence models in the directory", s);
      for (const auto& f : files) out.push_back(opponent_from_json(parse_file(f), f));
    } else {
      out.push_back(opponent_from_json(parse_file(s), s));
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (out[i].name == out[k].name)
        throw UsageError("two defence models are named '" + out[i].name + "' (" + out[k].source + ", " +
                         out[i].source + ")", "--opponents");
  return out;
}

void save_defense_model(const DefenseModel& m, const std::string& path) {
  write_text_atomic(path, m.to_json().dump(2) + "\n");
}

}  // namespace sslkit::eval
