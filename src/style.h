// Styles register themselves, as LAMMPS styles do: each effect and each
// observer is one file that holds its config, its key tables, its checks,
// its factory and one ABRODS_STYLE line. The key catalogue (--help,
// --list-keys, docs/keys.md, the Python module's keywords), the scene parser
// and the step loop find every style here and know none by name; adding a
// style is one new file and its CMake line.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "keys/key.h"

namespace abrods {

struct Scene;
class Effect;
class Observer;

struct Style {
  enum class Kind { kEffect, kObserver };
  Kind kind;
  std::string name;
  // Where its keys stand in --help and docs/keys.md among all tables, and
  // the order styles of one kind are made in (effects then run in stage
  // order, this order within a stage): fixed numbers, not link order, so
  // that every build sums a rod's requests in the same order.
  double order;
  std::function<KeyGroup()> scene_keys;    // keys of the scene as a whole (may be empty)
  std::function<KeyGroup()> species_keys;  // keys every species has (may be empty)
  // The style's instance for a scene, or nullptr when the scene does not
  // call for it (then it is never made and costs nothing).
  std::function<std::unique_ptr<Effect>(const Scene&)> make_effect;
  std::function<std::unique_ptr<Observer>(const Scene&)> make_observer;
};

// Every registered style, by `order`.
const std::vector<Style>& styles();
// Adds a style; returns a value so that a file-scope constant can call it.
bool register_style(Style style);

}  // namespace abrods

// At file scope in a style's .cpp: ABRODS_STYLE(trap, Style{...});
#define ABRODS_STYLE(id, ...)                                                            \
  namespace {                                                                            \
  [[maybe_unused]] const bool abrods_style_##id = ::abrods::register_style(__VA_ARGS__); \
  }
