#include "sarnwalk/common/names.h"

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "support/user_error.h"

namespace sarnwalk {
namespace {

struct Entry {
  std::string_view name;
  int value;
};

TEST(Names, JoinsStringsAndEntriesInOrder) {
  const std::array<std::string_view, 3> names = {"none", "gap", "climb"};
  EXPECT_EQ(JoinNames(names), "none, gap, climb");
  const std::vector<Entry> entries = {{"sarn", 1}, {"adaptive-neuron", 2}};
  EXPECT_EQ(JoinNames(entries), "sarn, adaptive-neuron");
  EXPECT_EQ(JoinNames(std::vector<std::string>{}), "");
}

TEST(Names, FindsTheEntryByName) {
  const std::vector<Entry> entries = {{"sarn", 1}, {"adaptive-neuron", 2}};
  EXPECT_EQ(FindByName(entries, "adaptive-neuron", "forward model").value, 2);
  const std::array<std::string_view, 3> names = {"none", "gap", "climb"};
  EXPECT_EQ(IndexOfName(names, "climb", "backbone mode"), 2);
}

TEST(Names, AnUnknownNameListsTheValidOnes) {
  const std::array<std::string_view, 3> names = {"none", "gap", "climb"};
  EXPECT_EQ(testing::ErrorOf([&] { IndexOfName(names, "jump", "backbone mode"); }),
            "unknown backbone mode 'jump'; valid: none, gap, climb");
}

}  // namespace
}  // namespace sarnwalk
