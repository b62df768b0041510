#include "keys/catalog.h"

#include <algorithm>
#include <functional>
#include <iomanip>
#include <sstream>

#include "style.h"

namespace abrods {

namespace {

// The tables of what is not a style (the run, the engine, the box, the
// placement, the time series' columns), each at its place in --help among
// the styles' (style.h), which add their own.
struct CoreTable {
  double order;
  KeyGroup (*keys)();
};

std::vector<KeyGroup> gathered(std::vector<CoreTable> core,
                               const std::function<KeyGroup()> Style::*table) {
  std::vector<std::pair<double, std::function<KeyGroup()>>> all;
  for (const CoreTable& c : core) all.emplace_back(c.order, c.keys);
  for (const Style& s : styles())
    if (s.*table) all.emplace_back(s.order, s.*table);
  std::stable_sort(all.begin(), all.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<KeyGroup> out;
  for (const auto& [order, keys] : all) out.push_back(keys());
  return out;
}

}  // namespace

const std::vector<KeyGroup>& scene_key_groups() {
  static const std::vector<KeyGroup> groups = gathered({{1, run_keys},
                                                        {2, dynamics_keys},
                                                        {3, engine_keys},
                                                        {4, contact_keys},
                                                        {5, box_keys},
                                                        {7, placement_keys},
                                                        {8, timeseries_keys},
                                                        {12, checkpoint_keys},
                                                        {13, overlap_keys},
                                                        {14, trap_flux_keys},
                                                        {15, plug_exchange_keys}},
                                                       &Style::scene_keys);
  return groups;
}

const std::vector<KeyGroup>& species_key_groups() {
  static const std::vector<KeyGroup> groups =
      gathered({{101, amount_keys}, {108, rod_shape_keys}}, &Style::species_keys);
  return groups;
}

namespace {

const Key* find_in(const std::vector<KeyGroup>& groups, const std::string& name) {
  for (const auto& g : groups)
    for (const auto& k : g.keys)
      if (k.name() == name) return &k;
  return nullptr;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// Words of `text` in lines of at most `width` characters, each but the first
// indented by `indent`.
std::string wrapped(const std::string& text, size_t indent, size_t width) {
  std::istringstream words(text);
  std::string word, out, line;
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n" + std::string(indent, ' ');
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return out + line;
}

std::string shown_default(const Key& k) {
  return k.default_text().empty() ? "none" : k.default_text();
}

}  // namespace

const Key* find_scene_key(const std::string& name) { return find_in(scene_key_groups(), name); }
const Key* find_species_key(const std::string& name) { return find_in(species_key_groups(), name); }

void print_key_help(std::ostream& out) {
  auto print = [&](const std::vector<KeyGroup>& groups) {
    for (const auto& g : groups) {
      out << "\n" << g.title << " (" << g.source << ")\n";
      for (const auto& k : g.keys) {
        std::string head = "  --" + k.name();
        if (!k.unit().empty() && k.unit() != "1") head += " (" + k.unit() + ")";
        out << std::left << std::setw(34) << head;
        if (head.size() >= 34) out << "\n" << std::string(34, ' ');
        std::string tail = "default " + shown_default(k);
        const std::string range = k.range_text();
        if (!range.empty()) tail += "; " + range;
        out << wrapped(k.help(), 34, 60) << "\n"
            << std::string(36, ' ') << wrapped(tail, 36, 58) << "\n";
      }
    }
  };
  out << "Scene keys (INI: key = value; [sec] key = value for --sec.key)\n";
  print(scene_key_groups());
  out << "\nSpecies keys: at the top level defaults for every species; --NAME.key\n"
         "(INI section [NAME]) sets species NAME\n";
  print(species_key_groups());
}

void print_keys_json(std::ostream& out) {
  out << "[\n";
  bool first = true;
  auto print = [&](const std::vector<KeyGroup>& groups, const char* scope) {
    for (const auto& g : groups)
      for (const auto& k : g.keys) {
        out << (first ? "" : ",\n") << "  {\"name\": " << json_string(k.name()) << ", \"scope\": \""
            << scope << "\", \"group\": " << json_string(g.title)
            << ", \"source\": " << json_string(g.source) << ", \"type\": \"" << k.type_name()
            << "\", \"unit\": " << json_string(k.unit()) << ", \"default\": "
            << (k.default_text().empty() ? "null" : json_string(k.default_text()));
        if (k.lo())
          out << ", \"min\": " << number_text(*k.lo())
              << ", \"min_open\": " << (k.lo_open() ? "true" : "false");
        if (k.hi())
          out << ", \"max\": " << number_text(*k.hi())
              << ", \"max_open\": " << (k.hi_open() ? "true" : "false");
        if (!k.choices().empty()) {
          out << ", \"choices\": [";
          for (size_t c = 0; c < k.choices().size(); ++c)
            out << (c ? ", " : "") << json_string(k.choices()[c]);
          out << "]";
        }
        if (!k.words().empty()) {
          out << ", \"words\": [";
          for (size_t w = 0; w < k.words().size(); ++w)
            out << (w ? ", " : "") << json_string(k.words()[w].first);
          out << "]";
        }
        out << ", \"range\": " << json_string(k.range_text())
            << ", \"help\": " << json_string(k.help()) << "}";
        first = false;
      }
  };
  print(scene_key_groups(), "scene");
  print(species_key_groups(), "species");
  out << "\n]\n";
}

void print_keys_markdown(std::ostream& out) {
  auto cell = [](const std::string& s) {
    std::string o;
    for (char c : s) o += c == '|' ? std::string("\\|") : std::string(1, c);
    return o;
  };
  out << "# abrods keys\n\n"
         "Generated by `build/src/abrods --list-keys --format markdown > docs/keys.md`\n"
         "from the tables that declare each key beside its code; the suite checks that\n"
         "this file matches. A key is a flag (`--trap.theta 115`) or an INI line\n"
         "(`theta = 115` in section `[trap]`). Species keys at the top level set every\n"
         "species; `--NAME.key` (section `[NAME]`) sets one.\n";
  auto print = [&](const std::vector<KeyGroup>& groups) {
    for (const auto& g : groups) {
      out << "\n### " << g.title << " (`" << g.source << "`)\n\n"
          << "| key | unit | default | valid | meaning |\n| --- | --- | --- | --- | --- |\n";
      for (const auto& k : g.keys)
        out << "| `" << k.name() << "` | " << cell(k.unit()) << " | " << cell(shown_default(k))
            << " | " << cell(k.range_text()) << " | " << cell(k.help()) << " |\n";
    }
  };
  out << "\n## Scene keys\n";
  print(scene_key_groups());
  out << "\n## Species keys\n";
  print(species_key_groups());
}

}  // namespace abrods
