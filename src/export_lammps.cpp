// Mapping to LAMMPS (units lj, read as: length 1 = 1 mm, time 1 = 1 s, mass 1
// = 1 mm^2 of rod at unit areal density):
// - A rod is a rigid chain of overlapping beads along its axis, each as wide
//   as the outline at that point (so the taper is kept), one fix rigid/small
//   per species. Each bead type is one bead position of one species.
// - Beads repel with shifted LJ cut at 2^(1/6) sigma (WCA), sigma_ij the mean
//   of the two diameters; beads of one rod do not interact.
// - Overdamped motion becomes strongly damped Langevin dynamics: fix
//   rigid/small's langevin gives a body drag M / t_d and rotational drag
//   I / t_d with t_d = the scene's momentum-time, and a force m_bead v / t_d
//   on each bead along the per-atom dipole (the rod axis, rotated with the
//   body) gives the free speed v. Its temperature T = D_r I / t_d gives the
//   scene's rotational diffusion D_r = 1/tau; the same bath adds translational
//   diffusion D_r I / M that the Box2D scene does not have.
// - Every static body (trap arms, walls of a square or circular box) is a
//   ring of frozen beads just inside its outline; a periodic box stays
//   periodic, a closed box becomes non-periodic around its walls.
// - The styles say what they contribute (LammpsDeck, export_lammps.h): the
//   drive's speed, the bath's D_r, the dump's interval.
#include "export_lammps.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <vector>

#include "atomic_file.h"
#include "effect.h"
#include "observables/observer.h"
#include "sim.h"
#include "units.h"

