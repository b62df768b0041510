// `abrods --export-lammps DIR`: the scene as a LAMMPS input deck (in.abrods)
// and data file (data.abrods), for runs far larger than one machine takes.
// What the export keeps and what it approximates is in docs/visualization.md
// and in the deck's own header.
#pragma once

#include <string>

namespace abrods {

class Sim;

struct LammpsExport {
  int rods = 0, beads = 0, wall_beads = 0;
};

// Writes DIR/in.abrods and DIR/data.abrods (DIR is created when missing) for
// the rods as the Sim placed them. Throws std::runtime_error naming the file.
LammpsExport export_lammps(const Sim& sim, const std::string& dir);

}  // namespace abrods
