// Reading a scene: generic. Every key, its default, range and meaning is in a
// table beside the code it configures (keys/catalog.h); this file only reads
// INI text and the command line into (key, value) pairs, resolves each pair
// to its table, and applies them in a fixed order:
//   scene keys:   default, then the scene file, then the command line;
//   species keys: default, then the top level (file, command line), then the
//                 species' own NAME.key (file, command line).
#include "scene.h"

#include <gsl/gsl_version.h>

#include <algorithm>
#include <boost/program_options/parsers.hpp>
#include <boost/version.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "engine/engine.h"
#include "keys/catalog.h"
#include "observables/checkpoint.h"
#include "version.h"

namespace po = boost::program_options;

namespace abrods {
namespace {

struct Entry {
  std::string key, value;
  const std::string* source;  // "command line" or the scene file
  bool cli;
};

std::vector<std::string> split_names(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    out.push_back(b == std::string::npos ? std::string() : item.substr(b, e - b + 1));
  }
  // "A," names an empty species after A: getline drops it, check_species_name refuses it.
  if (!s.empty() && s.back() == ',') out.emplace_back();
  return out;
}

void read_ini(const std::string& ini, const std::string& source, std::vector<Entry>& out) {
  // A byte-order mark (editors on Windows write one) is not part of the first key.
  const std::string bom = "\xEF\xBB\xBF";
  std::istringstream in(ini.compare(0, bom.size(), bom) == 0 ? ini.substr(bom.size()) : ini);
  const size_t first = out.size();
  try {
    const po::options_description none;
    for (const auto& o : po::parse_config_file(in, none, true).options)
      out.push_back({o.string_key, o.value.empty() ? "" : o.value[0], &source, false});
  } catch (const po::error& e) {
    scene_fail(source + ": " + shown_value(e.what()));
  }
  // A key given twice in one file is a slip, not an override.
  std::map<std::string, const Entry*> seen;
  for (size_t i = first; i < out.size(); ++i) {
    const auto [it, fresh] = seen.emplace(out[i].key, &out[i]);
    if (!fresh)
      scene_fail(source + ": key '" + shown_value(out[i].key) +
                 "' is given twice (= " + shown_value(it->second->value) +
                 " and = " + shown_value(out[i].value) + "); give it once");
  }
}

// The values given to the keys of one level (the scene, a species' top
// level, one species' own), by key name, in the order given.
using Level = std::map<std::string, std::vector<const Entry*>>;

// Keys of one set say one thing (count, fill and area-fraction). Of the
// places that may give one, only the first that does counts: the species'
// own keys on the command line, the top level's on the command line, the
// species' own in the scene file, the top level's in the file.
void one_source_per_set(Level& top, Level& own, const std::vector<KeyGroup>& groups) {
  std::map<std::string, int> best;  // set -> best rank given
  auto rank = [](bool is_own, const Entry* e) { return (is_own ? 0 : 1) + (e->cli ? 0 : 2); };
  auto each = [&](auto f) {
    for (const auto& g : groups)
      for (const auto& k : g.keys)
        if (!k.set().empty())
          for (Level* level : {&top, &own}) {
            const auto it = level->find(k.name());
            if (it != level->end()) f(k.set(), level == &own, it->second);
          }
  };
  each([&](const std::string& set, bool is_own, std::vector<const Entry*>& given) {
    for (const Entry* e : given) {
      auto [it, fresh] = best.emplace(set, rank(is_own, e));
      if (!fresh) it->second = std::min(it->second, rank(is_own, e));
    }
  });
  each([&](const std::string& set, bool is_own, std::vector<const Entry*>& given) {
    given.erase(std::remove_if(given.begin(), given.end(),
                               [&](const Entry* e) { return rank(is_own, e) != best[set]; }),
                given.end());
  });
}

KeyValue parse_entry(const Key& k, const Entry& e) {
  try {
    return k.parse(e.key, e.value);
  } catch (const SceneError& err) {
    if (e.cli) throw;
    scene_fail(*e.source + ": " + err.what());
  }
}

// Applies the default, then every given value, of each key in table order.
template <class Target>
void apply_level(Target& target, const std::vector<KeyGroup>& groups, const Level* level,
                 bool defaults) {
  for (const auto& g : groups)
    for (const auto& k : g.keys) {
      if (defaults && !k.default_text().empty())
        k.apply(target, k.parse(k.name(), k.default_text()));
      if (!level) continue;
      const auto it = level->find(k.name());
      if (it == level->end()) continue;
      for (const Entry* e : it->second) k.apply(target, parse_entry(k, *e));
    }
}

void check_species_name(const std::string& n) {
  if (n.empty())
    scene_fail("--species: an empty species name (a stray comma?): give names such as A,B");
  if (n.find_first_of(".= []") != std::string::npos)
    scene_fail("--species: '" + shown_value(n) +
               "' is not a valid species name (letters, digits, - or _)");
  for (const auto& g : scene_key_groups())
    for (const auto& k : g.keys)
      if (k.name().compare(0, n.size() + 1, n + ".") == 0)
        scene_fail("--species: '" + n + "' is the name of a group of scene keys (--" + k.name() +
                   "); choose another name");
}

}  // namespace

