#include "scene.h"

#include <gsl/gsl_version.h>

#include <boost/program_options.hpp>
#include <boost/version.hpp>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "box/box.h"
#include "engine/engine.h"
#include "version.h"

namespace po = boost::program_options;

namespace abrods {
namespace {

// A double key whose default --help prints as a person writes it (8.685,
// not Boost's 8.6850000000000005): the shortest form that reads back exactly.
po::typed_value<double>* number(double v) {
  std::string text;
  for (int digits = 1; digits <= 17; ++digits) {
    std::ostringstream os;
    os.precision(digits);
    os << v;
    text = os.str();
    if (std::stod(text) == v) break;
  }
  return po::value<double>()->default_value(v, text);
}

// Keys every species has. At the top level they are defaults for every
// species; inside a [NAME] section (or as --NAME.key) they set that species.
void add_species_options(po::options_description& d, const std::string& p) {
  // clang-format off
  d.add_options()
    ((p + "v").c_str(), po::value<double>(), "free speed along the rod axis (cm/s) [0.34]")
    ((p + "tau").c_str(), po::value<std::string>(), "persistence time, D_r = 1/tau (s; 'inf' = no rotational noise) [0.16]")
    ((p + "diffusion").c_str(), po::value<double>(), "translational diffusion coefficient (cm^2/s) [0 = off]")
    ((p + "count").c_str(), po::value<int>(), "number of rods")
    ((p + "fill").c_str(), po::value<double>(), "total rod area / trap area, phi_r/F [1.2 when there is a trap]")
    ((p + "area-fraction").c_str(), po::value<double>(), "total rod area / box area [0.1 without a trap]")
    ((p + "epsilon").c_str(), po::value<double>(), "kick noise: omega = +-epsilon v_rel at each base/lid impact (cm^-1) [0 = off]")
    ((p + "drive-frequency").c_str(), po::value<double>(), "kick noise: shaking frequency f, one kick per cycle (Hz) [200]")
    ((p + "gamma").c_str(), po::value<double>(), "kick noise: reduced acceleration Gamma = a0 (2 pi f)^2 / g [7]")
    ((p + "kick-speed").c_str(), po::value<std::string>(), "kick noise: v_rel = a0 2 pi f (peak) or a0 2 pi f |sin phi|, phi random (phase) [peak]")
    ((p + "shuffle").c_str(), po::value<double>(), "axial speed fluctuation (Ornstein-Uhlenbeck) standard deviation (cm/s) [0 = off]")
    ((p + "shuffle-time").c_str(), po::value<double>(), "correlation time of the axial speed fluctuation (s) [0.05]")
    ((p + "run-time").c_str(), po::value<std::string>(), "run-and-tumble: mean run duration (s; 'inf' = no tumbles) [inf]")
    ((p + "tumble-time").c_str(), po::value<double>(), "run-and-tumble: mean tumble duration (s) [0.5]")
    ((p + "tumble-speed").c_str(), po::value<double>(), "run-and-tumble: axial speed while tumbling (cm/s) [0]")
    ((p + "shape").c_str(), po::value<std::string>(), "rod outline: tapered | bullet | stepped | rounded (the paper's simulated rod: shrinking discs, as their rounded hull) | rt (the R&T rod: 3.5 mm, stepped) [tapered]")
    ((p + "length").c_str(), po::value<double>(), "rod length (cm) [0.45]")
    ((p + "width").c_str(), po::value<double>(), "width at the blunt end (cm) [0.11]")
    ((p + "tip-width").c_str(), po::value<double>(), "width at the pointed end (cm) [0.035]")
    ((p + "step").c_str(), po::value<double>(), "bullet, stepped: the full-width part's share of the length [0.5]");
  // clang-format on
}

po::options_description scene_options() {
  po::options_description d(
      "Scene keys (INI key = flag without the dashes; [sec] key = --sec.key)");
  // clang-format off
  d.add_options()
    ("dt", number(0.02), "time step (s)")
    ("duration", number(300.0), "simulated time (s)")
    ("seed", po::value<std::string>()->default_value("1"), "random seed (0 to 18446744073709551615)")
    ("dynamics", po::value<std::string>()->default_value("overdamped"), "overdamped | inertial")
    ("momentum-time", number(0.05), "inertial: momentum relaxation time (s; dt to 1000)")
    ("substeps", po::value<int>()->default_value(24), "Box2D soft-step substeps per step (1-256)")
    ("threads", po::value<int>()->default_value(1), "worker threads for Box2D's step (0 = the machine's cores; results are the same for any count) [1: two were slower than one on the 2-core test machine, docs/performance.md (d)]")
    ("engine.length-units", number(10.0), "Box2D's b2SetLengthUnitsPerMeter, per internal unit (1 mm): its slop 0.005, speculative distance 0.02 and AABB margin 0.05 scale with it (0.1-10)")
    ("continuous", po::value<bool>()->default_value(false), "Box2D time of impact against trap and walls (true|false); off: dt is bounded instead")
    ("placement", po::value<std::string>()->default_value("random"), "initial rods: random (no overlaps) | lattice | overlapping | file")
    ("placement-file", po::value<std::string>()->default_value(""), "placement = file: CSV with a header and rows species,x,y,angle (species name, cm, cm, rad)")
    ("species", po::value<std::string>()->default_value("A"), "comma-separated species names; each may have a [NAME] section")
    ("box.type", po::value<std::string>()->default_value("periodic"), "periodic | square (walled) | circle (walled; box.scallops)")
    ("box.side", number(19.3 * 0.45), "periodic or square box side (cm) [19.3 rod lengths]")
    ("box.diameter", number(13.0), "circle: cell diameter (cm)")
    ("box.scallops", po::value<int>()->default_value(0), "circle: number of scallops in the rim (0 = smooth)")
    ("box.scallop-depth", number(0.3), "circle: depth of each scallop (cm)")
    ("trap.theta", po::value<double>(), "V-trap opening angle (degrees, 0-180); no trap unless given")
    ("trap.enabled", po::value<bool>()->default_value(true), "false: drop the scene's trap")
    ("trap.arm", number(4.5), "trap arm length L (cm) [10 rod lengths]")
    ("trap.thickness", number(0.2), "trap arm thickness (cm)")
    ("trap.rest-speed", number(0.05), "rods in the trap slower than this count as trapped, N0 (cm/s)")
    ("contact.rod-rod-friction", number(0.05), "friction coefficient mu")
    ("contact.rod-rod-restitution", number(0.3), "restitution e")
    ("contact.rod-trap-friction", number(0.03), "friction coefficient mu")
    ("contact.rod-trap-restitution", number(0.65), "restitution e")
    ("contact.rod-wall-friction", number(0.03), "friction coefficient mu")
    ("contact.rod-wall-restitution", number(0.65), "restitution e")
    ("contact.rods-collide", po::value<bool>()->default_value(true), "false: rods pass through each other (ideal active Brownian rods)")
    ("contact.restitution-threshold", number(0.1), "impacts slower than this are inelastic (cm/s)")
    ("contact.hertz", po::value<std::string>()->default_value("auto"), "contact stiffness (Hz; auto = Box2D's cap, 0.125 substeps / dt)")
    ("contact.damping-ratio", number(10.0), "contact damping ratio (0.1-100)")
    ("contact.push-speed", po::value<std::string>()->default_value("auto"), "fastest overlap recovery (cm/s, 0.01-1000; auto = the larger of 2 cm/s and 3 x the fastest rod's drive)")
    ("output.timeseries", po::value<std::string>()->default_value(""), "time-series CSV path (empty = none)")
    ("output.snapshot", po::value<std::string>()->default_value(""), "extended-XYZ trajectory path (empty = none)")
    ("output.sample-every", number(1.0), "time-series interval (s)")
    ("output.snapshot-every", number(0.0), "snapshot interval (s; 0 = last frame only)")
    ("output.gsd", po::value<std::string>()->default_value(""), "GSD trajectory path, HOOMD schema, for OVITO / freud / gsd.hoomd (empty = none)")
    ("output.gsd-every", number(0.0), "GSD frame interval (s; 0 = last frame only)")
    ("output.summary", po::value<std::string>()->default_value(""), "one-row CSV: mean and std of every time-series column over the averaging window, rods, wall time (empty = none)")
    ("output.average-last", number(0.5), "share of the run the summary averages over (0-1]")
    ("output.png", po::value<std::string>()->default_value(""), "PNG frames: path with one %d or %05d for the frame number (empty = none)")
    ("output.png-every", number(0.0), "PNG frame interval (s; 0 = last frame only)")
    ("output.png-color", po::value<std::string>()->default_value("species"), "colour rods by species | orientation")
    ("output.png-size", po::value<int>()->default_value(800), "PNG width in pixels (100-8000)");
  // clang-format on
  add_species_options(d, "");
  return d;
}

std::vector<std::string> split_names(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b == std::string::npos) continue;
    out.push_back(item.substr(b, e - b + 1));
  }
  return out;
}

