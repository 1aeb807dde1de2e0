// Tests plugin/src/core/nearest_name.cpp: edit distances, and which known name is suggested.
#include "castor/core/nearest_name.hpp"

#include <gtest/gtest.h>

using castor::editDistance;
using castor::nearestName;

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(editDistance("", ""), 0u);
  EXPECT_EQ(editDistance("frequency", "frequency"), 0u);
  EXPECT_EQ(editDistance("frequncy", "frequency"), 1u);  // one insertion
  EXPECT_EQ(editDistance("frequency", "frequncy"), 1u);  // one deletion
  EXPECT_EQ(editDistance("left_hip", "left_hop"), 1u);   // one substitution
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("abc", ""), 3u);
}

TEST(NearestName, SuggestsTheNearestKnownNameWithinTheLimit) {
  const std::vector<std::string> joints{"left_hip", "left_knee", "right_hip", "right_knee"};
  EXPECT_EQ(nearestName("left_hipp", joints, 3), "left_hip");
  EXPECT_EQ(nearestName("rigth_knee", joints, 3), "right_knee");
  EXPECT_EQ(nearestName("left_hip", joints, 0), "left_hip");  // an exact match is distance 0
  EXPECT_FALSE(nearestName("tail", joints, 3).has_value());   // nothing is near enough
  EXPECT_FALSE(nearestName("left_hip", {}, 3).has_value());
}

TEST(NearestName, TheLimitIsInclusive) {
  EXPECT_EQ(nearestName("abcd", {"wxyz"}, 4), "wxyz");
  EXPECT_FALSE(nearestName("abcd", {"wxyz"}, 3).has_value());
}

TEST(NearestName, OfEquallyNearNamesTheFirstIsSuggested) {
  EXPECT_EQ(nearestName("cat", {"bat", "cut", "car"}, 3), "bat");
  EXPECT_EQ(nearestName("cat", {"cut", "bat"}, 3), "cut");
}
