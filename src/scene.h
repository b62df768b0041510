// A scene: everything a run needs, in the user's units (cm, s, degrees).
// Read from an INI file and the command line (flags win); see scene.cpp for
// every key, its unit, default and valid range.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rod_shape.h"

namespace abrods {

struct SpeciesDef {
  std::string name = "A";
  RodShapeDef shape;
  // Exactly one way of giving the number of rods; none means the scene default.
  std::optional<int> count;
  std::optional<double> fill;           // phi_r / F: total rod area over trap area
  std::optional<double> area_fraction;  // total rod area over box area
  double v = 0.34;                      // cm/s, free speed along the axis
  double tau = 0.16;                    // s, persistence time; D_r = 1/tau; inf = none
  double diffusion = 0.0;               // cm^2/s, translational diffusion
  // Noise models beyond Gaussian rotational diffusion (docs/noise-models.md).
  double epsilon = 0.0;             // cm^-1, kicks omega = +-epsilon v_rel per impact; 0 = off
  double drive_frequency = 200.0;   // Hz, shaking frequency f: one kick per cycle
  double gamma = 7.0;               // Gamma = a0 (2 pi f)^2 / g
  std::string kick_speed = "peak";  // v_rel = a0 2 pi f (peak) or a0 2 pi f |sin phi| (phase)
  double shuffle = 0.0;             // cm/s, std of the axial speed fluctuation; 0 = off
  double shuffle_time = 0.05;       // s, its correlation time
  double run_time = INFINITY;       // s, mean run duration; inf = no tumbles
  double tumble_time = 0.5;         // s, mean tumble duration
  double tumble_speed = 0.0;        // cm/s, axial speed while tumbling
};

struct BoxDef {
  std::string type = "periodic";  // periodic | square | circle
  double side = 19.3 * 0.45;      // cm (periodic, square)
  double diameter = 13.0;         // cm (circle)
  int scallops = 0;               // circle: number of scallops in the rim (0 = smooth)
  double scallop_depth = 0.3;     // cm
};

struct TrapDef {
  bool enabled = false;
  double theta_deg = 90.0;   // opening angle
  double arm = 4.5;          // cm, arm length L
  double thickness = 0.2;    // cm
  double rest_speed = 0.05;  // cm/s: a rod in the trap slower than this counts in N0
};

struct ContactDef {
  double rod_rod_friction = 0.05, rod_rod_restitution = 0.3;
  double rod_trap_friction = 0.03, rod_trap_restitution = 0.65;
  double rod_wall_friction = 0.03, rod_wall_restitution = 0.65;
  double restitution_threshold = 0.1;  // cm/s: slower impacts are perfectly inelastic
  bool rods_collide = true;            // false: ideal (non-interacting) rods
  double hertz = 200.0;                // Hz, contact stiffness of Box2D's soft step
  double damping_ratio = 10.0;         // of the soft contact
  double push_speed = 0.0;             // cm/s, fastest overlap recovery; 0 = auto (Sim::engine_def)
};

struct OutputDef {
  std::string timeseries;       // CSV path; empty = none
  std::string snapshot;         // extended-XYZ path; empty = none
  std::string gsd;              // GSD (HOOMD schema) path; empty = none
  double gsd_every = 0.0;       // s; 0 = final frame only
  double sample_every = 1.0;    // s
  double snapshot_every = 0.0;  // s; 0 = final frame only
  std::string summary;          // one-row summary CSV path; empty = none
  double average_last = 0.5;    // share of the run the summary averages over
  std::string png;              // PNG frame path, a printf pattern like f%05d.png; empty = none
  double png_every = 0.0;       // s; 0 = final frame only
  std::string png_color = "species";  // species | orientation
  int png_size = 800;                 // image width in pixels
  bool quiet = false;
};

// A rod given explicitly (placement = file, or set by a program): species
// index, centre of mass in cm, orientation in radians (0 = pointed end to +x).
struct InitialRod {
  int species = 0;
  double x = 0.0, y = 0.0, angle = 0.0;
};

struct Scene {
  std::string source = "<built-in default>";
  std::string export_lammps;  // --export-lammps DIR: write a LAMMPS deck instead of running
  double dt = 0.02;           // s
  double duration = 300.0;    // s
  uint64_t seed = 1;
  std::string dynamics = "overdamped";   // overdamped | inertial
  double momentum_time = 0.05;           // s, inertial only
  int substeps = 24;                     // Box2D soft-step substeps per step
  int threads = 1;                       // 0 = the machine's cores
  double length_units = 10.0;            // b2SetLengthUnitsPerMeter per internal unit (1 mm)
  bool continuous = false;               // Box2D time of impact against static bodies
  std::string placement = "random";      // random | lattice | overlapping | file
  std::string placement_file;            // CSV: species,x,y,angle (cm, rad)
  std::vector<InitialRod> initial_rods;  // used when non-empty, whatever `placement` says
  std::vector<SpeciesDef> species;
  BoxDef box;
  TrapDef trap;
  ContactDef contact;
  OutputDef output;
};

// The scene in models/ that runs when no --config is given.
extern const char* const kDefaultSceneIni;

// Parses argv (and the --config file or the built-in default scene). Throws
// SceneError with one line naming the flag or file and the valid range.
// Returns std::nullopt after printing --help or --version.
std::optional<Scene> parse_scene(int argc, const char* const argv[]);

struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace abrods