[[noreturn]] void fail(const std::string& msg) { throw SceneError(msg); }

void check(bool ok, const std::string& flag, double value, const std::string& range) {
  if (ok) return;
  std::ostringstream os;
  os << "--" << flag << " = " << value << " is out of range: " << range;
  fail(os.str());
}

// A value that is a number or one word (auto, inf): nullopt for the word.
std::optional<double> number_or_word(const std::string& flag, const std::string& text,
                                     const char* word, const char* unit) {
  if (text == word) return std::nullopt;
  try {
    size_t used = 0;
    const double x = std::stod(text, &used);
    if (used != text.size()) throw std::invalid_argument(text);
    return x;
  } catch (const std::exception&) {
    fail("--" + flag + " = '" + text + "' is not a number: give " + unit + ", or " + word);
  }
}

double parse_tau(const std::string& flag, const std::string& text) {
  if (text == "infinity") return INFINITY;
  return number_or_word(flag, text, "inf", "seconds > 0").value_or(INFINITY);
}

template <class T>
void take(const po::variables_map& vm, const std::string& key, T& out) {
  if (vm.count(key)) out = vm[key].as<T>();
}

// The noise-model keys of one species (prefix p: "" or "NAME."), each
// checked as read so that the message names the flag given.
void read_noise_keys(const po::variables_map& vm, const std::string& p, SpeciesDef& s) {
  auto num = [&](const char* k, double& out, double lo, double hi, const char* range) {
    if (!vm.count(p + k)) return;
    out = vm[p + k].as<double>();
    check(std::isfinite(out) && out >= lo && out <= hi, p + k, out, range);
  };
  num("epsilon", s.epsilon, 0.0, 1e3, "0 to 1000 cm^-1");
  num("drive-frequency", s.drive_frequency, 1.0, 1e5, "1 to 1e5 Hz");
  num("gamma", s.gamma, 0.0, 1e3, "0 to 1000");
  num("shuffle", s.shuffle, 0.0, 100.0, "0 to 100 cm/s");
  num("shuffle-time", s.shuffle_time, 1e-6, 1e6, "1e-6 to 1e6 s");
  num("tumble-time", s.tumble_time, 1e-6, 1e6, "1e-6 to 1e6 s");
  num("tumble-speed", s.tumble_speed, 0.0, 100.0, "0 to 100 cm/s");
  if (vm.count(p + "kick-speed")) {
    s.kick_speed = vm[p + "kick-speed"].as<std::string>();
    if (s.kick_speed != "peak" && s.kick_speed != "phase")
      fail("--" + p + "kick-speed = " + s.kick_speed + " is not a choice: use peak or phase");
  }
  if (vm.count(p + "run-time")) {
    s.run_time = parse_tau(p + "run-time", vm[p + "run-time"].as<std::string>());
    check(s.run_time > 0.0, p + "run-time", s.run_time, "run-time > 0 s (or inf)");
  }
}

