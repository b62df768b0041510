#include "render/png_render.h"

#include <cairo.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "atomic_file.h"
#include "sim.h"
#include "units.h"

namespace abrods {
namespace {

struct Rgb {
  double r, g, b;
};

// Okabe-Ito: distinguishable with the common colour-vision deficiencies.
const Rgb kSpecies[] = {{0.90, 0.62, 0.00}, {0.34, 0.71, 0.91}, {0.00, 0.62, 0.45},
                        {0.80, 0.47, 0.65}, {0.84, 0.37, 0.00}, {0.00, 0.45, 0.70},
                        {0.94, 0.89, 0.26}};

// A cyclic hue wheel, so that angles a and a + 2 pi get the same colour.
Rgb hue(double angle) {
  double h = std::fmod(angle / (2.0 * units::kPi), 1.0);
  if (h < 0) h += 1.0;
  const double s = 0.75, v = 0.92, c = v * s, x = c * (1 - std::fabs(std::fmod(h * 6, 2) - 1));
  const int k = int(h * 6) % 6;
  const double r[] = {c, x, 0, 0, x, c}, g[] = {x, c, c, x, 0, 0}, b[] = {0, 0, x, c, c, x};
  return {r[k] + v - c, g[k] + v - c, b[k] + v - c};
}

// World (internal units, y up) to pixels (y down), box at the top of the image.
struct View {
  double x0, y0, scale, top;
  void to_px(double x, double y, double& px, double& py) const {
    px = (x - x0) * scale;
    py = top - (y - y0) * scale;
  }
};

void polygon(cairo_t* cr, const View& v, const std::vector<Vec2d>& pts) {
  for (size_t k = 0; k < pts.size(); ++k) {
    double px, py;
    v.to_px(pts[k].x, pts[k].y, px, py);
    k ? cairo_line_to(cr, px, py) : cairo_move_to(cr, px, py);
  }
  cairo_close_path(cr);
}

void draw_static_geometry(cairo_t* cr, const View& v, const std::vector<StaticShape>& statics) {
  cairo_set_source_rgb(cr, 0.35, 0.35, 0.38);
  for (const StaticShape& s : statics) {
    polygon(cr, v, s.points);
    if (s.loop) {
      cairo_set_line_width(cr, 2.0);
      cairo_stroke(cr);
    } else {
      cairo_fill(cr);
    }
  }
}

void draw_trap_region(cairo_t* cr, const View& v, const TrapGeometry& t) {
  const auto [tip1, tip2] = t.tips();
  polygon(cr, v, {t.apex, tip2, tip1});
  cairo_set_source_rgba(cr, 0.2, 0.3, 0.9, 0.07);
  cairo_fill(cr);
}

void draw_rods(cairo_t* cr, const View& v, const Sim& sim, const PngStyle& style) {
  const Box& box = sim.box();
  const double line = std::max(0.6, 0.04 * units::to_internal(0.1) * v.scale);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  const Rods& rods = sim.rods();
  for (size_t i = 0; i < rods.size(); ++i) {
    const int species = rods.species[i];
    const Species& sp = sim.species()[size_t(species)];
    const Vec2d c = rods.position[i];
    // A periodic rod near an edge is also drawn where its images show.
    std::vector<Vec2d> shifts = {{0.0, 0.0}};
    if (box.periodic()) {
      const double m = sp.shape.radius;
      const double lx = box.size().x, ly = box.size().y;
      const int sx = c.x < m ? 1 : (c.x > lx - m ? -1 : 0);
      const int sy = c.y < m ? 1 : (c.y > ly - m ? -1 : 0);
      if (sx) shifts.push_back({sx * lx, 0.0});
      if (sy) shifts.push_back({0.0, sy * ly});
      if (sx && sy) shifts.push_back({sx * lx, sy * ly});
    }
    const Rgb col = style.color_by_orientation
                        ? hue(rods.angle[i])
                        : kSpecies[size_t(species) % (sizeof kSpecies / sizeof kSpecies[0])];
    for (const Vec2d& s : shifts) {
      for (const auto& piece : sp.shape.pieces) {
        std::vector<Vec2d> pts;
        pts.reserve(piece.size());
        for (const Vec2d& q : piece) pts.push_back(c + s + rotate(q, rods.angle[i]));
        polygon(cr, v, pts);
      }
      // Outline first, fill over it: the seams between pieces vanish and
      // what stays is the rod's outer outline. A rounded outline is its
      // polygon stroked with round joins, as wide as the rounding.
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.12);
      if (sp.shape.rounding > 0.0) {
        cairo_set_line_width(cr, 2.0 * sp.shape.rounding * v.scale + 2 * line);
        cairo_stroke_preserve(cr);
        cairo_set_source_rgb(cr, col.r, col.g, col.b);
        cairo_set_line_width(cr, 2.0 * sp.shape.rounding * v.scale);
        cairo_stroke_preserve(cr);
        cairo_fill(cr);
        continue;
      }
      cairo_set_line_width(cr, 2 * line);
      cairo_stroke_preserve(cr);
      cairo_set_source_rgb(cr, col.r, col.g, col.b);
      cairo_fill(cr);
    }
  }
}

// 1, 2 or 5 times a power of ten, near a fifth of the box width.
double nice_length_cm(double width_cm) {
  const double target = 0.2 * width_cm, p = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= target) return m * p;
  return p;
}

