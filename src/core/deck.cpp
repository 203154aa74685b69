#include "grainshock/core/deck.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "grainshock/core/deck_schema.hpp"
#include "grainshock/core/error.hpp"

namespace grainshock {

namespace {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  std::string part;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  return parts;
}

std::string parent_of(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? std::string() : path.substr(0, dot);
}

std::string leaf_of(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

std::string join(const std::vector<std::string>& words, const std::string& sep = ", ") {
  std::string out;
  for (size_t i = 0; i < words.size(); ++i) out += (i ? sep : "") + words[i];
  return out;
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t sub = prev[j - 1] + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::vector<const KeySpec*> children_of(const std::string& schema_prefix) {
  std::vector<const KeySpec*> out;
  for (const auto& k : deck_schema())
    if (parent_of(k.path) == schema_prefix) out.push_back(&k);
  return out;
}

std::string describe_expected(const KeySpec& k) {
  std::ostringstream e;
  auto range = [&]() {
    std::ostringstream r;
    if (k.min > -1e299) r << (k.min_exclusive ? " > " : " >= ") << k.min;
    if (k.max < 1e299) r << (k.min > -1e299 ? " and" : "") << " <= " << k.max;
    return r.str();
  };
  switch (k.type) {
    case KeyType::Bool: e << "true or false"; break;
    case KeyType::Int: e << "an integer" << range(); break;
    case KeyType::Real: e << "a number" << range(); break;
    case KeyType::String: e << "a string"; break;
    case KeyType::Choice: e << "one of: " << join(k.choices); break;
    case KeyType::IntList:
    case KeyType::RealList:
      e << "a list of " << k.min_len << (k.max_len != k.min_len ? "-" + std::to_string(k.max_len) : "")
        << (k.type == KeyType::IntList ? " integers" : " numbers") << range();
      break;
    case KeyType::Section: e << "a section (a map of keys)"; break;
    case KeyType::SectionList: e << "a list of sections"; break;
    case KeyType::RealMap: e << "a map of names to numbers" << range(); break;
  }
  return e.str();
}

// Walks a parsed deck against the schema, filling defaults in place.
class Validator {
 public:
  Validator(std::string file, const std::map<std::string, std::string>& origins)
      : file_(std::move(file)), origins_(origins) {}

  void check_section(YAML::Node node, const std::string& schema_path, const std::string& shown_path) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string name = it->first.as<std::string>();
      const std::string spath = schema_path.empty() ? name : schema_path + "." + name;
      const std::string shown = shown_path.empty() ? name : shown_path + "." + name;
      const KeySpec* spec = find_key(spath);
      if (!spec) unknown_key(it->first, schema_path, shown, name);
      check_value(it->second, *spec, shown);
    }
    for (const KeySpec* child : children_of(schema_path)) {
      const std::string name = leaf_of(child->path);
      const std::string shown = shown_path.empty() ? name : shown_path + "." + name;
      if (node[name]) continue;
      if (child->required) {
        const bool top = schema_path.empty();
        fail(where(node, shown), shown,
             top ? "missing required section" : "missing required key (expected " + describe_expected(*child) + ")");
      }
      if (!child->default_yaml.empty()) {
        node[name] = YAML::Load(child->default_yaml);
      } else if (child->type == KeyType::Section && !child->only_if_given && !has_required_child(child->path)) {
        YAML::Node sub(YAML::NodeType::Map);
        check_section(sub, child->path, shown);
        if (sub.size() > 0) node[name] = sub;
      }
    }
  }

 private:
  static bool has_required_child(const std::string& path) {
    for (const KeySpec* c : children_of(path))
      if (c->required) return true;
    return false;
  }

  std::string where(const YAML::Node& node, const std::string& shown) const {
    for (const auto& [path, origin] : origins_)
      if (path == shown || path.rfind(shown + ".", 0) == 0 || shown.rfind(path + "[", 0) == 0 ||
          shown.rfind(path + ".", 0) == 0)
        return "command line override '" + origin + "'";
    const auto mark = node.Mark();
    return mark.line >= 0 ? file_ + ":" + std::to_string(mark.line + 1) : file_;
  }

  [[noreturn]] void fail(const std::string& where, const std::string& key, const std::string& msg) const {
    throw InputError(where, key, msg);
  }

  [[noreturn]] void unknown_key(const YAML::Node& key_node, const std::string& schema_parent,
                                const std::string& shown, const std::string& name) const {
    std::vector<std::string> known;
    for (const KeySpec* c : children_of(schema_parent)) known.push_back(leaf_of(c->path));
    std::string msg = "unknown key";
    const std::string near = closest_match(name, known);
    if (!near.empty()) msg += "; did you mean '" + near + "'?";
    msg += " (known keys" + (schema_parent.empty() ? std::string() : " in '" + schema_parent + "'") +
           ": " + join(known) + ")";
    fail(where(key_node, shown), shown, msg);
  }

  void expect(bool ok, const YAML::Node& node, const KeySpec& spec, const std::string& shown,
              const std::string& got) const {
    if (!ok) fail(where(node, shown), shown, "expected " + describe_expected(spec) + ", got " + got);
  }

  static std::string show(const YAML::Node& node) {
    if (node.IsScalar()) return "'" + node.Scalar() + "'";
    if (node.IsSequence()) return "a list";
    if (node.IsMap()) return "a section";
    return "nothing";
  }

  bool in_range(const KeySpec& s, double v) const {
    const bool lo = s.min_exclusive ? v > s.min : v >= s.min;
    return lo && v <= s.max && std::isfinite(v);
  }

  bool parse_real(const YAML::Node& n, double& v) const {
    if (!n.IsScalar()) return false;
    try {
      v = n.as<double>();
      return true;
    } catch (const YAML::Exception&) {
      return false;
    }
  }

  bool parse_int(const YAML::Node& n, double& v) const {
    if (!parse_real(n, v)) return false;
    return std::floor(v) == v && n.Scalar().find_first_of(".eE") == std::string::npos;
  }

  void check_scalar_number(const YAML::Node& n, const KeySpec& spec, const std::string& shown, bool integer) {
    double v = 0;
    const bool parsed = integer ? parse_int(n, v) : parse_real(n, v);
    if (parsed && !in_range(spec, v) && outside_hidden_bound(spec, v))
      fail(where(n, shown), shown,
           "expected " + describe_expected(spec) + ", finite and of magnitude at most 1e300, got " + show(n));
    expect(parsed && in_range(spec, v), n, spec, shown, show(n));
  }

  // Keys without a stated range still refuse |v| > 1e300 and non-finite
  // values; the message must say so rather than "expected a number".
  static bool outside_hidden_bound(const KeySpec& s, double v) {
    return !std::isfinite(v) ? (s.min <= -1e299 || s.max >= 1e299)
                             : (s.min <= -1e299 && v < s.min) || (s.max >= 1e299 && v > s.max);
  }

  void check_value(YAML::Node n, const KeySpec& spec, const std::string& shown) {
    switch (spec.type) {
      case KeyType::Bool: {
        bool ok = n.IsScalar();
        if (ok) {
          try { (void)n.as<bool>(); } catch (const YAML::Exception&) { ok = false; }
        }
        expect(ok, n, spec, shown, show(n));
        break;
      }
      case KeyType::Int: check_scalar_number(n, spec, shown, true); break;
      case KeyType::Real: check_scalar_number(n, spec, shown, false); break;
      case KeyType::String: expect(n.IsScalar(), n, spec, shown, show(n)); break;
      case KeyType::Choice: {
        const bool ok = n.IsScalar() &&
                        std::find(spec.choices.begin(), spec.choices.end(), n.Scalar()) != spec.choices.end();
        if (!ok) {
          std::string msg = "expected " + describe_expected(spec) + ", got " + show(n);
          if (n.IsScalar()) {
            const std::string near = closest_match(n.Scalar(), spec.choices);
            if (!near.empty()) msg += "; did you mean '" + near + "'?";
          }
          fail(where(n, shown), shown, msg);
        }
        break;
      }
      case KeyType::IntList:
      case KeyType::RealList: {
        // A scalar stands for the list of one entry (mesh.cells: 100 in 1D).
        if (n.IsScalar() && spec.min_len <= 1) {
          YAML::Node one(YAML::NodeType::Sequence);
          one.push_back(YAML::Clone(n));
          n = one;
        }
        const bool shape = n.IsSequence() && static_cast<int>(n.size()) >= spec.min_len &&
                           static_cast<int>(n.size()) <= spec.max_len;
        expect(shape, n, spec, shown, n.IsSequence() ? "a list of " + std::to_string(n.size()) : show(n));
        for (size_t i = 0; i < n.size(); ++i) {
          check_scalar_number(n[i], spec, shown + "[" + std::to_string(i) + "]", spec.type == KeyType::IntList);
        }
        break;
      }
      case KeyType::Section:
        expect(n.IsMap(), n, spec, shown, show(n));
        check_section(n, spec.path, shown);
        break;
      case KeyType::RealMap:
        expect(n.IsMap(), n, spec, shown, show(n));
        for (auto it = n.begin(); it != n.end(); ++it)
          check_scalar_number(it->second, spec, shown + "." + it->first.as<std::string>(), false);
        break;
      case KeyType::SectionList:
        expect(n.IsSequence(), n, spec, shown, show(n));
        for (size_t i = 0; i < n.size(); ++i) {
          const std::string elem = shown + "[" + std::to_string(i) + "]";
          if (!n[i].IsMap()) fail(where(n[i], elem), elem, "expected a section (a map of keys), got " + show(n[i]));
          check_section(n[i], spec.path + "[]", elem);
        }
        break;
    }
  }

  std::string file_;
  const std::map<std::string, std::string>& origins_;
};

}  // namespace

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    const size_t d = edit_distance(word, c);
    if (d < best_d) { best_d = d; best = c; }
  }
  const size_t allowed = std::max<size_t>(2, word.size() / 3);
  return best_d <= allowed ? best : std::string();
}