// count, fill and area-fraction are three ways of saying one thing: one given
// on the command line replaces whichever the scene file gave.
const char* const kAmountKeys[] = {"count", "fill", "area-fraction"};

SpeciesDef read_species(const po::variables_map& vm, const std::set<std::string>& cli,
                        const std::string& name) {
  SpeciesDef s;
  s.name = name;
  if (name == "RT" || name == "rt") s.shape = rt_rod_shape();
  // Each value is checked as it is read, so that the message names the flag
  // the user actually gave (--v, or --A.v).
  for (const std::string& p : {std::string(), name + "."}) {
    auto key = [&](const char* k) { return p + k; };
    if (vm.count(key("v"))) {
      s.v = vm[key("v")].as<double>();
      check(std::isfinite(s.v) && s.v >= 0.0 && s.v <= 100.0, key("v"), s.v, "0 to 100 cm/s");
    }
    if (vm.count(key("tau"))) {
      s.tau = parse_tau(key("tau"), vm[key("tau")].as<std::string>());
      check(s.tau > 0.0, key("tau"), s.tau, "tau > 0 s (or inf)");
    }
    if (vm.count(key("diffusion"))) {
      s.diffusion = vm[key("diffusion")].as<double>();
      check(std::isfinite(s.diffusion) && s.diffusion >= 0.0 && s.diffusion <= 1.0,
            key("diffusion"), s.diffusion, "0 to 1 cm^2/s");
    }
    read_noise_keys(vm, p, s);
    bool cli_amount = false;
    for (const char* k : kAmountKeys) cli_amount |= cli.count(key(k)) > 0;
    if (cli_amount) {
      s.count.reset();
      s.fill.reset();
      s.area_fraction.reset();
    }
    auto given = [&](const char* k) {
      return vm.count(key(k)) && (!cli_amount || cli.count(key(k)));
    };
    if (given("count")) {
      s.count = vm[key("count")].as<int>();
      check(*s.count >= 0 && *s.count <= 2000000, key("count"), *s.count, "0 to 2e6");
    }
    if (given("fill")) {
      s.fill = vm[key("fill")].as<double>();
      check(*s.fill > 0.0 && *s.fill <= 50.0, key("fill"), *s.fill, "0 < fill <= 50");
    }
    if (given("area-fraction")) {
      s.area_fraction = vm[key("area-fraction")].as<double>();
      check(*s.area_fraction > 0.0 && *s.area_fraction <= 0.9, key("area-fraction"),
            *s.area_fraction, "0 < area-fraction <= 0.9");
    }
    take(vm, key("shape"), s.shape.kind);
    if (s.shape.kind == "rt") s.shape = rt_rod_shape();  // a preset; length etc. may follow
    take(vm, key("length"), s.shape.length_cm);
    take(vm, key("width"), s.shape.width_cm);
    take(vm, key("tip-width"), s.shape.tip_width_cm);
    take(vm, key("step"), s.shape.step_fraction);
  }
  const int amounts =
      int(s.count.has_value()) + int(s.fill.has_value()) + int(s.area_fraction.has_value());
  if (amounts > 1) fail("species " + name + ": give only one of count, fill and area-fraction");
  return s;
}

