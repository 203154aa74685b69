#pragma once
// A deck: the YAML input, validated against the schema, command-line
// overrides applied, and every default filled in ("resolved").
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace grainshock {

class Deck {
 public:
  static constexpr size_t kMaxDeckBytes = size_t(16) << 20;

  // Reads `path`, applies `overrides` ("section.key=value", value parsed as
  // YAML), validates and fills defaults. Throws InputError naming the file,
  // line, key and the expected value.
  static Deck load(const std::string& path, const std::vector<std::string>& overrides = {});
  static Deck from_string(const std::string& yaml_text, const std::string& name = "<string>",
                          const std::vector<std::string>& overrides = {});

  // The fully defaulted deck as YAML text (printed by --check, stored in output).
  std::string resolved_yaml() const;
  const std::vector<std::string>& overrides() const { return overrides_; }
  const std::string& file() const { return file_; }

  // Typed access to resolved values (path like "gas.gamma").
  bool has(const std::string& path) const;
  YAML::Node node(const std::string& path) const;
  double real(const std::string& path) const;
  long integer(const std::string& path) const;
  bool boolean(const std::string& path) const;
  std::string string(const std::string& path) const;
  std::vector<double> reals(const std::string& path) const;
  std::vector<long> integers(const std::string& path) const;

  // "file:line" of a key, or its override, for errors found after validation.
  std::string where(const std::string& path) const;
  std::string where(const YAML::Node& node) const;
  [[noreturn]] void fail(const std::string& path, const std::string& message) const;

  // Applies one "path=value" override: path may index list entries
  // (granular.bins[1].diameter) and name whole sections or lists (the value
  // is then a YAML flow map or list that replaces them).
  void apply_override(const std::string& override_text);
  // Sets a resolved value (used for defaults computed from other keys).
  void set(const std::string& path, const YAML::Node& value);

 private:
  std::string file_;
  YAML::Node root_;
  std::vector<std::string> overrides_;
  std::map<std::string, std::string> override_origin_;  // path -> "key=value"
};

// Closest candidate by edit distance, or "" if none is near.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace grainshock
