#include "suggestions.hpp"

#include <algorithm>
#include <cctype>
#include <numeric>

namespace inundate::scenarios {

namespace {

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

bool starts_with_ignoring_case(std::string_view text, std::string_view prefix) {
  if (prefix.size() > text.size()) return false;
  return std::equal(prefix.begin(), prefix.end(), text.begin(), [](char a, char b) { return lower(a) == lower(b); });
}

// Close enough to be a typo: a couple of edits for short words, a third of the letters for long ones,
// but never so many edits that a completely different short word would qualify.
bool is_plausible_typo(std::string_view word, std::string_view candidate, std::size_t distance) {
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  return distance <= limit && distance < word.size() && distance < candidate.size();
}

bool is_abbreviation(std::string_view word, std::string_view candidate) {
  return word.size() >= 3 && starts_with_ignoring_case(candidate, word);
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> previous(b.size() + 1);
  std::vector<std::size_t> current(b.size() + 1);
  std::iota(previous.begin(), previous.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = previous[j - 1] + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::optional<std::string> closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const std::string& candidate : candidates) {
    const std::size_t distance = edit_distance(word, candidate);
    if (!is_plausible_typo(word, candidate, distance) && !is_abbreviation(word, candidate)) continue;
    if (!best || distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

std::string did_you_mean_or_list(std::string_view word, const std::vector<std::string>& candidates,
                                 std::string_view label) {
  if (const auto match = closest_match(word, candidates)) return "did you mean '" + *match + "'?";
  return std::string(label) + ": " + join(candidates);
}

std::string join(const std::vector<std::string>& words, std::string_view separator) {
  std::string joined;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) joined += separator;
    joined += words[i];
  }
  return joined;
}

}  // namespace inundate::scenarios