std::vector<InitialRod> read_placement_file(const Scene& sc) {
  std::ifstream f(sc.placement_file);
  if (!f) fail("--placement-file " + sc.placement_file + ": cannot open the file");
  std::vector<InitialRod> out;
  std::string line;
  int lineno = 0;
  while (std::getline(f, line)) {
    ++lineno;
    if (lineno == 1 || line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string name, x, y, a;
    if (!std::getline(ss, name, ',') || !std::getline(ss, x, ',') || !std::getline(ss, y, ',') ||
        !std::getline(ss, a, ','))
      fail(sc.placement_file + ":" + std::to_string(lineno) +
           ": expected species,x,y,angle (4 columns)");
    InitialRod r;
    r.species = -1;
    for (size_t k = 0; k < sc.species.size(); ++k)
      if (sc.species[k].name == name) r.species = int(k);
    if (r.species < 0)
      fail(sc.placement_file + ":" + std::to_string(lineno) + ": species '" + name +
           "' is not in --species");
    try {
      r.x = std::stod(x);
      r.y = std::stod(y);
      r.angle = std::stod(a);
    } catch (const std::exception&) {
      fail(sc.placement_file + ":" + std::to_string(lineno) + ": x, y and angle must be numbers");
    }
    if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.angle))
      fail(sc.placement_file + ":" + std::to_string(lineno) + ": x, y and angle must be finite");
    out.push_back(r);
  }
  if (out.empty()) fail(sc.placement_file + ": no rods in the file");
  return out;
}