std::string scene_ini(const Scene& sc) {
  // Top-level keys first, then one section per key group prefix, then one
  // per species: the layout of models/*.ini.
  std::ostringstream top;
  std::map<std::string, std::ostringstream> sections;
  std::vector<std::string> order;
  for (const auto& g : scene_key_groups())
    for (const auto& k : g.keys) {
      const std::string v = k.text_of(sc);
      if (v.empty()) continue;
      const auto dot = k.name().find('.');
      if (dot == std::string::npos) {
        top << k.name() << " = " << v << "\n";
        continue;
      }
      const std::string sec = k.name().substr(0, dot);
      if (!sections.count(sec)) order.push_back(sec);
      sections[sec] << k.name().substr(dot + 1) << " = " << v << "\n";
    }
  std::ostringstream out;
  out << "# The resolved scene (abrods --print-scene): every key's value, defaults included.\n"
      << top.str();
  for (const auto& sec : order) out << "\n[" << sec << "]\n" << sections[sec].str();
  for (const auto& s : sc.species) {
    out << "\n[" << s.name << "]\n";
    for (const auto& g : species_key_groups())
      for (const auto& k : g.keys) {
        const std::string v = k.text_of(s);
        if (!v.empty()) out << k.name() << " = " << v << "\n";
      }
  }
  return out.str();
}

SpeciesDef species_defaults(const std::string& name) {
  SpeciesDef s;
  apply_level(s, species_key_groups(), nullptr, true);
  s.name = name;
  return s;
}

std::string read_scene_file(const std::string& path) {
  // A scene is a few hundred bytes; far larger is not a scene (and a
  // million repeated lines would be read into memory before any check).
  constexpr std::uintmax_t kLargest = 1 << 20;
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    scene_fail("--config " + path + ": cannot open the scene file (no such file)");
  if (std::filesystem::is_directory(status))
    scene_fail("--config " + path + ": is a directory, not a scene file");
  if (std::filesystem::is_regular_file(status) && std::filesystem::file_size(path, ec) > kLargest)
    scene_fail("--config " + path + ": over 1 MiB, which no scene file is");
  std::ifstream f(path);
  if (!f) scene_fail("--config " + path + ": cannot open the scene file");
  std::string text(kLargest + 1, '\0');
  f.read(text.data(), std::streamsize(text.size()));
  text.resize(size_t(f.gcount()));
  if (text.size() > kLargest)
    scene_fail("--config " + path + ": over 1 MiB, which no scene file is");
  return text;
}

Scene build_scene(const std::string& ini, const std::string& source,
                  const std::vector<KeySetting>& settings, const std::string& settings_source) {
  const std::string file = source.empty() ? "<built-in default>" : source;
  std::vector<Entry> entries;
  read_ini(ini, file, entries);
  for (const auto& s : settings) entries.push_back({s.key, s.value, &settings_source, true});

  // Which species there are decides which NAME.key pairs are keys.
  std::string names_text = find_scene_key("species")->default_text();
  for (const auto& e : entries)
    if (e.key == "species") names_text = e.value;
  const std::vector<std::string> names = split_names(names_text);
  if (names.empty()) scene_fail("--species names no species: give e.g. --species A");
  std::set<std::string> seen;
  for (const auto& n : names) {
    check_species_name(n);
    if (!seen.insert(n).second)
      scene_fail("--species names " + n + " twice: every species needs a name of its own");
  }

  Level scene_level, species_top;
  std::map<std::string, Level> species_own;
  for (const auto& e : entries) {
    const auto dot = e.key.find('.');
    if (find_scene_key(e.key)) {
      scene_level[e.key].push_back(&e);
    } else if (find_species_key(e.key)) {
      species_top[e.key].push_back(&e);
    } else if (dot != std::string::npos && seen.count(e.key.substr(0, dot)) &&
               find_species_key(e.key.substr(dot + 1))) {
      species_own[e.key.substr(0, dot)][e.key.substr(dot + 1)].push_back(&e);
    } else if (e.cli) {
      scene_fail(*e.source + ": unrecognised key --" + shown_value(e.key) +
                 " (abrods --help lists the keys)");
    } else {
      scene_fail(*e.source + ": unrecognised key '" + shown_value(e.key) +
                 "' (abrods --help lists the keys)");
    }
  }

  Scene sc;
  sc.source = file;
  sc.ini_text = ini;
  sc.settings = settings;
  apply_level(sc, scene_key_groups(), &scene_level, true);

  const auto& sg = species_key_groups();
  for (const auto& n : names) {
    SpeciesDef s = species_defaults(n);
    Level top = species_top, own = species_own[n];
    one_source_per_set(top, own, sg);
    apply_level(s, sg, &top, false);
    apply_level(s, sg, &own, false);
    for (const auto& g : sg)
      if (g.check_species) g.check_species(s, n + ".");
    sc.species.push_back(std::move(s));
  }

  for (const auto& g : scene_key_groups())
    if (g.finish) g.finish(sc);
  for (const auto& g : scene_key_groups())
    if (g.check) g.check(sc);
  return sc;
}