Deck Deck::load(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, "", "is a directory; expected a YAML deck file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the deck file");
  // Read one byte past the cap, so a larger file (or /dev/zero) is refused
  // without reading it all.
  std::string text(kMaxDeckBytes + 1, '\0');
  in.read(&text[0], static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  if (text.size() > kMaxDeckBytes)
    throw InputError(path, "", "the deck is larger than " + std::to_string(kMaxDeckBytes >> 20) +
                                   " MiB; expected a YAML deck file");
  return from_string(text, path, overrides);
}

namespace {

// "deck.yaml:12"; an override's text has no lines worth naming.
std::string line_of(const std::string& file, const YAML::Mark& mark) {
  const bool override_text = file.rfind("command line override", 0) == 0;
  return mark.line >= 0 && !override_text ? file + ":" + std::to_string(mark.line + 1) : file;
}

// YAML that yaml-cpp reads without complaint but that a deck must not hold:
// keys that are not plain scalars, and a key given twice in one map (yaml-cpp
// keeps both; the first would win here and the second go unchecked, while
// other YAML readers take the last).
void check_yaml_structure(const YAML::Node& node, const std::string& file, const std::string& shown) {
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i)
      check_yaml_structure(node[i], file, shown + "[" + std::to_string(i) + "]");
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, YAML::Mark> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar())
      throw InputError(line_of(file, it->first.Mark()), shown,
                       "expected a plain key (a name), got a " +
                           std::string(it->first.IsMap() ? "map" : it->first.IsSequence() ? "list" : "null") +
                           " as a key");
    const std::string key = it->first.Scalar();
    const std::string path = shown.empty() ? key : shown + "." + key;
    const auto [first, inserted] = seen.emplace(key, it->first.Mark());
    if (!inserted)
      throw InputError(line_of(file, it->first.Mark()), path,
                       "duplicate key (first given at line " + std::to_string(first->second.line + 1) +
                           "); give each key once");
    check_yaml_structure(it->second, file, path);
  }
}

