// Every key abrods knows, gathered from the tables that declare them beside
// their code. The one list of tables is in catalog.cpp; the scene parser,
// --help, --list-keys (JSON, Markdown for docs/keys.md) and the Python
// module read keys only through here.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "keys/key.h"

namespace abrods {

// Keys of the scene as a whole (run, engine, box, trap, outputs).
const std::vector<KeyGroup>& scene_key_groups();
// Keys every species has: at the top level they are defaults for every
// species; as NAME.key (INI section [NAME]) they set one species.
const std::vector<KeyGroup>& species_key_groups();

// The key of this name in either scope, or nullptr.
const Key* find_scene_key(const std::string& name);
const Key* find_species_key(const std::string& name);

void print_key_help(std::ostream& out);
void print_keys_json(std::ostream& out);
void print_keys_markdown(std::ostream& out);

// The tables of what is not a style, each defined in the file of what it
// configures; the styles' tables register with them (style.h).
KeyGroup run_keys();            // sim.cpp
KeyGroup dynamics_keys();       // integrator.cpp
KeyGroup engine_keys();         // engine/engine_keys.cpp
KeyGroup contact_keys();        // engine/engine_keys.cpp
KeyGroup box_keys();            // box/registry.cpp
KeyGroup placement_keys();      // placement.cpp
KeyGroup checkpoint_keys();     // observables/checkpoint.cpp (Sim writes them)
KeyGroup timeseries_keys();     // recorder.cpp
KeyGroup overlap_keys();        // observables/contact_overlap.cpp
KeyGroup trap_flux_keys();      // observables/trap_flux.cpp
KeyGroup plug_exchange_keys();  // observables/plug_exchange.cpp
KeyGroup amount_keys();         // placement.cpp
KeyGroup rod_shape_keys();      // rod_shape.cpp

}  // namespace abrods
