#include "scenario_override.hpp"

#include <charconv>

namespace afmpc::io::detail {
namespace {

/// One step of a key path: a map key, or a list index when `is_index`.
struct Part {
  std::string key;
  std::size_t index = 0;
  bool is_index = false;
};

[[noreturn]] void fail(const std::string& key, const std::string& problem) {
  throw ConfigError("--set " + key + ": " + problem);
}

[[noreturn]] void fail_syntax(const std::string& key, const std::string& problem) {
  fail(key, "malformed key path: " + problem +
                " (a dotted path like mpc.horizon.initial or controllers[1].label)");
}

bool is_delimiter(char c) { return c == '.' || c == '[' || c == ']'; }

/// The index of "[digits]" at key[pos] (key[pos] == '['); `pos` ends after the ']'.
std::size_t parse_index(const std::string& key, std::size_t& pos) {
  const std::size_t close = key.find(']', pos);
  if (close == std::string::npos) fail_syntax(key, "'[' without its ']'");
  const std::string digits = key.substr(pos + 1, close - pos - 1);
  std::size_t index = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size()) {
    fail_syntax(key, "'[" + digits + "]' is not a list index (0, 1, 2, ...)");
  }
  pos = close + 1;
  return index;
}

/// key := name ( '.' name | '[' digits ']' )*, a name being a non-empty run without . [ ].
std::vector<Part> parse_path(const std::string& key) {
  std::vector<Part> parts;
  std::size_t pos = 0;
  bool want_name = true;
  while (pos < key.size() || want_name) {
    if (want_name) {
      const std::size_t start = pos;
      while (pos < key.size() && !is_delimiter(key[pos])) ++pos;
      if (pos == start) {
        if (parts.empty() && pos < key.size() && key[pos] == '[') {
          fail_syntax(key, "it starts with an index, but the top level of a scenario is a map");
        }
        fail_syntax(key, parts.empty() ? "it does not start with a key" : "an empty key after '.'");
      }
      parts.push_back({key.substr(start, pos - start), 0, false});
      want_name = false;
    } else if (key[pos] == '.') {
      ++pos;
      want_name = true;
    } else if (key[pos] == '[') {
      parts.push_back({"", parse_index(key, pos), true});
    } else if (key[pos] == ']') {
      fail_syntax(key, "']' without its '['");
    } else {
      fail_syntax(key, "'.' or '[' expected after ']'");
    }
  }
  return parts;
}

/// The first `count` parts as Field paths spell them: "controllers[1].mpc".
std::string path_text(const std::vector<Part>& parts, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) {
    const Part& p = parts[i];
    if (p.is_index) {
      out.append("[").append(std::to_string(p.index)).append("]");
    } else {
      out.append(out.empty() ? "" : ".").append(p.key);
    }
  }
  return out;
}

/// "a list", "a map", "the scalar 'pid'" (of a defined, non-null node), for "... is X in the file".
std::string describe(const YAML::Node& node) {
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "the scalar '" + node.Scalar() + "'";
}

/// Step `i` of the path is a key inside `controllers[n]` (the scalar form of an entry applies).
bool inside_controller_entry(const std::vector<Part>& parts, std::size_t i) {
  return i == 2 && parts[0].key == "controllers" && parts[1].is_index;
}

/// `- pid` -> `{type: pid}`: the map's `type` shares the entry's own scalar, so a message about
/// the type still points at its line in the file.
void expand_controller_entry(YAML::Node& entry) {
  YAML::Node map(YAML::NodeType::Map);
  map["type"] = entry;  // binds the new map's value to the scalar's data, not to `entry` itself
  entry = map;          // the entry (the list's element) now holds the map
}

/// Moves `current` to the element `parts[i]`; errors name the list and its size.
void step_into_element(YAML::Node& current, const std::string& key, const std::vector<Part>& parts,
                       std::size_t i) {
  const std::string where = path_text(parts, i);
  const std::size_t index = parts[i].index;
  const std::string element = "it has no element [" + std::to_string(index) + "]";
  if (!current.IsDefined() || current.IsNull()) {
    fail(key, "'" + where + "' is not set in the file: " + element + " (set the whole list: --set '" + where +
                  "=[...]')");
  }
  if (!current.IsSequence()) {
    fail(key, "'" + where + "' is " + describe(current) + " in the file, not a list: " + element + " (set '" +
                  where + "' as a whole instead)");
  }
  if (index >= current.size()) {
    fail(key, current.size() == 0
                  ? "'" + where + "' is an empty list: " + element
                  : "'" + where + "' has " + std::to_string(current.size()) +
                        (current.size() == 1 ? " element (index 0" : " elements (indices 0 .. ") +
                        (current.size() == 1 ? "" : std::to_string(current.size() - 1)) + "): " + element);
  }
  current.reset(current[index]);
}

/// Checks that key `parts[i]` can be set in `current` (a map, or nothing yet: made a map).
void require_map(YAML::Node& current, const std::string& key, const std::vector<Part>& parts, std::size_t i) {
  if (inside_controller_entry(parts, i) && current.IsScalar()) expand_controller_entry(current);
  if (!current.IsDefined() || current.IsNull()) current = YAML::Node(YAML::NodeType::Map);
  if (current.IsMap()) return;
  const std::string where = path_text(parts, i);
  const std::string hint = current.IsSequence()
                               ? " (select an element: " + where + "[0]." + parts[i].key + ")"
                               : " (set '" + where + "' as a whole instead)";
  fail(key, "'" + where + "' is " + describe(current) + " in the file, not a map: it has no key '" +
                parts[i].key + "'" + hint);
}

YAML::Node load_value(const Override& o) {
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    fail(o.key, "the value is not valid YAML: " + e.msg);
  }
  if (!value.IsDefined() || value.IsNull()) fail(o.key, "empty value");
  return value;
}

}  // namespace

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::string current;
  for (const char c : key) {
    if (c == '.') {
      if (!current.empty()) parts.push_back(current);
      current.clear();
    } else if (c == '[') {
      if (!current.empty()) parts.push_back(current);
      current.assign(1, '[');
    } else if (c == ']') {
      current.push_back(']');
      parts.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) parts.push_back(current);
  return parts;
}

std::string normalise_key(const std::string& key) {
  const std::vector<Part> parts = parse_path(key);
  return path_text(parts, parts.size());
}

void apply_override(YAML::Node& root, const Override& o) {
  const std::vector<Part> parts = parse_path(o.key);
  const YAML::Node value = load_value(o);
  // `current` is a cursor: reset() moves it; assigning to it would overwrite the tree's node.
  YAML::Node current = root;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const bool last = i + 1 == parts.size();
    if (parts[i].is_index) {
      step_into_element(current, o.key, parts, i);
      if (last) current = value;
      continue;
    }
    require_map(current, o.key, parts, i);
    if (last) {
      current[parts[i].key] = value;
    } else {
      current.reset(current[parts[i].key]);
    }
  }
}

}  // namespace afmpc::io::detail
