#include "placement.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "keys/catalog.h"
#include "sim.h"
#include "units.h"

namespace abrods {
namespace {

std::vector<InitialRod> read_placement_file(const Scene& sc) {
  std::ifstream f(sc.placement_file);
  if (!f) scene_fail("--placement-file " + sc.placement_file + ": cannot open the file");
  std::vector<InitialRod> out;
  std::string line;
  int lineno = 0;
  while (std::getline(f, line)) {
    ++lineno;
    if (lineno == 1 || line.empty() || line[0] == '#') continue;
    const std::string where = sc.placement_file + ":" + std::to_string(lineno) + ": ";
    std::stringstream ss(line);
    std::string name, x, y, a;
    if (!std::getline(ss, name, ',') || !std::getline(ss, x, ',') || !std::getline(ss, y, ',') ||
        !std::getline(ss, a, ','))
      scene_fail(where + "expected species,x,y,angle (4 columns)");
    InitialRod r;
    r.species = -1;
    for (size_t k = 0; k < sc.species.size(); ++k)
      if (sc.species[k].name == name) r.species = int(k);
    if (r.species < 0) scene_fail(where + "species '" + name.append("' is not in --species"));
    try {
      r.x = std::stod(x);
      r.y = std::stod(y);
      r.angle = std::stod(a);
    } catch (const std::exception&) {
      scene_fail(where + "x, y and angle must be numbers");
    }
    if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.angle))
      scene_fail(where + "x, y and angle must be finite");
    out.push_back(r);
  }
  if (out.empty()) scene_fail(sc.placement_file + ": no rods in the file");
  return out;
}

bool overlaps(Sim& sim, int species, Vec2d p, double a, bool rods_too) {
  return sim.engine().overlaps(sim.species()[size_t(species)].shape, p, a, rods_too);
}

void add_rod(Sim& sim, int species, Vec2d p, double a) {
  sim.engine_for_setup().add_rod(sim.species()[size_t(species)].shape, p, a);
  sim.rods().species.push_back(species);
}

// Whether p is somewhere a rod's centre may start: inside the box or cell,
// out of the trap (so eta starts from zero).
bool allowed(const Sim& sim, int species, Vec2d p) {
  if (sim.trap() && sim.trap()->contains(p)) return false;
  return sim.box().can_hold(p, sim.species()[size_t(species)].shape.radius);
}

[[noreturn]] void cannot_place(int placed, int total, const char* why) {
  std::ostringstream os;
  os << "cannot place the rods: " << placed << " of " << total << " placed before " << why
     << "; lower the count, fill or area-fraction, or use --placement lattice or overlapping";
  throw SceneError(os.str());
}

// Rods given one by one: checked, never moved. Overlaps are allowed (Box2D
// separates them), a centre outside the box is not.
void place_given(Sim& sim) {
  const auto& given = sim.scene().initial_rods;
  const Box& box = sim.box();
  for (size_t k = 0; k < given.size(); ++k) {
    const InitialRod& g = given[k];
    if (g.species < 0 || g.species >= int(sim.species().size()))
      throw SceneError("initial rod " + std::to_string(k) + ": no species " +
                       std::to_string(g.species));
    Vec2d p{units::to_internal(g.x), units::to_internal(g.y)};
    if (!box.contains(p))
      throw SceneError("initial rod " + std::to_string(k) + " at (" + std::to_string(g.x) + ", " +
                       std::to_string(g.y) + ") cm is outside the box");
    if (box.periodic()) {  // the seam itself belongs to the low side
      if (p.x >= box.size().x) p.x -= box.size().x;
      if (p.y >= box.size().y) p.y -= box.size().y;
    }
    add_rod(sim, g.species, p, g.angle);
  }
}

}  // namespace

KeyGroup placement_keys() {
  KeyGroup g("Species and placement", "placement.cpp");
  g.keys = {
      Key::text("species", "A",
                "comma-separated species names; each may have keys of its own (--NAME.key, "
                "INI section [NAME]); a name implies nothing: the R&T rod is --NAME.shape rt")
          .to(&Scene::species_names),
      Key::choice("placement", {"random", "lattice", "overlapping", "file"}, "random",
                  "initial rods: random (no overlaps, none in the trap), lattice (aligned rows), "
                  "overlapping (Box2D separates them), file")
          .to(&Scene::placement),
      Key::text("placement-file", "",
                "placement = file: CSV with a header and rows species,x,y,angle (species name, "
                "cm, cm, rad)")
          .to(&Scene::placement_file),
  };
  g.finish = [](Scene& sc) {
    if (sc.placement == Placement::kFile) {
      if (sc.placement_file.empty()) scene_fail("--placement file needs --placement-file PATH");
      sc.initial_rods = read_placement_file(sc);
    }
  };
  return g;
}

