// A key: one setting a scene may give, declared once in a table beside the
// code it configures (an effect, the box, an output). The table entry holds
// everything about it: name, unit, default as a person writes it, valid
// range or choices, help, and where in the scene its value goes. The parser,
// --help, --list-keys and docs/keys.md are all built from these tables
// (keys/catalog.h), so a key cannot drift between them.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace abrods {

struct Scene;
struct SpeciesDef;

// Bad input: one line naming the flag or file and the valid range (exit 2).
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
[[noreturn]] void scene_fail(const std::string& message);
// A value as messages echo it: cut to about 80 characters, so that a
// megabyte of junk gives one readable line.
std::string shown_value(const std::string& text);

// The shortest decimal text that reads back as exactly v (8.685, not
// 8.6850000000000005), for messages and defaults.
std::string number_text(double v);

// A value as read: what kind is filled depends on the key's type.
struct KeyValue {
  double number = 0.0;
  long long integer = 0;
  uint64_t unsigned_integer = 0;
  bool flag = false;
  std::string text;
};

class Key {
 public:
  enum class Type { kNumber, kInteger, kFlag, kText, kChoice };

  // name: the flag without dashes ("trap.theta"; a species key is just
  // "tau" and is also given as NAME.tau). def: the default as written, "" =
  // unset (the key's field keeps its own meaning of "not given").
  static Key number(std::string name, std::string unit, std::string def, std::string help);
  static Key integer(std::string name, std::string unit, std::string def, std::string help);
  static Key flag(std::string name, std::string def, std::string help);
  static Key text(std::string name, std::string def, std::string help);
  static Key choice(std::string name, std::vector<std::string> choices, std::string def,
                    std::string help);

  // Valid range: closed unless marked open; an open end excludes its value.
  Key& range(double lo, double hi) {
    lo_ = lo;
    hi_ = hi;
    return *this;
  }
  Key& above(double lo) {  // lo < x (< hi if given)
    lo_ = lo;
    lo_open_ = true;
    return *this;
  }
  Key& below(double hi) {  // x < hi
    hi_ = hi;
    hi_open_ = true;
    return *this;
  }
  Key& at_most(double hi) {
    hi_ = hi;
    return *this;
  }
  // Words accepted in place of a number: "inf" -> INFINITY, "auto" -> 0, ...
  Key& word(std::string w, double value) {
    words_.emplace_back(std::move(w), value);
    return *this;
  }
  Key& note(std::string range_note) {  // said after the range, e.g. "0 = off"
    note_ = std::move(range_note);
    return *this;
  }
  // Keys of one set say one thing in different ways (count, fill,
  // area-fraction): one given on the command line replaces the others the
  // scene file gave.
  Key& one_of(std::string set) {
    set_ = std::move(set);
    return *this;
  }

  // Where the value goes: a field of the scene or of a species, reached by
  // one or two member pointers (&Scene::trap, &TrapDef::theta_deg).
  template <class Root, class T>
  Key& to(T Root::*m) {
    return bind<Root, T>([m](Root& r) -> T& { return r.*m; });
  }
  template <class Root, class Mid, class T>
  Key& to(Mid Root::*a, T Mid::*b) {
    return bind<Root, T>([a, b](Root& r) -> T& { return (r.*a).*b; });
  }

  // Where the value goes: a field of a style's own config struct C
  // (style_config.h), kept in the scene's configs (Root = Scene) or in each
  // species' (Root = SpeciesDef): scene.h need not know the style.
  template <class Root, class C, class T>
  Key& to_config(T C::*m) {
    return bind<Root, T>([m](Root& r) -> T& { return r.configs.template get<C>().*m; });
  }

  // Where the value goes when storing it is more than an assignment (a
  // preset that resets other fields).
  Key& to_species(std::function<void(SpeciesDef&, const KeyValue&)> set,
                  std::function<std::string(const SpeciesDef&)> get) {
    set_species_ = std::move(set);
    get_species_ = [get = std::move(get)](const SpeciesDef& s, const auto&) { return get(s); };
    return *this;
  }
  // A field value that means "not given" (trap.theta's 0): read back as unset.
  Key& unset_at(double v) {
    unset_ = v;
    return *this;
  }

  const std::string& name() const { return name_; }
  const std::string& unit() const { return unit_; }
  const std::string& default_text() const { return default_; }
  const std::string& help() const { return help_; }
  const std::string& set() const { return set_; }
  Type type() const { return type_; }
  const char* type_name() const;
  const std::vector<std::string>& choices() const { return choices_; }
  bool species_scope() const { return bool(set_species_); }
  std::optional<double> lo() const { return lo_; }
  std::optional<double> hi() const { return hi_; }
  bool lo_open() const { return lo_open_; }
  bool hi_open() const { return hi_open_; }
  const std::vector<std::pair<std::string, double>>& words() const { return words_; }
  // "0 to 100 cm/s", "0 < theta < 180 degrees", "peak | phase", with words and note.
  std::string range_text() const;