namespace abrods {
namespace {

constexpr double kWallBead = 1.0;  // mm
const double kWca = std::pow(2.0, 1.0 / 6.0);

struct Bead {
  double x, d;  // along the axis from the centroid, diameter (mm)
};

// Width of the outline across the axis at abscissa x: the largest vertical
// extent over the convex pieces that straddle x.
double width_at(const RodShape& shape, double x) {
  double w = 0.0;
  for (const auto& p : shape.pieces) {
    double lo = INFINITY, hi = -INFINITY;
    for (size_t k = 0; k < p.size(); ++k) {
      const Vec2d a = p[k], b = p[(k + 1) % p.size()];
      if ((a.x - x) * (b.x - x) > 0 || a.x == b.x) continue;
      const double y = a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
    if (hi > lo) w = std::max(w, hi - lo);
  }
  return w > 0.0 ? w + 2.0 * shape.rounding : w;
}

// Beads from the blunt end to the tip, each as wide as the rod at its centre,
// spaced half a diameter, so that the chain's outline follows the taper.
std::vector<Bead> bead_chain(const RodShape& shape) {
  double xmin = INFINITY, xmax = -INFINITY;
  for (const auto& p : shape.pieces)
    for (const Vec2d& v : p) xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x);
  xmin -= shape.rounding;
  xmax += shape.rounding;
  std::vector<Bead> out;
  double x = xmin + 0.5 * width_at(shape, xmin + 1e-6);
  while (true) {
    const double d = std::max(width_at(shape, x), shape.min_width);
    if (!out.empty() && x + 0.5 * d > xmax) break;
    out.push_back({x, d});
    x += 0.5 * d;
  }
  // The last bead touches the tip, so the rod keeps its length.
  const double d = std::max(width_at(shape, xmax - 0.5 * shape.min_width), shape.min_width);
  out.push_back({xmax - 0.5 * d, d});
  return out;
}

struct Point {
  double x, y;
};

// Distance from p to the segment ab.
double segment_distance(Point p, Vec2d a, Vec2d b) {
  const Vec2d t = b - a, d{p.x - a.x, p.y - a.y};
  const double len2 = t.x * t.x + t.y * t.y;
  const double s = len2 > 0 ? std::clamp((d.x * t.x + d.y * t.y) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(d.x - s * t.x, d.y - s * t.y);
}

// Frozen beads along every edge of every static fixture, their centres half
// a bead inside the solid, so that a rod stops where it stops in Box2D. Each
// edge's beads run between the points where its set-in line meets its
// neighbours' (the outline set in by half a bead): at a convex corner of the
// solid they stop short of the corner, which is rounded by half a bead, and
// never cross the next edge into the rods' space, where a rod placed against
// the outline would overlap them. Beads that would still come closer than
// half a bead to an edge of their fixture are left out.
std::vector<Point> wall_beads(const std::vector<StaticShape>& statics) {
  const double r = 0.5 * kWallBead;
  std::vector<Point> out;
  for (const StaticShape& s : statics) {
    const auto& p = s.points;
    const size_t n = p.size();
    // A polygon's solid is on the inside, the left of each edge when walked
    // counter-clockwise; a cell's rim (a loop, rods inside) has its solid
    // outside. Either way the winding tells the side.
    double area2 = 0.0;
    for (size_t k = 0; k < n; ++k) area2 += cross(p[k], p[(k + 1) % n]);
    const double left = area2 > 0.0 ? 1.0 : -1.0;
    const double side = s.loop ? -left : left;
    // Edge k set in: the line through o[k] along the unit vector u[k].
    std::vector<Vec2d> o(n), u(n);
    std::vector<double> len(n);
    for (size_t k = 0; k < n; ++k) {
      const Vec2d t = p[(k + 1) % n] - p[k];
      len[k] = length(t);
      u[k] = len[k] > 0 ? (1.0 / len[k]) * t : Vec2d{0.0, 0.0};
      o[k] = p[k] + r * side * Vec2d{-u[k].y, u[k].x};
    }
    // Where the set-in line of edge k meets that of edge j, along edge k.
    auto meet = [&](size_t k, size_t j, double fallback) {
      const double c = cross(u[k], u[j]);
      return std::abs(c) < 1e-9 ? fallback : cross(o[j] - o[k], u[j]) / c;
    };
    auto clear_of_outline = [&](Point q) {
      for (size_t k = 0; k < n; ++k)
        if (segment_distance(q, p[k], p[(k + 1) % n]) < r - 1e-3) return false;
      return true;
    };
    const size_t before = out.size();
    for (size_t k = 0; k < n; ++k) {
      if (len[k] <= 0) continue;
      const size_t prev = (k + n - 1) % n, next = (k + 1) % n;
      const double from = meet(k, prev, 0.0), to = meet(k, next, len[k]);
      if (to < from) continue;  // the set-in outline vanishes along this edge
      const int m = std::max(1, int(std::ceil((to - from) / r)));
      for (int i = 0; i < m; ++i) {
        const Vec2d q = o[k] + (from + (to - from) * i / m) * u[k];
        if (clear_of_outline({q.x, q.y})) out.push_back({q.x, q.y});
      }
    }
    if (out.size() > before) continue;
    // Thinner than a bead (the notch behind the apex of a trap narrower than
    // about 80 degrees, an arm thinner than 1 mm): beads set in by half a bead
    // from each edge, which stand out of it by up to half a bead.
    for (size_t k = 0; k < n; ++k) {
      const int m = std::max(1, int(std::ceil(len[k] / r)));
      for (int i = 0; i < m; ++i) {
        const Vec2d q = o[k] + (len[k] * i / m) * u[k];
        out.push_back({q.x, q.y});
      }
    }
  }
  return out;
}

struct SpeciesBeads {
  std::vector<Bead> chain;
  int first_type = 0;  // LAMMPS type of chain[0]
  double mass = 0.0, inertia = 0.0;
  double v = 0.0, rot_diff = 0.0;  // as the styles gave them (LammpsDeck)
};

double bead_mass(double d) { return 0.25 * units::kPi * d * d; }

}  // namespace

const std::vector<Species>& LammpsDeck::species() const {
  static const std::vector<Species> kNone;
  return species_ ? *species_ : kNone;
}

void LammpsDeck::drive(size_t s, double v) {
  if (speed_.size() <= s) speed_.resize(s + 1, 0.0);
  speed_[s] = v;
}

void LammpsDeck::rotational_diffusion(size_t s, double d_r) {
  if (rot_diff_.size() <= s) rot_diff_.resize(s + 1, 0.0);
  rot_diff_[s] = d_r;
}

namespace {

// Every style of the scene, asked how the deck carries it; a scene with any
// that it cannot carry is refused, naming each, before anything is written.
struct Styles {
  std::vector<std::unique_ptr<Effect>> effects;
  std::vector<std::unique_ptr<Observer>> observers;

