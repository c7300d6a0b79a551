#pragma once
// The cell-level parsing shared by the forcing CSV readers (displacement_series.cpp, inflow_series.cpp).
#include <string>
#include <vector>

namespace inundate::sim::forcing::csv {

// `text` without leading and trailing blanks (spaces, tabs, carriage returns).
std::string trim(const std::string& text);

// A finite number filling the whole (trimmed) cell; false otherwise.
bool parse_number(const std::string& cell, double& value);

// The comma-separated cells of a line; a trailing comma gives a last, empty cell.
std::vector<std::string> split_cells(const std::string& text);

}  // namespace inundate::sim::forcing::csv
