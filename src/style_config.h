// A style's own values, kept in the scene (or in each species) without
// scene.h knowing their type: the style's file declares its config struct
// and binds its keys to its fields (Key::to_config), and reads them back
// with configs.get<Config>(). Copied with the scene, as plain values.
#pragma once

#include <any>
#include <map>
#include <typeindex>

namespace abrods {

class StyleConfigs {
 public:
  // The style's config, made with its defaults on first use.
  template <class C>
  C& get() {
    std::any& a = map_[std::type_index(typeid(C))];
    if (!a.has_value()) a = C{};
    return std::any_cast<C&>(a);
  }
  // A config never given reads as its defaults.
  template <class C>
  const C& get() const {
    static const C kDefaults{};
    const auto it = map_.find(std::type_index(typeid(C)));
    return it == map_.end() ? kDefaults : std::any_cast<const C&>(it->second);
  }

 private:
  std::map<std::type_index, std::any> map_;
};

}  // namespace abrods