void draw_footer(cairo_t* cr, const View& v, const Sim& sim, const PngStyle& style, double width_cm,
                 int w, int h) {
  const double fs = std::max(10.0, 0.028 * w);
  const double base = h - 0.6 * fs;
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.12);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, fs);

  const double bar_cm = nice_length_cm(width_cm);
  const double bar_px = units::to_internal(bar_cm) * v.scale;
  cairo_rectangle(cr, fs, base - 0.55 * fs, bar_px, 0.3 * fs);
  cairo_fill(cr);
  char text[96];
  std::snprintf(text, sizeof text, "%g cm", bar_cm);
  cairo_move_to(cr, fs + bar_px + 0.5 * fs, base);
  cairo_show_text(cr, text);

  std::snprintf(text, sizeof text, "t = %.1f s   %zu rods", sim.time(), sim.rods().size());
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text, &ext);
  cairo_move_to(cr, w - fs - ext.x_advance, base);
  cairo_show_text(cr, text);

  // Legend in the middle: species swatches, or the hue of the four directions.
  double x = 0.30 * w;
  if (style.color_by_orientation) {
    const char* dirs[] = {"+x", "+y", "-x", "-y"};
    for (int k = 0; k < 4; ++k) {
      const Rgb c = hue(0.5 * units::kPi * k);
      cairo_set_source_rgb(cr, c.r, c.g, c.b);
      cairo_rectangle(cr, x, base - 0.75 * fs, 0.75 * fs, 0.75 * fs);
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.12);
      cairo_move_to(cr, x + fs, base);
      cairo_show_text(cr, dirs[k]);
      x += 2.6 * fs;
    }
    return;
  }
  for (size_t s = 0; s < sim.species().size(); ++s) {
    const Rgb c = kSpecies[s % (sizeof kSpecies / sizeof kSpecies[0])];
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_rectangle(cr, x, base - 0.75 * fs, 0.75 * fs, 0.75 * fs);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.12);
    cairo_move_to(cr, x + fs, base);
    cairo_show_text(cr, sim.species()[s].def.name.c_str());
    cairo_text_extents(cr, sim.species()[s].def.name.c_str(), &ext);
    x += 1.8 * fs + ext.x_advance;
  }
}

cairo_status_t write_chunk(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::ostream*>(closure);
  out->write(reinterpret_cast<const char*>(data), length);
  return *out ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

}  // namespace

void render_png(const Sim& sim, const PngStyle& style, const std::string& path) {
  const Box& box = sim.box();
  const double wx = box.size().x, wy = box.size().y;
  const int w = style.width;
  const double margin = 0.02 * w;
  const double scale = (w - 2 * margin) / wx;
  const int footer = int(std::lround(std::max(10.0, 0.028 * w) * 2.2));
  const int h = int(std::lround(wy * scale + 2 * margin)) + footer;
  // The left margin is a Cairo translation; the view maps the box from x = 0.
  const View v{box.lo().x, box.lo().y, scale, margin + wy * scale};
  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  cairo_t* cr = cairo_create(surf);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_save(cr);
  cairo_translate(cr, margin, 0);
  // The box's own outline: the inside is painted and clips what follows.
  polygon(cr, v, box.outline());
  cairo_set_source_rgb(cr, 0.97, 0.97, 0.95);
  cairo_fill_preserve(cr);
  cairo_clip(cr);
  if (sim.trap()) draw_trap_region(cr, v, *sim.trap());
  draw_rods(cr, v, sim, style);
  draw_static_geometry(cr, v, sim.statics());
  cairo_reset_clip(cr);
  if (box.periodic()) {
    // A periodic box is drawn dashed: its edge is a seam, not a wall (walls
    // are static geometry, drawn above).
    polygon(cr, v, box.outline());
    cairo_set_source_rgb(cr, 0.35, 0.35, 0.38);
    cairo_set_line_width(cr, box.periodic() ? 1.0 : 3.0);
    const double dash[] = {6.0, 4.0};
    if (box.periodic()) cairo_set_dash(cr, dash, 2, 0);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  cairo_restore(cr);
  draw_footer(cr, v, sim, style, units::to_cm(wx), w, h);
  cairo_destroy(cr);

  AtomicFile file(path);
  const cairo_status_t st = cairo_surface_write_to_png_stream(surf, write_chunk, &file.out());
  cairo_surface_destroy(surf);
  if (st != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path + ": cannot write the PNG (" + cairo_status_to_string(st) + ")");
  file.commit();
}

}  // namespace abrods
