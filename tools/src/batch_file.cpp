// Batch files (scenarios/BATCH_FORMAT.md) -> BatchSpec: parsing, sweep expansion, case names.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "inundate/tools/batch.hpp"

namespace inundate::tools {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxCases = 10000;
constexpr std::size_t kMaxNameLength = 100;

// Raises "file:line:column: key: message" at the node's position (no position when it has none).
[[noreturn]] void fail(const std::string& file, const YAML::Node& at, const std::string& key,
                       const std::string& message) {
  std::string where = file;
  if (at.IsDefined() && at.Mark().line >= 0)
    where += ":" + std::to_string(at.Mark().line + 1) + ":" + std::to_string(at.Mark().column + 1);
  throw BatchError(where + ": " + (key.empty() ? "" : key + ": ") + message);
}

class Parser {
 public:
  Parser(std::string file, fs::path base_dir) : file_(std::move(file)), base_dir_(std::move(base_dir)) {}

  BatchSpec parse(const std::string& text) {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw BatchError(file_ + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                       ": " + e.msg);
    }
    if (!root.IsMap()) fail(file_, root, "", "a batch file is a map with the keys scenario, set, sweep, ensemble");
    check_keys(root, "", {"scenario", "set", "sweep", "ensemble"});

    BatchSpec spec;
    const YAML::Node scenario = root["scenario"];
    if (!scenario) fail(file_, root, "scenario", "required (the base scenario file, relative to the batch file)");
    const std::string scenario_text = scalar(scenario, "scenario");
    if (scenario_text.empty()) fail(file_, scenario, "scenario", "must not be empty");
    spec.scenario_file = fs::path(scenario_text).is_absolute() ? fs::path(scenario_text) : base_dir_ / scenario_text;

    if (const YAML::Node set = root["set"]) common_ = overrides_of(set, "set");

    const YAML::Node sweep = root["sweep"];
    if (!sweep) fail(file_, root, "sweep", "required");
    if (!sweep.IsMap()) fail(file_, sweep, "sweep", "must be a map with the keys mode, parameters, cases");
    check_keys(sweep, "sweep.", {"mode", "parameters", "cases"});
    const YAML::Node parameters = sweep["parameters"];
    const YAML::Node cases = sweep["cases"];
    spec.mode = sweep["mode"] ? scalar(sweep["mode"], "sweep.mode") : cases && !parameters ? "cases" : "product";
    if (spec.mode != "product" && spec.mode != "zip" && spec.mode != "cases")
      fail(file_, sweep["mode"], "sweep.mode", "'" + spec.mode + "' is not one of product, zip, cases");

    if (spec.mode == "cases") {
      if (parameters) fail(file_, parameters, "sweep.parameters", "not used with mode cases (give each case its set)");
      if (!cases) fail(file_, sweep, "sweep.cases", "required with mode cases");
      expand_cases(cases, spec);
    } else {
      if (cases) fail(file_, cases, "sweep.cases", "only with mode cases");
      if (!parameters) fail(file_, sweep, "sweep.parameters", "required with mode " + spec.mode);
      expand_parameters(parameters, spec);
    }

    if (const YAML::Node ensemble = root["ensemble"]) {
      if (!ensemble.IsMap()) fail(file_, ensemble, "ensemble", "must be a map with the key exceedance");
      check_keys(ensemble, "ensemble.", {"exceedance"});
      if (const YAML::Node levels = ensemble["exceedance"]) {
        if (!levels.IsSequence() || levels.size() == 0)
          fail(file_, levels, "ensemble.exceedance", "must be a non-empty list of depths in m");
        spec.exceedance_levels.clear();
        for (const YAML::Node& level : levels) {
          const double v = number(level, "ensemble.exceedance");
          if (!(v > 0.0)) fail(file_, level, "ensemble.exceedance", "depths must be > 0");
          for (double earlier : spec.exceedance_levels)
            if (exceedance_file_name(earlier) == exceedance_file_name(v))
              fail(file_, level, "ensemble.exceedance", "listed twice");
          spec.exceedance_levels.push_back(v);
        }
      }
    }
    name_cases(spec);
    return spec;
  }

  // Where a path of an override was written (for messages about it); an undefined node when unknown.
  std::map<std::string, YAML::Node> path_marks;

