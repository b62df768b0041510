// `abrods --export-lammps DIR`: the scene as a LAMMPS input deck (in.abrods)
// and data file (data.abrods), for runs far larger than one machine takes.
// What the export keeps and what it approximates is in docs/visualization.md
// and in the deck's own header.
//
// The export asks every effect and output of the scene how LAMMPS carries it
// (Effect::to_lammps, Observer::to_lammps): a style adds its part through a
// LammpsDeck and answers true, or answers false, and a scene with any style
// that answers false is refused, naming each, before anything is written.
#pragma once

#include <string>
#include <vector>

namespace abrods {

struct Scene;
struct Species;

// What the styles of a scene contribute to the deck.
class LammpsDeck {
 public:
  // species: the scene's, in order; nullptr while the export only asks
  // whether it can carry the scene (species() is then empty).
  LammpsDeck(const Scene& scene, const std::vector<Species>* species)
      : scene_(scene), species_(species) {}
  const Scene& scene() const { return scene_; }
  const std::vector<Species>& species() const;

  // Species s is pushed along its axis toward the pointed end at free speed
  // v (internal units/s).
  void drive(size_t s, double v);
  // Species s turns with rotational diffusion d_r (1/s).
  void rotational_diffusion(size_t s, double d_r);
  // The trajectory dump holds a frame every `seconds` of simulated time.
  void dump_every(double seconds) { dump_every_ = seconds; }

  double speed(size_t s) const { return s < speed_.size() ? speed_[s] : 0.0; }
  double rot_diff(size_t s) const { return s < rot_diff_.size() ? rot_diff_[s] : 0.0; }
  double dump_every() const { return dump_every_; }

 private:
  const Scene& scene_;
  const std::vector<Species>* species_;
  std::vector<double> speed_, rot_diff_;
  double dump_every_ = 0.0;
};

struct LammpsExport {
  int rods = 0, beads = 0, wall_beads = 0;
};

// Writes DIR/in.abrods and DIR/data.abrods (DIR is created when missing) for
// the rods as abrods places them. Throws SceneError naming every style the
// deck cannot carry, before writing anything; std::runtime_error naming the
// file when one cannot be written.
LammpsExport export_lammps(const Scene& scene, const std::string& dir);

}  // namespace abrods