  explicit Styles(const Scene& sc) : effects(make_effects(sc)), observers(make_observers(sc)) {
    std::vector<std::string> refused;
    // Rod-rod contacts are a setting of the engine, not a style; the deck's
    // beads of different rods always repel.
    if (!sc.contact.rods_collide) refused.emplace_back("contact.rods-collide false");
    // Checkpoints are the simulation's own capability, not an observer.
    if (!sc.output.checkpoint.empty()) refused.emplace_back("output checkpoint");
    LammpsDeck ask(sc, nullptr);
    for (const auto& e : effects)
      if (!e->to_lammps(ask)) refused.emplace_back(e->name());
    for (const auto& o : observers)
      if (!o->to_lammps(ask)) refused.push_back(std::string("output ") + o->name());
    if (refused.empty()) return;
    std::string list;
    for (const std::string& r : refused) list += (list.empty() ? "" : ", ") + r;
    throw SceneError("--export-lammps: the scene uses " + list +
                     ", which the LAMMPS deck does not carry (it carries propulsion, rotational "
                     "diffusion, the trap, walls, rod-rod contacts, XYZ snapshots as its dump); "
                     "switch them off to export");
  }

  void tell(LammpsDeck& deck) const {
    for (const auto& e : effects) e->to_lammps(deck);
    for (const auto& o : observers) o->to_lammps(deck);
  }
};

}  // namespace

LammpsExport export_lammps(const Scene& scene, const std::string& dir) {
  const Styles styles(scene);
  const Sim sim(scene);  // the deck starts from abrods' own placement
  LammpsDeck parts(scene, &sim.species());
  styles.tell(parts);

  const std::vector<Point> walls = wall_beads(sim.statics());  // may refuse the scene
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create the directory (" + ec.message() + ")");

  const Scene& sc = sim.scene();
  const double td = sc.momentum_time;
  std::vector<SpeciesBeads> sp;
  int types = 0;
  double max_force = 0.0, max_temp = 0.0, min_d = INFINITY, min_mass = INFINITY, max_len = 0.0;
  for (size_t i = 0; i < sim.species().size(); ++i) {
    const Species& s = sim.species()[i];
    SpeciesBeads b;
    b.v = parts.speed(i);
    b.rot_diff = parts.rot_diff(i);
    b.chain = bead_chain(s.shape);
    b.first_type = types + 1;
    types += int(b.chain.size());
    double cx = 0.0;
    for (const Bead& k : b.chain) b.mass += bead_mass(k.d), cx += bead_mass(k.d) * k.x;
    cx /= b.mass;
    for (const Bead& k : b.chain) b.inertia += bead_mass(k.d) * (k.x - cx) * (k.x - cx);
    max_force = std::max(max_force, b.mass * b.v / td);
    max_temp = std::max(max_temp, b.rot_diff * b.inertia / td);
    min_mass = std::min(min_mass, b.mass);
    for (const Bead& k : b.chain) min_d = std::min(min_d, k.d);
    max_len = std::max(max_len, s.shape.length);
    sp.push_back(b);
  }
  const int wall_type = types + 1;

  // Stiff enough that a rod's whole drive (or the bath) squeezes a contact by
  // a few per cent of the smallest bead; the step then resolves the contact's
  // vibration (curvature ~300 eps / sigma^2 there, on a third of a rod's
  // mass at its tip) and the damping time.
  const double eps = std::max({0.1 * max_force * min_d, 10.0 * max_temp, 1e-3});
  const double omega = std::sqrt(300.0 * eps / (min_d * min_d) / (min_mass / 3.0));
  const double dt_lmp = std::min(td / 20.0, 0.3 / omega);

  const Box& box = sim.box();
  const bool periodic = box.periodic();
  double xlo = box.lo().x, xhi = box.lo().x + box.size().x, ylo = box.lo().y,
         yhi = box.lo().y + box.size().y;
  if (!periodic) {
    xlo = ylo = INFINITY, xhi = yhi = -INFINITY;
    for (const Point& p : walls)
      xlo = std::min(xlo, p.x), xhi = std::max(xhi, p.x), ylo = std::min(ylo, p.y),
      yhi = std::max(yhi, p.y);
    xlo -= 2 * kWallBead, ylo -= 2 * kWallBead, xhi += 2 * kWallBead, yhi += 2 * kWallBead;
  }

  LammpsExport result;
  result.rods = int(sim.rods().size());
  result.wall_beads = int(walls.size());
  for (int s : sim.rods().species) result.beads += int(sp[size_t(s)].chain.size());

  AtomicFile data(dir + "/data.abrods");
  std::ostream& o = data.out();
  o << "LAMMPS data file from abrods (" << sc.source << "): " << result.rods << " rods, "
    << result.wall_beads << " frozen wall beads; units: mm, s\n\n"
    << result.beads + result.wall_beads << " atoms\n"
    << wall_type << " atom types\n\n"
    << xlo << " " << xhi << " xlo xhi\n"
    << ylo << " " << yhi << " ylo yhi\n-0.5 0.5 zlo zhi\n\nMasses\n\n";
  for (const auto& species : sp)
    for (size_t k = 0; k < species.chain.size(); ++k)
      o << species.first_type + int(k) << " " << bead_mass(species.chain[k].d) << "\n";
  o << wall_type << " " << bead_mass(kWallBead) << "\n\n";
  o << "Atoms # hybrid (id type x y z molecule q mux muy muz)\n\n";
  int id = 0;
  for (size_t i = 0; i < sim.rods().size(); ++i) {
    const Rods& rods = sim.rods();
    const SpeciesBeads& b = sp[size_t(rods.species[i])];
    const Vec2d e = rods.axis(i);
    for (size_t k = 0; k < b.chain.size(); ++k) {
      const Vec2d p = rods.position[i] + b.chain[k].x * e;
      o << ++id << " " << b.first_type + int(k) << " " << p.x << " " << p.y << " 0 " << i + 1
        << " 0 " << e.x << " " << e.y << " 0\n";
    }
  }
  for (const Point& p : walls)
    o << ++id << " " << wall_type << " " << p.x << " " << p.y << " 0 0 0 0 0 0\n";
  data.commit();

  AtomicFile deck(dir + "/in.abrods");
  std::ostream& in = deck.out();
  in << "# LAMMPS deck from abrods (" << sc.source << ")\n"
     << "# units lj read as: length 1 = 1 mm, time 1 = 1 s, mass 1 = 1 mm^2 of rod.\n"
     << "# Kept: rod outlines (bead chains), counts, placement, speeds v, rotational\n"
     << "# diffusion 1/tau, trap and walls (frozen beads), periodic box.\n"
     << "# Approximated: hard Box2D contacts -> WCA beads (soft, frictionless, no\n"
     << "# restitution); overdamped -> Langevin with damping time t_d; the bath adds\n"
     << "# translational diffusion D_r I/M (a scene with its own is refused).\n"
     << "# See docs/visualization.md.\n"
     << "# Run: lmp -in in.abrods [-var steps N]   (mpirun -np 8 lmp ... on a cluster)\n\n"
     << "variable steps index " << std::lround(sc.duration / dt_lmp) << "\n"
     << "variable seed index " << sc.seed % 900000000 + 1 << "\n"
     << "variable every index "
     << std::max(1L, std::lround((parts.dump_every() > 0 ? parts.dump_every() : 1.0) / dt_lmp))
     << "\n\n"
     << "units lj\ndimension 2\natom_style hybrid molecular dipole\n"
     << "boundary " << (periodic ? "p p p" : "f f p") << "\n"
     << "read_data data.abrods\n\n"
     << "pair_style lj/cut " << kWca * kWallBead << "\npair_modify shift yes\n";
  auto diameter = [&](int type) {
    for (const auto& b : sp)
      if (type >= b.first_type && type < b.first_type + int(b.chain.size()))
        return b.chain[size_t(type - b.first_type)].d;
    return kWallBead;
  };
  for (int i = 1; i <= wall_type; ++i)
    for (int j = i; j <= wall_type; ++j) {
      const double sigma = 0.5 * (diameter(i) + diameter(j));
      in << "pair_coeff " << i << " " << j << " " << (i == wall_type && j == wall_type ? 0.0 : eps)
         << " " << sigma << " " << kWca * sigma << "\n";
    }
  // LAMMPS' default neighbour delay (10 steps in Debian's 29 Sep 2021) lets a
  // list go stale between checks; bench/peer rebuilds whenever needed.
  in << "\ngroup wall type " << wall_type << "\ngroup rods subtract all wall\n"
     << "neighbor 0.3 bin\nneigh_modify delay 0 every 1 check yes\n"
     << "neigh_modify exclude molecule/intra all exclude type " << wall_type << " " << wall_type
     << "\n"
     << "comm_modify cutoff " << max_len + 2.0 << "\n"
     << "compute axis rods property/atom mux muy  # the rod axis, turned with the body\n\n";
  for (size_t s = 0; s < sp.size(); ++s) {
    const Species& spec = sim.species()[s];
    const std::string n = spec.def.name;
    const double temp = sp[s].rot_diff * sp[s].inertia / td;
    in << "# species " << n << ": v = " << units::to_cm(sp[s].v)
       << " cm/s, D_r = " << sp[s].rot_diff << " 1/s, bath adds D_t = " << temp * td / sp[s].mass
       << " mm^2/s\n"
       << "# species " << n << " centre: " << -sp[s].chain.front().x
       << " mm from its first bead toward its last (abrods' rod position)\n"
       << "group rods_" << n << " type " << sp[s].first_type << ":"
       << sp[s].first_type + int(sp[s].chain.size()) - 1 << "\n";
    if (sp[s].v > 0)
      in << "variable fx_" << n << " atom " << sp[s].v / td << "*mass*c_axis[1]\n"
         << "variable fy_" << n << " atom " << sp[s].v / td << "*mass*c_axis[2]\n"
         << "fix drive_" << n << " rods_" << n << " addforce v_fx_" << n << " v_fy_" << n
         << " 0.0\n";
    // bodyforces early: the body's force and torque are summed in post_force,
    // so that enforce2d, defined after, zeroes the torque about in-plane axes
    // before the step integrates it. Summed late (the default), that torque,
    // from the rounding-sized z of a bead times its in-plane force, turns the
    // rod out of the plane, which tilts it further: the tilt grows
    // exponentially, rods shrink in projection after ~70 s and LAMMPS
    // crashes once beads reach the z boundary.
    in << "fix body_" << n << " rods_" << n << " rigid/small molecule langevin " << temp << " "
       << temp << " " << td << " ${seed}\n"
       << "fix_modify body_" << n << " bodyforces early\n\n";
  }
  in << "fix flat all enforce2d\n\n";
  std::string thermo_trap;
  if (const auto& trap = sim.trap()) {
    // The trap's triangle (apex, arm tips), for the thermo count and for tools.
    const auto tips = trap->tips();
    in << "# trap: apex " << trap->apex.x << " " << trap->apex.y << " tip " << tips[0].x << " "
       << tips[0].y << " tip " << tips[1].x << " " << tips[1].y << "\n";
    const Vec2d c[3] = {trap->apex, tips[0], tips[1]};
    double turn = cross(c[1] - c[0], c[2] - c[0]) > 0 ? 1.0 : -1.0;  // inward normal side
    for (int k = 0; k < 3; ++k) {
      const Vec2d a = c[k], b = c[(k + 1) % 3];
      const Vec2d t = b - a;
      in << "region trap_side" << k << " plane " << a.x << " " << a.y << " 0 " << -t.y * turn << " "
         << t.x * turn << " 0\n";
    }
    in << "region trap intersect 3 trap_side0 trap_side1 trap_side2\n"
       << "# rods' beads inside the trap's triangle, in rods\nvariable trap_rods equal 0";
    for (size_t s = 0; s < sp.size(); ++s)
      in << "+count(rods_" << sim.species()[s].def.name << ",trap)/" << sp[s].chain.size();
    in << "\n\n";
    thermo_trap = " v_trap_rods";
  }
  in << "timestep " << dt_lmp << "\n"
     << "thermo_style custom step time atoms pe" << thermo_trap
     << "\nthermo_modify lost error norm no\n"
     << "thermo " << std::max(1L, std::lround(sc.duration / dt_lmp / 20)) << "\n"
     << "dump traj all custom ${every} traj.lammpstrj id mol type x y z ix iy mux muy\n"
     << "dump_modify traj sort id\n\n"
     << "run ${steps}\n"
     << "write_dump all custom final.dump id mol type x y z ix iy mux muy modify sort id\n";
  deck.commit();
  return result;
}

}  // namespace abrods