 private:
  void check_keys(const YAML::Node& map, const std::string& prefix, const std::set<std::string>& allowed) {
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(file_, kv.first, prefix + key, "unknown key; allowed: " + list);
      }
    }
  }

  std::string scalar(const YAML::Node& node, const std::string& key) {
    if (!node.IsScalar()) fail(file_, node, key, "must be a single value");
    return node.Scalar();
  }

  double number(const YAML::Node& node, const std::string& key) {
    const std::string text = scalar(node, key);
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(v)) fail(file_, node, key, "'" + text + "' is not a number");
    return v;
  }

  // A map `path: value` of scalars.
  std::vector<scenarios::Override> overrides_of(const YAML::Node& map, const std::string& key) {
    if (!map.IsMap()) fail(file_, map, key, "must be a map of scenario paths to values, e.g. {solver.cfl: 0.1}");
    std::vector<scenarios::Override> out;
    for (const auto& kv : map) {
      const std::string path = kv.first.as<std::string>();
      if (path.empty()) fail(file_, kv.first, key, "empty path");
      out.push_back({path, scalar(kv.second, key + "." + path)});
      if (!path_marks.count(path)) path_marks[path] = kv.first;
    }
    return out;
  }

  void check_not_common(const std::string& path, const YAML::Node& at, const std::string& key) {
    for (const auto& o : common_)
      if (o.path == path) fail(file_, at, key, "'" + path + "' is also in set: a value is either fixed or swept");
  }

  // `path: [v, ...]` or `path: {from, to, step}`.
  std::vector<std::string> values_of(const std::string& path, const YAML::Node& node) {
    const std::string key = "sweep.parameters." + path;
    std::vector<std::string> values;
    if (node.IsSequence()) {
      for (const YAML::Node& v : node) values.push_back(scalar(v, key));
    } else if (node.IsMap()) {
      check_keys(node, key + ".", {"from", "to", "step"});
      for (const char* k : {"from", "to", "step"})
        if (!node[k]) fail(file_, node, key, std::string("a range needs from, to and step; ") + k + " is missing");
      const double from = number(node["from"], key + ".from");
      const double to = number(node["to"], key + ".to");
      const double step = number(node["step"], key + ".step");
      if (!(step > 0.0)) fail(file_, node["step"], key + ".step", "must be > 0");
      if (to < from) fail(file_, node["to"], key + ".to", "must be >= from");
      const double count = std::floor((to - from) / step + 1e-9) + 1.0;
      if (count > static_cast<double>(kMaxCases)) fail(file_, node, key, "more than 10000 values");
      for (int i = 0; i < static_cast<int>(count); ++i) {
        char text[40];
        std::snprintf(text, sizeof text, "%.12g", from + i * step);  // 0.1 + 2 * 0.1 reads 0.3
        values.emplace_back(text);
      }
    } else {
      fail(file_, node, key, "must be a list of values or a range {from: a, to: b, step: s}");
    }
    if (values.empty()) fail(file_, node, key, "no values");
    return values;
  }

  void expand_parameters(const YAML::Node& parameters, BatchSpec& spec) {
    if (!parameters.IsMap() || parameters.size() == 0)
      fail(file_, parameters, "sweep.parameters", "must be a non-empty map of scenario paths to lists of values");
    std::vector<std::vector<std::string>> lists;
    YAML::Node first;
    for (const auto& kv : parameters) {
      const std::string path = kv.first.as<std::string>();
      check_not_common(path, kv.first, "sweep.parameters." + path);
      path_marks[path] = kv.first;
      spec.parameters.push_back(path);
      lists.push_back(values_of(path, kv.second));
      if (spec.mode == "zip" && lists.size() > 1 && lists.back().size() != lists.front().size())
        fail(file_, kv.second, "sweep.parameters." + path,
             std::to_string(lists.back().size()) + " values, but " + spec.parameters.front() + " has " +
                 std::to_string(lists.front().size()) + " (mode zip pairs the lists up)");
    }
    if (spec.mode == "zip") {
      for (std::size_t i = 0; i < lists.front().size(); ++i) {
        BatchCase c;
        for (const auto& list : lists) c.values.push_back(list[i]);
        spec.cases.push_back(std::move(c));
      }
    } else {  // product: the first parameter varies slowest
      double total = 1.0;
      for (const auto& list : lists) total *= static_cast<double>(list.size());
      if (total > static_cast<double>(kMaxCases))
        fail(file_, parameters, "sweep.parameters", "the product has more than 10000 cases");
      std::vector<std::size_t> index(lists.size(), 0);
      for (;;) {
        BatchCase c;
        for (std::size_t p = 0; p < lists.size(); ++p) c.values.push_back(lists[p][index[p]]);
        spec.cases.push_back(std::move(c));
        std::size_t p = lists.size();
        while (p > 0 && ++index[p - 1] == lists[p - 1].size()) index[--p] = 0;
        if (p == 0) break;
      }
    }
    for (BatchCase& c : spec.cases) {
      c.overrides = common_;
      for (std::size_t p = 0; p < spec.parameters.size(); ++p) c.overrides.push_back({spec.parameters[p], c.values[p]});
    }
  }

  void expand_cases(const YAML::Node& cases, BatchSpec& spec) {
    if (!cases.IsSequence() || cases.size() == 0)
      fail(file_, cases, "sweep.cases", "must be a non-empty list of {name, set}");
    if (cases.size() > kMaxCases) fail(file_, cases, "sweep.cases", "more than 10000 cases");
    std::vector<std::vector<scenarios::Override>> sets;
    for (const YAML::Node& item : cases) {
      if (!item.IsMap()) fail(file_, item, "sweep.cases", "each case is a map {name: ..., set: {path: value}}");
      check_keys(item, "sweep.cases.", {"name", "set"});
      BatchCase c;
      if (const YAML::Node name = item["name"]) {
        c.name = scalar(name, "sweep.cases.name");
        check_name(c.name, name);
      }
      std::vector<scenarios::Override> own;
      if (const YAML::Node set = item["set"]) own = overrides_of(set, "sweep.cases.set");
      for (const auto& o : own) {
        check_not_common(o.path, item["set"], "sweep.cases.set." + o.path);
        bool known = false;
        for (const auto& p : spec.parameters) known = known || p == o.path;
        if (!known) spec.parameters.push_back(o.path);
      }
      c.overrides = common_;
      c.overrides.insert(c.overrides.end(), own.begin(), own.end());
      spec.cases.push_back(std::move(c));
      sets.push_back(std::move(own));
    }
    for (std::size_t i = 0; i < spec.cases.size(); ++i) {
      for (const auto& p : spec.parameters) {
        std::string value;
        for (const auto& o : sets[i])
          if (o.path == p) value = o.value;
        spec.cases[i].values.push_back(value);
      }
    }
    // Explicit names must be unique among themselves.
    std::set<std::string> seen;
    std::size_t i = 0;
    for (const YAML::Node& item : cases) {
      const std::string& name = spec.cases[i++].name;
      if (!name.empty() && !seen.insert(name).second)
        fail(file_, item["name"], "sweep.cases.name", "'" + name + "' is used by two cases");
    }
  }

  void check_name(const std::string& name, const YAML::Node& at) {
    const bool ok_chars = !name.empty() && name.size() <= kMaxNameLength &&
                          std::isalnum(static_cast<unsigned char>(name[0])) &&
                          name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._+-") ==
                              std::string::npos;
    if (!ok_chars)
      fail(file_, at, "sweep.cases.name",
           "'" + name + "' is not a folder name: letters, digits and . _ + - only, starting with a letter or digit, "
           "at most 100 characters");
    if (name == "ensemble") fail(file_, at, "sweep.cases.name", "'ensemble' is the folder of the ensemble products");
  }

  // The shortest dotted suffix of `path` with a non-numeric component that no other path ends with.
  static std::string label(const std::string& path, const std::vector<std::string>& all) {
    std::vector<std::string> parts;
    std::stringstream s(path);
    for (std::string part; std::getline(s, part, '.');) parts.push_back(part);
    for (std::size_t n = 1; n <= parts.size(); ++n) {
      std::string suffix;
      bool has_word = false;
      for (std::size_t k = parts.size() - n; k < parts.size(); ++k) {
        suffix += (suffix.empty() ? "" : ".") + parts[k];
        has_word = has_word || parts[k].find_first_not_of("0123456789") != std::string::npos;
      }
      if (!has_word) continue;
      bool unique = true;
      for (const auto& other : all)
        if (other != path && (other == suffix || (other.size() > suffix.size() &&
                                                  other.compare(other.size() - suffix.size(), suffix.size(), suffix) == 0 &&
                                                  other[other.size() - suffix.size() - 1] == '.')))
          unique = false;
      if (unique) return suffix;
    }
    return path;
  }

  static std::string safe(const std::string& text) {
    std::string out;
    for (char ch : text)
      out += std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '+' || ch == '-' ? ch : '-';
    return out;
  }

  // Derived names: "<label>-<value>" per set parameter, joined by "_"; unique (a "-2", "-3" suffix).
  static void name_cases(BatchSpec& spec) {
    std::set<std::string> used{"ensemble"};
    for (const auto& c : spec.cases)
      if (!c.name.empty()) used.insert(c.name);
    for (std::size_t i = 0; i < spec.cases.size(); ++i) {
      BatchCase& c = spec.cases[i];
      if (!c.name.empty()) continue;
      std::string name;
      for (std::size_t p = 0; p < spec.parameters.size(); ++p) {
        if (c.values[p].empty()) continue;
        name += (name.empty() ? "" : "_") + safe(label(spec.parameters[p], spec.parameters)) + "-" + safe(c.values[p]);
      }
      if (name.empty()) name = "case-" + std::to_string(i + 1);
      if (name.size() > kMaxNameLength) name.resize(kMaxNameLength);
      if (!std::isalnum(static_cast<unsigned char>(name[0]))) name = "case" + name;
      std::string unique = name;
      for (int n = 2; used.count(unique); ++n) unique = name + "-" + std::to_string(n);
      used.insert(unique);
      c.name = unique;
    }
  }

  std::string file_;
  fs::path base_dir_;
  std::vector<scenarios::Override> common_;
};

}  // namespace