// The frame pattern goes to snprintf: allow exactly one %d (with an optional
// zero-padded width) and no other conversion, or none when there is one frame.
bool valid_frame_pattern(const std::string& p, bool many) {
  int conversions = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p[i] != '%') continue;
    size_t j = i + 1;
    while (j < p.size() && std::isdigit(static_cast<unsigned char>(p[j]))) ++j;
    if (j >= p.size() || p[j] != 'd' || j - i > 4) return false;
    ++conversions;
    i = j;
  }
  return conversions == 1 || (conversions == 0 && !many);
}

void read_png_output(const po::variables_map& vm, double dt, OutputDef& o) {
  o.png = vm["output.png"].as<std::string>();
  o.png_every = vm["output.png-every"].as<double>();
  o.png_color = vm["output.png-color"].as<std::string>();
  o.png_size = vm["output.png-size"].as<int>();
  check(o.png_every == 0.0 || (o.png_every >= dt && o.png_every <= 1e6), "output.png-every",
        o.png_every, "0, or dt to 1e6 s");
  if (o.png_color != "species" && o.png_color != "orientation")
    fail("--output.png-color = " + o.png_color + " is not a colouring: use species or orientation");
  check(o.png_size >= 100 && o.png_size <= 8000, "output.png-size", o.png_size, "100 to 8000 px");
  if (!o.png.empty() && !valid_frame_pattern(o.png, o.png_every > 0))
    fail("--output.png = '" + o.png +
         "' is not a frame pattern: give one %d or %05d (up to 3 "
         "digits of width) for the frame number, and no other %");
}