namespace {

void print_version() {
  std::cout << "abrods " << kAbrodsVersion << "\n"
            << "  " << Engine::version() << ", GSL " << gsl_version << ", Boost "
            << BOOST_VERSION / 100000 << "." << BOOST_VERSION / 100 % 1000 << "."
            << BOOST_VERSION % 100 << "\n";
}

void print_help() {
  std::cout
      << "abrods: self-propelled polar rods and V-shaped traps (units: cm, s, degrees)\n"
         "usage: abrods [--config scene.ini] [--key value ...]\n\n"
         "General\n"
         "  -h, --help                      print this help and exit\n"
         "  --version                       print the version and the linked libraries'\n"
         "  -c, --config FILE               scene INI file (default: the built-in\n"
         "                                  models/periodic-19.3l.ini)\n"
         "  -q, --quiet                     no progress display\n"
         "  --export-lammps DIR             write a LAMMPS deck and data file for this scene\n"
         "                                  into DIR and exit (docs/visualization.md)\n"
         "  --resume FILE                   continue the run saved in a checkpoint\n"
         "                                  (output.checkpoint); --duration, --threads and\n"
         "                                  --output.* may be given again\n"
         "  --print-scene                   print the resolved scene as an INI file (every\n"
         "                                  key, defaults included) and exit\n"
         "  --list-keys [--format F]        every key with unit, default, range and help:\n"
         "                                  F = text (this list), json, markdown\n\n";
  // The built-in scene's own settings, read from it so that they cannot drift.
  const std::string source = "models/periodic-19.3l.ini";
  std::vector<Entry> scene;
  read_ini(kDefaultSceneIni, source, scene);
  std::string line =
      "The defaults below are the keys' own; without --config the built-in scene\n"
      "sets over them:";
  size_t width = 14;
  for (const auto& e : scene) {
    const std::string item = " " + e.key + " = " + e.value + (&e == &scene.back() ? "." : ",");
    if (width + item.size() > 78) {
      line += "\n";
      width = 0;
    }
    line += item;
    width += item.size();
  }
  std::cout << line << "\n\n";
  print_key_help(std::cout);
}

}  // namespace