// yaml-cpp conversions (a map key that is itself a map, ...) throw their own exceptions: as BatchError.
BatchSpec parse_with(Parser& parser, const std::string& text, const std::string& file_name) {
  try {
    return parser.parse(text);
  } catch (const YAML::Exception& e) {
    throw BatchError(file_name + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": " + e.msg);
  }
}

BatchSpec parse_batch(const std::string& yaml_text, const std::string& file_name, const fs::path& base_dir) {
  Parser parser(file_name, base_dir);
  return parse_with(parser, yaml_text, file_name);
}

BatchSpec load_batch(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw BatchError(file.string() + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  Parser parser(file.string(), file.parent_path());
  BatchSpec spec = parse_with(parser, text.str(), file.string());
  spec.file = file;
  if (!fs::is_regular_file(spec.scenario_file))
    throw BatchError(file.string() + ": scenario: " + spec.scenario_file.string() + " is not a file");

  // Every case's overrides through the scenario loader, before anything runs; each distinct problem once.
  std::vector<std::string> problems;
  std::set<std::string> seen;
  std::size_t failing = 0;
  for (BatchCase& c : spec.cases) {
    try {
      c.scenario = scenarios::load_scenario(spec.scenario_file, c.overrides);
    } catch (const scenarios::ScenarioError& e) {
      ++failing;
      if (!seen.insert(e.what()).second) continue;
      std::string where = file.string();
      const auto mark = parser.path_marks.find(e.key());
      if (e.line() == 0 && mark != parser.path_marks.end() && mark->second.Mark().line >= 0)
        where += ":" + std::to_string(mark->second.Mark().line + 1) + ":" + std::to_string(mark->second.Mark().column + 1);
      problems.push_back(where + ": case " + c.name + ": " + e.what());
    }
  }
  if (!problems.empty()) {
    std::string message;
    for (const auto& p : problems) message += (message.empty() ? "" : "\n") + p;
    if (failing > 1) message += "\n(" + std::to_string(failing) + " of " + std::to_string(spec.cases.size()) +
                                " cases rejected by the base scenario; nothing was run)";
    throw BatchError(message);
  }
  return spec;
}

}  // namespace inundate::tools
