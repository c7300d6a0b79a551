#pragma once
// "Did you mean ...?" help for misspelt keys, node types and choices.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace inundate::scenarios {

// Levenshtein distance, ignoring ASCII case.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate that `word` is plausibly a misspelling or abbreviation of, if any.
std::optional<std::string> closest_match(std::string_view word, const std::vector<std::string>& candidates);

// "did you mean 'cfl'?" when a candidate is close, else "<label>: a, b, c".
std::string did_you_mean_or_list(std::string_view word, const std::vector<std::string>& candidates,
                                 std::string_view label);

std::string join(const std::vector<std::string>& words, std::string_view separator = ", ");

}  // namespace inundate::scenarios
