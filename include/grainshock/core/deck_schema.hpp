#pragma once
// The table of every deck key: its type, default, range and meaning. The
// validator, the defaulting and the generated key reference all read it, so
// a key cannot exist in one and be missing from another.
#include <string>
#include <vector>

namespace grainshock {

// RealMap: a section whose keys are names the deck chooses (species names),
// each holding a number in [min, max]; the names are checked where they are read.
enum class KeyType { Bool, Int, Real, String, Choice, IntList, RealList, Section, SectionList, RealMap };

struct KeySpec {
  std::string path;            // "mesh.cells"; list elements use "[]": "initial.regions[].shape"
  KeyType type = KeyType::Real;
  std::string default_yaml;    // empty: no default (optional unless `required`)
  bool required = false;
  double min = -1e300;         // inclusive bounds for numbers and list elements
  double max = 1e300;
  bool min_exclusive = false;
  std::vector<std::string> choices;  // for Choice
  int min_len = 0, max_len = 1000;    // for lists
  std::string doc;
  // Sections only: absent from the resolved deck unless the user writes them
  // (e.g. initial.shock); other sections are created to hold their defaults.
  bool only_if_given = false;
};

// All keys grainshock knows, in documentation order.
const std::vector<KeySpec>& deck_schema();
const KeySpec* find_key(const std::string& path);

// Markdown reference of every key, generated from the schema.
std::string deck_reference_markdown();

}  // namespace grainshock