// yaml-cpp notices an unclosed '[' or '{' only at the next line it cannot
// read; the line the user must fix is the one where it was opened (0-based),
// or -1 when no bracket before `pos` is left open.
int unclosed_bracket_line(const std::string& text, size_t pos) {
  std::vector<int> open;
  int line = 0;
  char quote = 0;
  for (size_t i = 0; i < std::min(pos, text.size()); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      continue;
    }
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '#') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      open.push_back(line);
    } else if ((c == ']' || c == '}') && !open.empty()) {
      open.pop_back();
    }
  }
  return open.empty() ? -1 : open.back();
}

YAML::Node parse_one_document(const std::string& text, const std::string& where_prefix) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    const int opened = e.mark.pos >= 0 ? unclosed_bracket_line(text, static_cast<size_t>(e.mark.pos)) : -1;
    if (opened >= 0 && opened < e.mark.line) {
      YAML::Mark at = e.mark;
      at.line = opened;
      throw InputError(line_of(where_prefix, at), "",
                       "not valid YAML: a bracket opened on this line is not closed (" + e.msg + " at line " +
                           std::to_string(e.mark.line + 1) + ")");
    }
    throw InputError(line_of(where_prefix, e.mark), "", "not valid YAML: " + e.msg);
  }
  if (docs.size() > 1)
    throw InputError(line_of(where_prefix, docs[1].Mark()), "",
                     "a second YAML document (after '---'); expected one deck per file");
  return docs.empty() ? YAML::Node() : docs[0];
}

}  // namespace

