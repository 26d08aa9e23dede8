// Every mutation of a shipped scenario file and of the px4-cascade fuzz seed (a key dropped; a
// value replaced by NaN, an infinity, a huge, tiny, negative or zero number, a string, a list or a
// map) is either accepted or rejected with a ConfigError naming the file and the key; never
// another exception (which the CLI reports as an internal error, exit 1). load_scenario builds
// every controller and the plant, so a numerical failure of a design is part of what is checked;
// nothing is simulated.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>
#include <typeinfo>
#include <variant>
#include <vector>

#include "afmpc/io/scenario_file.hpp"

namespace afmpc::io {
namespace {

namespace fs = std::filesystem;

/// One step of a key path: a map key or a list index.
using Step = std::variant<std::string, std::size_t>;
using Path = std::vector<Step>;

/// "controllers[4].mpc.horizon.rule", the notation of the loader's messages.
std::string path_text(const Path& path, std::size_t length) {
  std::string out;
  for (std::size_t i = 0; i < length; ++i) {
    if (const auto* key = std::get_if<std::string>(&path[i])) {
      out += (out.empty() ? "" : ".") + *key;
    } else {
      out += "[" + std::to_string(std::get<std::size_t>(path[i])) + "]";
    }
  }
  return out;
}
std::string path_text(const Path& path) { return path_text(path, path.size()); }

/// Every key path of the tree under `node` (maps and lists, depth first).
void collect_paths(const YAML::Node& node, Path& prefix, std::vector<Path>& out) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      prefix.emplace_back(kv.first.Scalar());
      out.push_back(prefix);
      collect_paths(kv.second, prefix, out);
      prefix.pop_back();
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      prefix.emplace_back(i);
      out.push_back(prefix);
      collect_paths(node[i], prefix, out);
      prefix.pop_back();
    }
  }
}

/// The node at `path` minus its last step (yaml-cpp: reset() rebinds, operator= would assign).
YAML::Node parent_of(const YAML::Node& root, const Path& path) {
  YAML::Node node = root;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    if (const auto* key = std::get_if<std::string>(&path[i])) {
      node.reset(node[*key]);
    } else {
      node.reset(node[std::get<std::size_t>(path[i])]);
    }
  }
  return node;
}

/// The file's tree with the value at `path` removed.
YAML::Node dropped(const YAML::Node& original, const Path& path) {
  const YAML::Node root = YAML::Clone(original);
  YAML::Node parent = parent_of(root, path);
  if (const auto* key = std::get_if<std::string>(&path.back())) {
    parent.remove(*key);
  } else {
    YAML::Node shorter(YAML::NodeType::Sequence);
    for (std::size_t i = 0; i < parent.size(); ++i) {
      if (i != std::get<std::size_t>(path.back())) shorter.push_back(parent[i]);
    }
    parent = shorter;
  }
  return root;
}

/// The file's tree with the value at `path` replaced by `value` (YAML text).
YAML::Node replaced(const YAML::Node& original, const Path& path, const std::string& value) {
  const YAML::Node root = YAML::Clone(original);
  YAML::Node parent = parent_of(root, path);
  if (const auto* key = std::get_if<std::string>(&path.back())) {
    parent[*key] = YAML::Load(value);
  } else {
    parent[std::get<std::size_t>(path.back())] = YAML::Load(value);
  }
  return root;
}

std::string to_text(const YAML::Node& root) {
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

/// The replacement values: non-finite, extreme, negative, zero, and every wrong kind of node.
const std::vector<std::string>& replacements() {
  static const std::vector<std::string> values = {".nan", ".inf", "-.inf", "1e308",  "-1e308", "1e-300",
                                                  "-1",   "0",    "abc",   "[1, 2]", "{a: 1}"};
  return values;
}

/// The key between the location and the problem of a ConfigError from `file` ("" if none).
std::string key_of(const std::string& message, const std::string& file) {
  if (message.rfind(file, 0) != 0) return "";
  std::size_t start = file.size();
  // "<file>:<line>:<column>: " or "<file>: ".
  if (message.compare(start, 2, ": ") != 0) {
    start = message.find(": ", start);
    if (start == std::string::npos) return "";
  }
  start += 2;
  const std::size_t end = message.find(": ", start);
  return message.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

/// The message names the mutated key: its key is the path, an ancestor or a descendant of it,
/// another entry of the same list (a rule between entries, "> the previous point"), or the
/// message cites the path (a rule between two keys, "a multiple of sample_time_s").
bool names_key(const std::string& message, const std::string& file, const Path& path) {
  const std::string key = key_of(message, file);
  const std::string full = path_text(path);
  if (key.empty()) return false;
  if (key.rfind(full, 0) == 0) return true;  // the path or below it
  for (std::size_t n = 1; n < path.size(); ++n) {
    if (key == path_text(path, n)) return true;
  }
  if (std::holds_alternative<std::size_t>(path.back())) {
    const std::string list = path_text(path, path.size() - 1) + "[";
    if (key.rfind(list, 0) == 0) return true;
  }
  return message.find(full) != std::string::npos;
}

struct Tally {
  int cases = 0;
  int accepted = 0;
  int rejected = 0;
  std::vector<std::string> defects;
};

void check_case(const std::string& file, const std::string& what, const Path& path, const YAML::Node& root,
                Tally& tally) {
  ++tally.cases;
  const std::string label = file + " " + path_text(path) + " " + what;
  try {
    (void)parse_scenario(to_text(root), file);
    ++tally.accepted;
  } catch (const ConfigError& e) {
    ++tally.rejected;
    if (!names_key(e.what(), file, path))
      tally.defects.push_back(label + ": does not name the key: " + e.what());
  } catch (const std::exception& e) {
    tally.defects.push_back(label + ": " + typeid(e).name() + ": " + e.what());
  } catch (...) {
    tally.defects.push_back(label + ": an exception that is not a std::exception");
  }
}

/// The shipped scenarios, and the fuzz seed with px4-cascade entries and a shared px4 block (no
/// shipped scenario has one), so that the px4 keys are mutated too.
std::vector<fs::path> mutated_scenarios() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(AFMPC_SOURCE_DIR) / "scenarios")) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  files.push_back(fs::path(AFMPC_SOURCE_DIR) / "fuzz" / "corpus" / "scenario" / "px4_cascade.yaml");
  return files;
}

TEST(ScenarioMutation, EveryMutationOfTheShippedScenariosIsAcceptedOrRejectedWithTheKey) {
  const auto start = std::chrono::steady_clock::now();
  Tally tally;
  const std::vector<fs::path> files = mutated_scenarios();
  ASSERT_GE(files.size(), 6u);
  for (const fs::path& file : files) {
    const YAML::Node original = YAML::LoadFile(file.string());
    const std::string name = file.filename().string();
    ASSERT_NO_THROW((void)parse_scenario(to_text(original), name)) << name;
    std::vector<Path> paths;
    Path prefix;
    collect_paths(original, prefix, paths);
    for (const Path& path : paths) {
      check_case(name, "dropped", path, dropped(original, path), tally);
      for (const std::string& value : replacements()) {
        check_case(name, "= " + value, path, replaced(original, path, value), tally);
      }
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << tally.cases << " mutations (" << tally.accepted << " accepted, " << tally.rejected
            << " rejected) in " << seconds << " s\n";
  for (const std::string& defect : tally.defects) ADD_FAILURE() << defect;
  EXPECT_GT(tally.accepted, 0);
  EXPECT_GT(tally.rejected, 0);
}

}  // namespace
}  // namespace afmpc::io