  // Reads text given as --flag (the name the user wrote, for the message),
  // checks it against the type and range, and stores it.
  KeyValue parse(const std::string& flag, const std::string& text) const;
  void apply(Scene& scene, const KeyValue& v) const;
  void apply(SpeciesDef& species, const KeyValue& v) const;
  // The value a scene holds, as text that reads back to it ("" = unset);
  // keys set through a custom setter (a preset) have no text.
  std::string text_of(const Scene& scene) const {
    return unless_unset(get_scene_ ? get_scene_(scene, words_) : "");
  }
  std::string text_of(const SpeciesDef& s) const {
    return unless_unset(get_species_ ? get_species_(s, words_) : "");
  }

 private:
  Key(std::string name, Type type, std::string unit, std::string def, std::string help)
      : name_(std::move(name)),
        unit_(std::move(unit)),
        default_(std::move(def)),
        help_(std::move(help)),
        type_(type) {}

  template <class Root, class T>
  Key& bind(std::function<T&(Root&)> field);
  template <class T>
  static void assign(T& out, const KeyValue& v);

  std::string name_, unit_, default_, help_, note_, set_;
  Type type_;
  std::optional<double> lo_, hi_, unset_;
  bool lo_open_ = false, hi_open_ = false;
  std::vector<std::pair<std::string, double>> words_;
  std::vector<std::string> choices_;
  std::function<void(Scene&, const KeyValue&)> set_scene_;
  std::function<void(SpeciesDef&, const KeyValue&)> set_species_;
  // Given the key's words at the time of reading (a row may add them after .to()).
  using Words = std::vector<std::pair<std::string, double>>;
  std::function<std::string(const Scene&, const Words&)> get_scene_;
  std::function<std::string(const SpeciesDef&, const Words&)> get_species_;

  template <class T>
  static std::string shown(const T& v, const Words& words);
  std::string unless_unset(const std::string& t) const {
    return unset_ && t == number_text(*unset_) ? "" : t;
  }
};

template <class T>
void Key::assign(T& out, const KeyValue& v) {
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::optional<double>>) {
    out = v.number;
  } else if constexpr (std::is_same_v<T, bool>) {
    out = v.flag;
  } else if constexpr (std::is_same_v<T, uint64_t>) {
    out = v.unsigned_integer;
  } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::optional<int>>) {
    out = int(v.integer);
  } else if constexpr (std::is_enum_v<T>) {
    out = static_cast<T>(v.integer);  // the choice's index, in the order of its table
  } else {
    static_assert(std::is_same_v<T, std::string>, "a key's field is a number, flag or text");
    out = v.text;
  }
}

template <class Root, class T>
Key& Key::bind(std::function<T&(Root&)> field) {
  // A table row whose type does not fit its field is a programming error:
  // every table is built by --list-keys, so the suite finds it.
  constexpr bool number = std::is_same_v<T, double> || std::is_same_v<T, std::optional<double>>;
  constexpr bool whole = std::is_same_v<T, int> || std::is_same_v<T, std::optional<int>> ||
                         std::is_same_v<T, uint64_t>;
  const bool fits = number                    ? type_ == Type::kNumber
                    : whole                   ? type_ == Type::kInteger
                    : std::is_same_v<T, bool> ? type_ == Type::kFlag
                    : std::is_enum_v<T>       ? type_ == Type::kChoice
                                              : (type_ == Type::kText || type_ == Type::kChoice);
  if (!fits) throw std::logic_error("key " + name_ + ": its type does not fit its field");
  auto set = [field](Root& r, const KeyValue& v) { assign(field(r), v); };
  // Reading back goes through the same accessor, which only reads here.
  auto get = [field, choices = choices_](const Root& r, const Words& words) {
    const T& value = field(const_cast<Root&>(r));
    if constexpr (std::is_enum_v<T>)
      return choices.at(size_t(value));
    else
      return shown(value, words);
  };
  if constexpr (std::is_same_v<Root, Scene>) {
    set_scene_ = set;
    get_scene_ = get;
  } else {
    set_species_ = set;
    get_species_ = get;
  }
  return *this;
}

template <class T>
std::string Key::shown(const T& v, const Words& words) {
  if constexpr (std::is_same_v<T, std::optional<double>> || std::is_same_v<T, std::optional<int>>) {
    return v ? shown(*v, words) : std::string();
  } else if constexpr (std::is_same_v<T, double>) {
    for (const auto& w : words)
      if (w.second == v || (std::isinf(w.second) && std::isinf(v))) return w.first;
    return number_text(v);
  } else if constexpr (std::is_same_v<T, bool>) {
    return v ? "true" : "false";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return v;
  } else {
    return std::to_string(v);
  }
}

// The keys of one thing (an effect, the box, an output), with the checks
// that involve more than one key, run after every key is read.
struct KeyGroup {
  KeyGroup(std::string title_, std::string source_)
      : title(std::move(title_)), source(std::move(source_)) {}
  std::string title;   // "Trap"
  std::string source;  // the file that declares it, for --help and docs
  std::vector<Key> keys;
  std::function<void(const Scene&)> check;
  // Species groups: the check of one species; prefix is "" or "NAME.".
  std::function<void(const SpeciesDef&, const std::string& prefix)> check_species;
  // What follows from the keys once all are read (run before the checks).
  std::function<void(Scene&)> finish;
};

}  // namespace abrods