Deck Deck::from_string(const std::string& yaml_text, const std::string& name,
                       const std::vector<std::string>& overrides) {
  Deck deck;
  deck.file_ = name;
  deck.overrides_ = overrides;
  deck.root_ = parse_one_document(yaml_text, name);
  check_yaml_structure(deck.root_, name, "");
  if (deck.root_.IsNull()) deck.root_ = YAML::Node(YAML::NodeType::Map);
  if (!deck.root_.IsMap()) throw InputError(name, "", "expected a YAML map of sections at the top level");

  for (const auto& ov : overrides) deck.apply_override(ov);
  Validator(name, deck.override_origin_).check_section(deck.root_, "", "");
  return deck;
}

namespace {

// One step of an override path: a key, and an index where it names a list entry.
struct PathStep {
  std::string key;
  long index = -1;
};

// "granular.bins[1].diameter" -> {granular}, {bins, 1}, {diameter}; empty on
// a malformed path.
std::vector<PathStep> parse_override_path(const std::string& path) {
  std::vector<PathStep> steps;
  for (const auto& part : split_path(path)) {
    PathStep step;
    const auto open = part.find('[');
    step.key = part.substr(0, open);
    if (step.key.empty() || step.key.find(']') != std::string::npos) return {};
    if (open != std::string::npos) {
      const std::string digits = part.substr(open + 1, part.size() - open - 2);
      if (part.back() != ']' || digits.empty() || digits.size() > 6 ||
          digits.find_first_not_of("0123456789") != std::string::npos)
        return {};
      step.index = std::stol(digits);
    }
    steps.push_back(step);
  }
  if (!path.empty() && path.back() == '.') return {};
  return steps;
}

std::string schema_path_of(const std::vector<PathStep>& steps) {
  std::string out;
  for (const auto& s : steps) out += (out.empty() ? "" : ".") + s.key + (s.index >= 0 ? "[]" : "");
  return out;
}

}  // namespace

void Deck::apply_override(const std::string& ov) {
  const std::string origin = "command line override '" + ov + "'";
  const auto eq = ov.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(origin, "", "expected section.key=value");
  const std::string path = ov.substr(0, eq);
  const auto steps = parse_override_path(path);
  if (steps.empty())
    throw InputError(origin, path, "expected a key path such as mesh.cells or granular.bins[0].diameter");
  const std::string schema_path = schema_path_of(steps);
  const KeySpec* spec = find_key(schema_path);
  if (!spec && steps.back().index >= 0) {
    // A whole entry of a list (mesh.cells[1], granular.bins[0]={...}) is
    // checked with its list.
    const KeySpec* list = find_key(schema_path.substr(0, schema_path.size() - 2));
    const bool is_list = list && (list->type == KeyType::IntList || list->type == KeyType::RealList ||
                                  list->type == KeyType::SectionList);
    if (is_list) spec = list;
  }
  if (!spec) {
    std::vector<std::string> all_keys;
    for (const auto& k : deck_schema()) all_keys.push_back(k.path);
    const std::string near = closest_match(schema_path, all_keys);
    throw InputError(origin, path, "unknown key" + (near.empty() ? std::string() : "; did you mean '" + near + "'?"));
  }
  YAML::Node value;
  try {
    value = YAML::Load(ov.substr(eq + 1));
  } catch (const YAML::ParserException& e) {
    throw InputError(origin, path, "value is not valid YAML: " + e.msg);
  }
  check_yaml_structure(value, origin, path);
  // Walk (creating maps where the deck has none) to the parent of the key.
  YAML::Node cur = root_;
  std::string shown;
  for (size_t i = 0; i < steps.size(); ++i) {
    const PathStep& step = steps[i];
    shown += (shown.empty() ? "" : ".") + step.key;
    const bool last = i + 1 == steps.size();
    if (step.index < 0 && last) {
      cur[step.key] = value;
      break;
    }
    if (step.index < 0) {
      if (!cur[step.key] || !cur[step.key].IsMap()) cur[step.key] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[step.key];
      cur.reset(next);
      continue;
    }
    const YAML::Node list = cur[step.key];
    const long n = list && list.IsSequence() ? static_cast<long>(list.size()) : 0;
    if (step.index >= n)
      throw InputError(origin, path,
                       "'" + shown + "' has " + std::to_string(n) + " entries in the deck; expected an index below " +
                           std::to_string(n) + " (set the whole list with " + shown + "=[...])");
    shown += "[" + std::to_string(step.index) + "]";
    if (last) {
      YAML::Node entry = list[step.index];
      entry = value;
      break;
    }
    YAML::Node next = list[step.index];
    if (!next.IsMap()) next = YAML::Node(YAML::NodeType::Map);
    cur.reset(next);
  }
  override_origin_[path] = ov;
}

