// Edit distance and "did you mean" suggestions used by case-file and registry errors.
#include <gtest/gtest.h>

#include "core/ClosestMatch.hpp"

namespace oversea {
namespace {

TEST(EditDistance, IsZeroForEqualWordsAndLengthAgainstEmpty) {
  EXPECT_EQ(edit_distance("radius", "radius"), 0u);
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("abcd", ""), 4u);
}

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("n_radial", "n_radal"), 1u);  // deletion
  EXPECT_EQ(edit_distance("dt", "dtt"), 1u);            // insertion
  EXPECT_EQ(edit_distance("upwind", "upwinf"), 1u);     // substitution
  EXPECT_EQ(edit_distance("sitting", "kitten"), 3u);    // symmetric
}

TEST(EditDistance, AdjacentSwapIsOneEdit) {
  EXPECT_EQ(edit_distance("raduis", "radius"), 1u);
  EXPECT_EQ(edit_distance("ab", "ba"), 1u);
  // Optimal string alignment: a swapped pair is not edited again, so "ca" →
  // "abc" costs 3 (full Damerau-Levenshtein would give 2).
  EXPECT_EQ(edit_distance("ca", "abc"), 3u);
}

TEST(ClosestMatch, FindsTheIntendedName) {
  const std::vector<std::string> generators = {"cartesian", "cubed-sphere", "body-of-revolution"};
  EXPECT_EQ(closest_match("cubed-sphre", generators), "cubed-sphere");
  EXPECT_EQ(closest_match("cartesain", generators), "cartesian");
}

TEST(ClosestMatch, RejectsWordsThatAreNotTypos) {
  EXPECT_EQ(closest_match("velocity", {"radius", "origin"}), std::nullopt);
  EXPECT_EQ(closest_match("anything", {}), std::nullopt);
}

TEST(ClosestMatch, AllowsTwoEditsForShortWordsAndAThirdOfLongOnes) {
  // Short word: the limit is 2.
  EXPECT_EQ(closest_match("dx", {"dt"}), "dt");
  EXPECT_EQ(closest_match("ab", {"xyz"}), std::nullopt);  // distance 3
  // 12 letters: the limit is 4.
  EXPECT_EQ(closest_match("abcdefghijkl", {"abcdefghWXYZ"}), "abcdefghWXYZ");
  EXPECT_EQ(closest_match("abcdefghijkl", {"abcdefgVWXYZ"}), std::nullopt);
}

TEST(ClosestMatch, TiesGoToTheEarlierCandidate) {
  EXPECT_EQ(closest_match("bat", {"cat", "hat"}), "cat");
  EXPECT_EQ(closest_match("bat", {"hat", "cat"}), "hat");
}

TEST(DidYouMean, AsksOnlyWhenACandidateIsClose) {
  EXPECT_EQ(did_you_mean("raduis", {"n_radial", "radius"}, "valid keys"),
            "; did you mean 'radius'? valid keys: n_radial, radius");
  EXPECT_EQ(did_you_mean("zzzzzz", {"n_radial", "radius"}), "; valid: n_radial, radius");
}

}  // namespace
}  // namespace oversea