Scene read_scene(const po::variables_map& vm, const std::set<std::string>& cli) {
  Scene sc;
  sc.dt = vm["dt"].as<double>();
  sc.duration = vm["duration"].as<double>();
  {
    // Boost would wrap a negative seed round to a huge one: read it ourselves.
    const std::string t = vm["seed"].as<std::string>();
    const bool digits = !t.empty() && t.find_first_not_of("0123456789") == std::string::npos;
    try {
      if (!digits) throw std::invalid_argument(t);
      sc.seed = std::stoull(t);
    } catch (const std::exception&) {
      fail("--seed = " + t + " is out of range: a whole number from 0 to 18446744073709551615");
    }
  }
  sc.dynamics = vm["dynamics"].as<std::string>();
  sc.momentum_time = vm["momentum-time"].as<double>();
  sc.substeps = vm["substeps"].as<int>();
  sc.threads = vm["threads"].as<int>();
  sc.length_units = vm["engine.length-units"].as<double>();
  sc.continuous = vm["continuous"].as<bool>();
  sc.placement = vm["placement"].as<std::string>();
  check(sc.dt > 0.0 && sc.dt <= 0.1, "dt", sc.dt, "0 < dt <= 0.1 s");
  check(sc.duration >= 0.0 && sc.duration <= 1e7, "duration", sc.duration, "0 to 1e7 s");
  if (sc.duration / sc.dt > 1e9) {
    // A run of more steps than this would not end in any reasonable time.
    std::ostringstream os;
    os << "--duration " << sc.duration << " s at --dt " << sc.dt << " s is " << sc.duration / sc.dt
       << " steps, more than 1e9: use a larger dt or a shorter duration";
    fail(os.str());
  }
  if (sc.dynamics != "overdamped" && sc.dynamics != "inertial")
    fail("--dynamics = " + sc.dynamics + " is not a dynamics: use overdamped or inertial");
  if (sc.dynamics == "inertial")
    check(sc.momentum_time >= sc.dt && sc.momentum_time <= 1e3, "momentum-time", sc.momentum_time,
          "dt to 1000 s");
  check(sc.substeps >= 1 && sc.substeps <= 256, "substeps", sc.substeps, "1 to 256");
  check(sc.threads >= 0 && sc.threads <= 256, "threads", sc.threads,
        "0 (the machine's cores) to 256");
  check(sc.length_units >= 0.1 && sc.length_units <= 10.0, "engine.length-units", sc.length_units,
        "0.1 to 10");
  if (sc.placement != "random" && sc.placement != "lattice" && sc.placement != "overlapping" &&
      sc.placement != "file")
    fail("--placement = " + sc.placement +
         " is not a placement: use random, lattice, overlapping or file");
  sc.placement_file = vm["placement-file"].as<std::string>();
  if (sc.placement == "file" && sc.placement_file.empty())
    fail("--placement file needs --placement-file PATH");

  auto& b = sc.box;
  b.type = vm["box.type"].as<std::string>();
  b.side = vm["box.side"].as<double>();
  b.diameter = vm["box.diameter"].as<double>();
  b.scallops = vm["box.scallops"].as<int>();
  b.scallop_depth = vm["box.scallop-depth"].as<double>();
  make_box(b);  // refuses a type that is not a box, with the list of those that are
  check(b.side >= 0.2 && b.side <= 1000.0, "box.side", b.side, "0.2 to 1000 cm");
  check(b.diameter >= 0.2 && b.diameter <= 1000.0, "box.diameter", b.diameter, "0.2 to 1000 cm");
  check(b.scallops == 0 || (b.scallops >= 6 && b.scallops <= 2000), "box.scallops", b.scallops,
        "0, or 6 to 2000");
  check(b.scallop_depth > 0.0 && b.scallop_depth < 0.25 * b.diameter, "box.scallop-depth",
        b.scallop_depth, "0 < depth < diameter/4");

  auto& t = sc.trap;
  t.enabled = vm.count("trap.theta") > 0 && vm["trap.enabled"].as<bool>();
  if (t.enabled) t.theta_deg = vm["trap.theta"].as<double>();
  t.arm = vm["trap.arm"].as<double>();
  t.thickness = vm["trap.thickness"].as<double>();
  t.rest_speed = vm["trap.rest-speed"].as<double>();
  check(t.theta_deg > 0.0 && t.theta_deg < 180.0, "trap.theta", t.theta_deg,
        "0 < theta < 180 degrees");
  check(t.arm > 0.0 && t.arm <= 1000.0, "trap.arm", t.arm, "0 < arm <= 1000 cm");
  check(t.thickness >= 0.02 && t.thickness <= t.arm, "trap.thickness", t.thickness,
        "0.02 cm up to the arm length");
  check(t.rest_speed > 0.0 && t.rest_speed <= 100.0, "trap.rest-speed", t.rest_speed,
        "0 < rest-speed <= 100 cm/s");

  auto& c = sc.contact;
  const std::pair<const char*, double*> mats[] = {
      {"contact.rod-rod-friction", &c.rod_rod_friction},
      {"contact.rod-rod-restitution", &c.rod_rod_restitution},
      {"contact.rod-trap-friction", &c.rod_trap_friction},
      {"contact.rod-trap-restitution", &c.rod_trap_restitution},
      {"contact.rod-wall-friction", &c.rod_wall_friction},
      {"contact.rod-wall-restitution", &c.rod_wall_restitution}};
  for (const auto& [key, dst] : mats) {
    *dst = vm[key].as<double>();
    const bool restitution = std::string(key).find("restitution") != std::string::npos;
    check(*dst >= 0.0 && *dst <= (restitution ? 1.0 : 10.0), key, *dst,
          restitution ? "0 to 1" : "0 to 10");
  }
  c.rods_collide = vm["contact.rods-collide"].as<bool>();
  c.restitution_threshold = vm["contact.restitution-threshold"].as<double>();
  check(c.restitution_threshold >= 0.0 && c.restitution_threshold <= 1e3,
        "contact.restitution-threshold", c.restitution_threshold, "0 to 1000 cm/s");
  {
    // Box2D would silently cap a stiffer contact: refuse it instead.
    const double cap = 0.125 * sc.substeps / sc.dt;
    const auto h =
        number_or_word("contact.hertz", vm["contact.hertz"].as<std::string>(), "auto", "Hz");
    c.hertz = h.value_or(cap);
    std::ostringstream range;
    range << "0 < hertz <= 0.125 substeps / dt = " << cap << " Hz (Box2D's cap), or auto";
    check(c.hertz > 0.0 && c.hertz <= cap * (1.0 + 1e-9), "contact.hertz", c.hertz, range.str());
  }
  c.damping_ratio = vm["contact.damping-ratio"].as<double>();
  check(c.damping_ratio >= 0.1 && c.damping_ratio <= 100.0, "contact.damping-ratio",
        c.damping_ratio, "0.1 to 100");
  if (const auto p = number_or_word("contact.push-speed",
                                    vm["contact.push-speed"].as<std::string>(), "auto", "cm/s")) {
    c.push_speed = *p;
    check(c.push_speed >= 0.01 && c.push_speed <= 1000.0, "contact.push-speed", c.push_speed,
          "0.01 to 1000 cm/s, or auto");
  } else {
    c.push_speed = 0.0;  // Sim::engine_def: from the rods' speeds
  }

  auto& o = sc.output;
  o.timeseries = vm["output.timeseries"].as<std::string>();
  o.snapshot = vm["output.snapshot"].as<std::string>();
  o.sample_every = vm["output.sample-every"].as<double>();
  o.snapshot_every = vm["output.snapshot-every"].as<double>();
  o.gsd = vm["output.gsd"].as<std::string>();
  o.gsd_every = vm["output.gsd-every"].as<double>();
  check(o.gsd_every == 0.0 || (o.gsd_every >= sc.dt && o.gsd_every <= 1e6), "output.gsd-every",
        o.gsd_every, "0, or dt to 1e6 s");
  o.summary = vm["output.summary"].as<std::string>();
  o.average_last = vm["output.average-last"].as<double>();
  o.quiet = vm.count("quiet") > 0;
  check(o.sample_every >= sc.dt && o.sample_every <= 1e6, "output.sample-every", o.sample_every,
        "dt to 1e6 s");
  check(o.snapshot_every == 0.0 || (o.snapshot_every >= sc.dt && o.snapshot_every <= 1e6),
        "output.snapshot-every", o.snapshot_every, "0, or dt to 1e6 s");
  check(o.average_last > 0.0 && o.average_last <= 1.0, "output.average-last", o.average_last,
        "0 < share <= 1");
  read_png_output(vm, sc.dt, o);

  std::set<std::string> seen;
  for (const auto& name : split_names(vm["species"].as<std::string>())) {
    if (!seen.insert(name).second)
      fail("--species names " + name + " twice: every species needs a name of its own");
    sc.species.push_back(read_species(vm, cli, name));
  }
  if (sc.species.empty()) fail("--species names no species: give e.g. --species A");
  if (sc.placement == "file") sc.initial_rods = read_placement_file(sc);
  return sc;
}

