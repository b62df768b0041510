// A scene: everything a run needs, in the user's units (cm, s, degrees).
// Read from an INI file and the command line (flags win) through the key
// tables (keys/catalog.h; docs/keys.md lists every key).
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "keys/key.h"
#include "rod_shape.h"
#include "style_config.h"

namespace abrods {

// The scene's fields. Their defaults, units, ranges and meaning are in the
// key tables beside the code each configures (keys/catalog.h lists them;
// docs/keys.md is generated from them): a field here starts empty and is
// filled from its key's default, so the default is written once.

// Choices are types once parsed (each in the order of its key's choices).
enum class Dynamics { kOverdamped, kInertial };
enum class Placement { kRandom, kLattice, kOverlapping, kFile };
enum class PngColor { kSpecies, kOrientation };

struct SpeciesDef {
  std::string name;
  RodShapeDef shape;
  // Exactly one way of giving the number of rods; none means the scene default.
  std::optional<int> count;
  std::optional<double> fill;           // phi_r / F: total rod area over trap area
  std::optional<double> area_fraction;  // total rod area over box area
  double v{};                           // cm/s
  double tau{};                         // s; inf = no rotational noise
  double diffusion{};                   // cm^2/s
  double shuffle{};                     // cm/s; 0 = off
  double shuffle_time{};                // s
  double run_time{};                    // s; inf = no tumbles
  double tumble_time{};                 // s
  double tumble_speed{};                // cm/s
  StyleConfigs configs;  // the species keys of styles that keep their own (style_config.h)
};

enum class BoxKind { kPeriodic, kSquare, kCircle };  // box/registry.cpp's order

struct BoxDef {
  BoxKind type{};
  double side{};      // cm (periodic, square)
  double diameter{};  // cm (circle)
  int scallops{};
  double scallop_depth{};  // cm
};

struct TrapDef {
  bool enabled{};
  double theta_deg{};   // opening angle; 0 = not given
  double arm{};         // cm, arm length L
  double thickness{};   // cm
  double rest_speed{};  // cm/s
};

struct ContactDef {
  double rod_rod_friction{}, rod_rod_restitution{};
  double rod_trap_friction{}, rod_trap_restitution{};
  double rod_wall_friction{}, rod_wall_restitution{};
  double restitution_threshold{};  // cm/s
  bool rods_collide{};
  double hertz{};  // Hz; 0 = auto (contact_hertz_cap)
  double damping_ratio{};
  double push_speed{};  // cm/s; 0 = auto (Sim::engine_def)
};

struct OutputDef {
  std::string timeseries;  // paths: empty = none
  std::string snapshot;
  std::string gsd;
  std::string summary;
  std::string png;  // a printf pattern like f%05d.png
  double sample_every{};
  double snapshot_every{}, gsd_every{}, png_every{};  // s; 0 = final frame only
  double average_last{};
  PngColor png_color{};
  int png_size{};
  std::string checkpoint;         // path; empty = none
  double checkpoint_every{};      // s; 0 = only when interrupted
  bool overlaps{};                // contact overlaps as time-series columns
  bool trap_flux{};               // rods into and out of the trap and its plug, per sample
  bool plug_exchange{};           // the plug's held rods, arrivals and escapes, per sample
  double plug_exchange_margin{};  // cm outside the trap a held rod may go and stay held
  bool report{};                  // print the report at the end
  bool quiet = false;             // -q: no progress display
};

// A rod given explicitly (placement = file, or set by a program): species
// index, centre of mass in cm, orientation in radians (0 = pointed end to +x).
struct InitialRod {
  int species = 0;
  double x = 0.0, y = 0.0, angle = 0.0;
};

// One key given a value, as on the command line (key without the dashes:
// "trap.theta", "A.tau").
struct KeySetting {
  std::string key, value;
};

struct Scene {
  std::string source = "<built-in default>";
  std::string export_lammps;  // --export-lammps DIR: write a LAMMPS deck instead of running
  double dt{};                // s
  double duration{};          // s
  uint64_t seed{};
  Dynamics dynamics{};
  double momentum_time{};
  int substeps{};
  int threads{};  // 0 = the machine's cores
  double length_units{};
  bool continuous{};
  double turn_sweep{};        // cm; 0 = off: one Box2D step per step
  int part_substeps{};        // fewest substeps of each part of a split step
  double dt_bound{};          // most closing per step, in Box2D speculative distances
  std::string species_names;  // as given: comma-separated
  Placement placement{};
  std::string placement_file;
  std::vector<InitialRod> initial_rods;  // used when non-empty, whatever `placement` says
  std::vector<SpeciesDef> species;
  BoxDef box;
  TrapDef trap;
  ContactDef contact;
  OutputDef output;
  // Where the scene came from, so that a checkpoint can rebuild it: the INI
  // text and the settings over it. resume: continue from this checkpoint.
  std::string ini_text;
  std::vector<KeySetting> settings;
  std::string resume;
  StyleConfigs configs;  // the keys of styles that keep their own (style_config.h)
};

// Box2D caps contact stiffness at 0.125 x substeps / dt (Hz).
double contact_hertz_cap(const Scene& scene);

// The scene in models/ that runs when no --config is given.
extern const char* const kDefaultSceneIni;

// The scene of an INI text (`source` names it in messages; "" = the
// built-in default scene) with settings that override it, read through the
// key tables and checked. Throws SceneError with one line naming the flag or
// file and the valid range.
Scene build_scene(const std::string& ini, const std::string& source,
                  const std::vector<KeySetting>& settings,
                  const std::string& settings_source = "command line");
// The scene as an INI text that reads back to it: every key's value.
std::string scene_ini(const Scene& scene);
// A species of this name with every key at its default.
SpeciesDef species_defaults(const std::string& name);
// The scene of a checkpoint, to resume it; settings may only change the
// duration, the threads and the outputs.
Scene resume_scene(const std::string& checkpoint, const std::vector<KeySetting>& settings);
// The text of a scene file; throws SceneError naming it if it cannot be read.
std::string read_scene_file(const std::string& path);

// Parses argv (and the --config file or the built-in default scene).
// Returns std::nullopt after printing --help, --version or --list-keys.
std::optional<Scene> parse_scene(int argc, const char* const argv[]);

}  // namespace abrods