Scene resume_scene(const std::string& checkpoint, const std::vector<KeySetting>& settings) {
  // Only what leaves the trajectory as it is may be given again: how long,
  // how many threads, which outputs.
  for (const auto& s : settings)
    if (s.key != "duration" && s.key != "threads" && s.key.compare(0, 7, "output.") != 0)
      scene_fail("--resume " + checkpoint + ": --" + s.key +
                 " would change the run; only --duration, --threads and --output.* may be given");
  CheckpointScene c = read_checkpoint_scene(checkpoint);
  // The checkpoint path recorded in the file is where the run that made it
  // wrote: a resumed run (perhaps of a copy) writes checkpoints only where its
  // own command line says, at the recorded interval unless it gives another.
  const auto given = [&](const char* key) {
    return std::any_of(settings.begin(), settings.end(),
                       [key](const KeySetting& s) { return s.key == key; });
  };
  if (given("output.checkpoint-every") && !given("output.checkpoint"))
    scene_fail("--resume " + checkpoint +
               ": --output.checkpoint-every needs --output.checkpoint FILE (a resumed run writes "
               "checkpoints only where its own command line says)");
  for (const LateKey& k : kLateKeys) {
    if (records_key(c.settings, k.key)) continue;
    // Made before the key: continue the run as it began.
    std::cerr << "abrods: --resume " << checkpoint << ": the checkpoint predates --" << k.key
              << "; resumed with it " << k.before << ", as the run began\n";
    c.settings.push_back({k.key, k.before});
  }
  const Scene before = build_scene(c.ini, c.source, c.settings);
  c.settings.insert(c.settings.end(), settings.begin(), settings.end());
  Scene sc = build_scene(c.ini, c.source, c.settings);
  // The time series' columns, and what they count, are the checkpoint's: it
  // holds their rows and the observables' memory, so the outputs that add
  // columns or set what they mean cannot change.
  for (const char* key : {"output.overlaps", "output.trap-flux", "output.plug-exchange",
                          "output.plug-exchange-margin"}) {
    const Key* k = find_scene_key(key);
    const std::string now = k->text_of(sc), made = k->text_of(before);
    if (now == made) continue;
    std::ostringstream msg;
    msg << "--resume " << checkpoint << ": --" << key << " " << now << ": the run was made with "
        << made << ", and a resumed run keeps its time series' columns and what they count";
    scene_fail(msg.str());
  }
  if (!given("output.checkpoint")) {
    sc.output.checkpoint.clear();
    sc.output.checkpoint_every = 0.0;
  }
  sc.resume = checkpoint;
  return sc;
}

std::optional<Scene> parse_scene(int argc, const char* const argv[]) {
  std::vector<KeySetting> settings;
  std::optional<std::string> config, lammps, resume, format;
  bool quiet = false, list = false, print = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      print_help();
      return std::nullopt;
    }
    if (a == "--version") {
      print_version();
      return std::nullopt;
    }
    if (a == "-q" || a == "--quiet") {
      quiet = true;
      continue;
    }
    if (a == "--list-keys") {
      list = true;
      continue;
    }
    if (a == "--print-scene") {
      print = true;
      continue;
    }
    if (a == "-c") a = "--config";
    if (a.compare(0, 2, "--") != 0 || a.size() == 2)
      scene_fail("command line: unexpected argument '" + shown_value(a) +
                 "' (keys are given as --key value)");
    std::string key = a.substr(2), value;
    const auto eq = key.find('=');
    if (eq != std::string::npos) {
      value = key.substr(eq + 1);
      key = key.substr(0, eq);
    } else if (i + 1 < argc) {
      value = argv[++i];
    } else {
      scene_fail("command line: --" + key + " needs a value");
    }
    auto once = [&](std::optional<std::string>& slot) {
      if (slot)
        scene_fail("command line: --" + key + " is given twice (" + shown_value(*slot) + " and " +
                   shown_value(value) + "); give it once");
      slot = value;
    };
    if (key == "config") {
      once(config);
    } else if (key == "resume") {
      once(resume);
    } else if (key == "export-lammps") {
      once(lammps);
    } else if (key == "format") {
      once(format);
    } else {
      for (const auto& s : settings)
        if (s.key == key)
          scene_fail("command line: --" + shown_value(key) + " is given twice (" +
                     shown_value(s.value) + " and " + shown_value(value) + "); give it once");
      settings.push_back({key, value});
    }
  }
  if (format && !list)
    scene_fail("--format " + shown_value(*format) + ": goes with --list-keys only");
  if (list) {
    const std::string f = format.value_or("text");
    if (f == "json")
      print_keys_json(std::cout);
    else if (f == "markdown")
      print_keys_markdown(std::cout);
    else if (f == "text")
      print_key_help(std::cout);
    else
      scene_fail("--format = '" + shown_value(f) + "' is not a choice: use text | json | markdown");
    return std::nullopt;
  }
  Scene sc;
  if (resume) {
    // The scene is the checkpoint's; only what leaves the trajectory as it
    // is may be given again: how long, how many threads, which outputs.
    if (config)
      scene_fail("--resume " + *resume + ": the scene is the checkpoint's; drop --config");
    sc = resume_scene(*resume, settings);
  } else {
    sc = config ? build_scene(read_scene_file(*config), *config, settings)
                : build_scene(kDefaultSceneIni, "", settings);
  }
  sc.output.quiet = quiet;
  if (lammps) sc.export_lammps = *lammps;
  if (print) {
    std::cout << scene_ini(sc);
    return std::nullopt;
  }
  return sc;
}

}  // namespace abrods