void Deck::set(const std::string& path, const YAML::Node& value) {
  const auto parts = split_path(path);
  YAML::Node cur = root_;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!cur[parts[i]] || !cur[parts[i]].IsMap()) cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = cur[parts[i]];
    cur.reset(next);
  }
  cur[parts.back()] = value;
}

std::string Deck::resolved_yaml() const {
  YAML::Emitter out;
  out << root_;
  return std::string(out.c_str()) + "\n";
}

YAML::Node Deck::node(const std::string& path) const {
  // Const lookups so that a missing key is not created in the tree.
  YAML::Node at(root_);
  for (const auto& part : split_path(path)) {
    // "bins[1]": the key, then the list entry.
    const auto open = part.find('[');
    const YAML::Node& parent = at;
    YAML::Node next = parent[part.substr(0, open)];
    // A default-constructed Node is a defined null; missing must test false.
    if (!next) return YAML::Node(YAML::NodeType::Undefined);
    if (open != std::string::npos) {
      const std::string digits = part.substr(open + 1, part.size() - open - 2);
      const bool valid = part.back() == ']' && !digits.empty() && digits.size() < 7 &&
                         digits.find_first_not_of("0123456789") == std::string::npos;
      if (!valid || !next.IsSequence() || std::stoul(digits) >= next.size())
        return YAML::Node(YAML::NodeType::Undefined);
      const YAML::Node& list = next;
      next.reset(list[std::stoul(digits)]);
    }
    at.reset(next);
  }
  return at;
}

bool Deck::has(const std::string& path) const { return static_cast<bool>(node(path)); }

namespace {
template <class T>
T read_as(const Deck& deck, const std::string& path) {
  const YAML::Node n = deck.node(path);
  if (!n) deck.fail(path, "missing key");
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    deck.fail(path, "has the wrong type");
  }
}
}  // namespace

double Deck::real(const std::string& path) const { return read_as<double>(*this, path); }
long Deck::integer(const std::string& path) const { return read_as<long>(*this, path); }
bool Deck::boolean(const std::string& path) const { return read_as<bool>(*this, path); }
std::string Deck::string(const std::string& path) const { return read_as<std::string>(*this, path); }
std::vector<double> Deck::reals(const std::string& path) const { return read_as<std::vector<double>>(*this, path); }
std::vector<long> Deck::integers(const std::string& path) const { return read_as<std::vector<long>>(*this, path); }

std::string Deck::where(const std::string& path) const {
  for (const auto& [p, origin] : override_origin_)
    if (p == path || path.rfind(p + ".", 0) == 0) return "command line override '" + origin + "'";
  const YAML::Node n = node(path);
  if (n && n.Mark().line >= 0) return file_ + ":" + std::to_string(n.Mark().line + 1);
  return file_;
}

std::string Deck::where(const YAML::Node& n) const {
  if (n && n.Mark().line >= 0) return file_ + ":" + std::to_string(n.Mark().line + 1);
  return file_;
}

void Deck::fail(const std::string& path, const std::string& message) const {
  throw InputError(where(path), path, message);
}

}  // namespace grainshock
