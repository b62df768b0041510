// The cells of one comma-separated line, for the threshold tables and the
// command line's comma lists alike.
#pragma once
#include <string>
#include <vector>

namespace abrods::theory {

// Cells trimmed of blanks and a trailing '\r'; empty cells are kept (a
// trailing comma gives a last, empty cell) so callers can refuse them.
std::vector<std::string> split_csv_cells(const std::string& line);

}  // namespace abrods::theory