void print_version() {
  std::cout << "abrods " << kAbrodsVersion << "\n"
            << "  " << Engine::version() << ", GSL " << gsl_version << ", Boost "
            << BOOST_VERSION / 100000 << "." << BOOST_VERSION / 100 % 1000 << "."
            << BOOST_VERSION % 100 << "\n";
}

}  // namespace

std::optional<Scene> parse_scene(int argc, const char* const argv[]) {
  po::options_description generic("General");
  // clang-format off
  generic.add_options()
    ("help,h", "print this help and exit")
    ("version", "print the version and the linked libraries' versions")
    ("config,c", po::value<std::string>(), "scene INI file (default: the built-in models/periodic-19.3l.ini)")
    ("quiet,q", "no progress display")
    ("export-lammps", po::value<std::string>(), "write a LAMMPS deck and data file for this scene into DIR and exit (docs/visualization.md)");
  // clang-format on
  po::options_description keys = scene_options();

  try {
    // First pass: which species exist, so that their sections can be declared.
    po::options_description all;
    all.add(generic).add(keys);
    po::variables_map pre;
    auto cli = po::command_line_parser(argc, argv).options(all).allow_unregistered().run();
    po::store(cli, pre);
    if (pre.count("help")) {
      std::cout << "abrods: self-propelled polar rods and V-shaped traps (units: cm, s, degrees)\n"
                   "usage: abrods [--config scene.ini] [--key value ...]\n\n"
                << all
                << "\nA species NAME takes the same keys as the species defaults above, as\n"
                   "--NAME.v, --NAME.tau, ... or in an INI section [NAME].\n";
      return std::nullopt;
    }
    if (pre.count("version")) {
      print_version();
      return std::nullopt;
    }
    std::string ini = kDefaultSceneIni;
    std::string source = "<built-in default>";
    if (pre.count("config")) {
      source = pre["config"].as<std::string>();
      std::ifstream f(source);
      if (!f) fail("--config " + source + ": cannot open the scene file");
      std::stringstream ss;
      ss << f.rdbuf();
      ini = ss.str();
    }
    std::istringstream ini_stream(ini);
    po::store(po::parse_config_file(ini_stream, all, true), pre);
    std::vector<std::string> names = split_names(pre["species"].as<std::string>());

    for (const auto& n : names) {
      if (n.find_first_of(".= []") != std::string::npos || n.empty())
        fail("--species: '" + n + "' is not a valid species name (letters, digits, - or _)");
      po::options_description sp("species " + n);
      add_species_options(sp, n + ".");
      all.add(sp);
    }

    // Second pass, strict: an unknown key is an error, named with its source.
    po::variables_map vm;
    std::set<std::string> cli_keys;
    try {
      const auto parsed = po::command_line_parser(argc, argv).options(all).run();
      for (const auto& o : parsed.options) cli_keys.insert(o.string_key);
      po::store(parsed, vm);
    } catch (const po::error& e) {
      fail(std::string("command line: ") + e.what());
    }
    try {
      std::istringstream again(ini);
      po::store(po::parse_config_file(again, all, false), vm);
    } catch (const po::error& e) {
      fail(source + ": " + e.what());
    }
    po::notify(vm);
    Scene sc = read_scene(vm, cli_keys);
    sc.source = source;
    if (vm.count("export-lammps")) sc.export_lammps = vm["export-lammps"].as<std::string>();
    return sc;
  } catch (const po::error& e) {
    fail(e.what());
  }
}

}  // namespace abrods
