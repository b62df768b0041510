// What a subcommand prints: named scalars and at most one table, rendered as text, CSV or JSON.
// Non-finite numbers are never printed: they render as "-" (text), "" (CSV) or null (JSON).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace abrods::theory {

enum class Format { kText, kCsv, kJson };

struct Scalar {
  std::string key;
  double value = 0;
  std::string unit;
  std::string text;  // if set, printed instead of value (strings like an outcome name)
  int digits = 6;    // significant digits in text output
  bool is_text() const { return !text.empty(); }
};

struct Report {
  std::string title;
  std::vector<Scalar> scalars;
  std::vector<std::string> notes;  // text format only: one explanatory line each
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  void add(const std::string& key, double v, const std::string& unit = "", int digits = 6);
  void add_text(const std::string& key, const std::string& text);
};

// CSV: the table (header + rows) if there is one, else one header line of scalar keys and one
// row of values, so every CSV has exactly one header line.
void render(const Report& r, Format f, std::ostream& out);

}  // namespace abrods::theory