KeyGroup amount_keys() {
  KeyGroup g("Number of rods (one of the three)", "placement.cpp");
  g.keys = {
      Key::integer("count", "rods", "", "number of rods")
          .range(0, 2e6)
          .one_of("amount")
          .to(&SpeciesDef::count),
      Key::number("fill", "1", "",
                  "total rod area / trap area, phi_r/F (1.2 when there is a trap and no amount "
                  "is given)")
          .above(0.0)
          .at_most(50)
          .one_of("amount")
          .to(&SpeciesDef::fill),
      Key::number("area-fraction", "1", "",
                  "total rod area / box area (0.1 without a trap and no amount given)")
          .above(0.0)
          .at_most(0.9)
          .one_of("amount")
          .to(&SpeciesDef::area_fraction),
  };
  g.check_species = [](const SpeciesDef& s, const std::string&) {
    if (int(s.count.has_value()) + int(s.fill.has_value()) + int(s.area_fraction.has_value()) > 1)
      scene_fail("species " + s.name + ": give only one of count, fill and area-fraction");
  };
  return g;
}

void place_rods(Sim& sim) {
  if (!sim.scene().initial_rods.empty()) {
    place_given(sim);
    return;
  }
  Rng rng = sim.make_rng("placement");
  const Placement how = sim.scene().placement;
  int total = 0;
  for (const auto& s : sim.species()) total += s.count;

  std::vector<int> order;  // species of each rod, interleaved at random for mixtures
  for (int s = 0; s < int(sim.species().size()); ++s)
    order.insert(order.end(), size_t(sim.species()[size_t(s)].count), s);
  for (size_t i = order.size(); i > 1; --i)
    std::swap(order[i - 1], order[size_t(rng.uniform() * double(i))]);

  std::vector<Vec2d> sites;
  if (how == Placement::kLattice) {
    // Rows along x; spacing from the largest rod of the scene.
    // Pitch from the farthest reach of any rod about its centre of mass, so
    // that neighbours of opposite polarity (centroids off-centre) still fit.
    double l = 0.0, w = 0.0;
    for (const auto& s : sim.species()) {
      for (const auto& piece : s.shape.pieces)
        for (const auto& v : piece) {
          l = std::max(l, 2.0 * (std::fabs(v.x) + s.shape.rounding));
          w = std::max(w, 2.0 * (std::fabs(v.y) + s.shape.rounding));
        }
    }
    const Vec2d lo = sim.box().lo(), extent = sim.box().size();
    const double x0 = lo.x, y0 = lo.y, ex = extent.x, ey = extent.y;
    const int nx = int(ex / (1.02 * l)), ny = int(ey / (1.05 * w));
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        sites.push_back({x0 + (i + 0.5) * ex / nx, y0 + (j + 0.5) * ey / ny});
    for (size_t i = sites.size(); i > 1; --i)
      std::swap(sites[i - 1], sites[size_t(rng.uniform() * double(i))]);
  }

  size_t next_site = 0;
  for (int k = 0; k < total; ++k) {
    const int s = order[size_t(k)];
    Vec2d p;
    double a = 0.0;
    bool ok = false;
    if (how == Placement::kLattice) {
      while (next_site < sites.size() && !ok) {
        p = sites[next_site++];
        a = rng.uniform() < 0.5 ? 0.0 : units::kPi;
        ok = allowed(sim, s, p) && !overlaps(sim, s, p, a, true);
      }
      if (!ok) cannot_place(k, total, "the lattice ran out of free sites");
    } else {
      const bool avoid_rods = how == Placement::kRandom;
      for (int attempt = 0; attempt < 20000 && !ok; ++attempt) {
        p = sim.box().uniform_point(rng);
        a = 2.0 * units::kPi * rng.uniform() - units::kPi;
        ok = allowed(sim, s, p) && !overlaps(sim, s, p, a, avoid_rods);
      }
      if (!ok) cannot_place(k, total, "20000 attempts found no free spot");
    }
    add_rod(sim, s, p, a);
  }
}

}  // namespace abrods
