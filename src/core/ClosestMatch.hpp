#pragma once
// "Did you mean …?" for user-facing names: case-file keys, registry names,
// command-line options. Small and dependency-free so every module can use it.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace oversea {

/// Edit distance between `a` and `b` counting insertions, deletions,
/// substitutions and swaps of two adjacent characters as one edit each
/// (optimal string alignment), so the common typo "raduis" is one edit from
/// "radius". Case-sensitive; O(|a|·|b|) time, O(|b|) memory.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word` by edit_distance, if it is close enough to
/// be a plausible typo: distance ≤ max(2, word.size() / 3). Ties go to the
/// earlier candidate, so callers control the preference by ordering.
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates);

/// The tail of an "unknown name" message: "; did you mean 'radius'? valid keys:
/// n_radial, radius" (the question only if closest_match finds a candidate).
/// `label` names the list, e.g. "valid" or "valid keys".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates,
                         std::string_view label = "valid");

}  // namespace oversea
