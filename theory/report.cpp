#include "report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

namespace abrods::theory {

void Report::add(const std::string& key, double v, const std::string& unit, int digits) {
  scalars.push_back({key, v, unit, "", digits});
}

void Report::add_text(const std::string& key, const std::string& text) {
  scalars.push_back({key, 0, "", text, 6});
}

namespace {

std::string num(double v, int digits) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

std::string json_num(double v) { return std::isfinite(v) ? num(v, 12) : "null"; }

void render_text(const Report& r, std::ostream& out) {
  if (!r.title.empty()) out << r.title << "\n";
  size_t width = 0;
  for (const auto& s : r.scalars) width = std::max(width, s.key.size());
  for (const auto& s : r.scalars) {
    out << "  " << s.key << std::string(width - s.key.size(), ' ') << " = ";
    if (s.is_text())
      out << s.text;
    else {
      const std::string v = num(s.value, s.digits);
      out << (v.empty() ? "-" : v);
      if (!s.unit.empty()) out << " " << s.unit;
    }
    out << "\n";
  }
  for (const auto& n : r.notes) out << "  " << n << "\n";
  if (r.columns.empty()) return;
  out << "\n";
  std::vector<size_t> w;
  for (const auto& c : r.columns) w.push_back(std::max<size_t>(c.size(), 13));
  for (size_t j = 0; j < r.columns.size(); ++j)
    out << std::string(w[j] - r.columns[j].size() + 1, ' ') << r.columns[j];
  out << "\n";
  for (const auto& row : r.rows) {
    for (size_t j = 0; j < row.size(); ++j) {
      std::string v = num(row[j], 7);
      if (v.empty()) v = "-";
      out << std::string(w[j] - v.size() + 1, ' ') << v;
    }
    out << "\n";
  }
}

void render_csv(const Report& r, std::ostream& out) {
  auto line = [&out](const std::vector<std::string>& cells) {
    for (size_t j = 0; j < cells.size(); ++j) out << (j ? "," : "") << cells[j];
    out << "\n";
  };
  if (!r.columns.empty()) {
    line(r.columns);
    for (const auto& row : r.rows) {
      std::vector<std::string> cells;
      cells.reserve(row.size());
      for (double v : row) cells.push_back(num(v, 12));
      line(cells);
    }
    return;
  }
  std::vector<std::string> keys, values;
  for (const auto& s : r.scalars) {
    keys.push_back(s.key);
    values.push_back(s.is_text() ? s.text : num(s.value, 12));
  }
  line(keys);
  line(values);
}

void render_json(const Report& r, std::ostream& out) {
  out << "{";
  bool first = true;
  auto sep = [&] {
    out << (first ? "\n  " : ",\n  ");
    first = false;
  };
  if (!r.title.empty()) {
    sep();
    out << "\"title\": " << json_string(r.title);
  }
  for (const auto& s : r.scalars) {
    sep();
    out << json_string(s.key) << ": " << (s.is_text() ? json_string(s.text) : json_num(s.value));
  }
  if (!r.scalars.empty()) {
    sep();
    out << "\"units\": {";
    bool f = true;
    for (const auto& s : r.scalars)
      if (!s.unit.empty()) {
        out << (f ? "" : ", ") << json_string(s.key) << ": " << json_string(s.unit);
        f = false;
      }
    out << "}";
  }
  if (!r.columns.empty()) {
    sep();
    out << "\"columns\": [";
    for (size_t j = 0; j < r.columns.size(); ++j)
      out << (j ? ", " : "") << json_string(r.columns[j]);
    out << "],\n  \"rows\": [";
    for (size_t i = 0; i < r.rows.size(); ++i) {
      out << (i ? ",\n    [" : "\n    [");
      for (size_t j = 0; j < r.rows[i].size(); ++j)
        out << (j ? ", " : "") << json_num(r.rows[i][j]);
      out << "]";
    }
    out << "\n  ]";
  }
  out << "\n}\n";
}

}  // namespace

void render(const Report& r, Format f, std::ostream& out) {
  switch (f) {
    case Format::kText:
      render_text(r, out);
      break;
    case Format::kCsv:
      render_csv(r, out);
      break;
    case Format::kJson:
      render_json(r, out);
      break;
  }
}

}  // namespace abrods::theory
