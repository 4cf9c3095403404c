// The one mapping of names to output file names (hamr/core/file_names.hpp)
// and the refusal of two names that share one output file.

#include "hamr/core/file_names.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>

#include "hamr/core/error.hpp"
#include "hostile_names.hpp"

namespace hamr {
namespace {

std::string part(const std::string& name) { return file_name_part(name, "m.yaml", "cases.x"); }

TEST(FileNamePart, KeepsPortableNamesAndSpellsTheStar) {
  EXPECT_EQ(part("fault_free"), "fault_free");
  EXPECT_EQ(part("Nominal"), "Nominal");
  EXPECT_EQ(part("A*2"), "Astar2");
  EXPECT_EQ(part("B*"), "Bstar");
  EXPECT_EQ(part("octo-x8"), "octo-x8");
}

TEST(FileNamePart, EveryOtherByteBecomesAnUnderscore) {
  EXPECT_EQ(part("a b"), "a_b");
  EXPECT_EQ(part("a.b"), "a_b");
  EXPECT_EQ(part("a/b"), "a_b");
  EXPECT_EQ(part("../../etc/x"), "______etc_x");
  EXPECT_EQ(part(".."), "__");
  EXPECT_EQ(part("-Tpng"), "_Tpng");
  EXPECT_EQ(part(std::string("a\0b", 3)), "a_b");
  EXPECT_EQ(part("r\xc3\xa9"), "r__");
}

TEST(FileNamePart, EveryHostileNameGivesAPortableFileName) {
  const std::regex portable("[A-Za-z0-9_][A-Za-z0-9_-]*");
  for (const auto& h : test::hostile_names("/tmp/CANARY")) {
    const std::string p = part(h.text);
    EXPECT_TRUE(std::regex_match(p, portable)) << h.label << ": " << p;
    EXPECT_LE(p.size(), kMaxFileNamePart) << h.label;
  }
}

TEST(FileNamePart, EmptyAndOverlongNamesAreBadInput) {
  try {
    (void)part("");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "m.yaml: cases.x: an empty name cannot name an output file");
  }
  EXPECT_EQ(part(std::string(kMaxFileNamePart, 'n')).size(), kMaxFileNamePart);
  EXPECT_THROW((void)part(std::string(kMaxFileNamePart + 1, 'n')), InputError);
  EXPECT_THROW((void)part(std::string(kMaxFileNamePart / 4 + 1, '*')), InputError);  // "star" each
}

TEST(UniqueFileNames, RefusesASecondOwnerNamingBoth) {
  UniqueFileNames names("m.yaml");
  names.claim("runs/s_Astar.csv", "scenarios.s.cases[0]", "scenario 's', case 'A*'");
  names.claim("runs/s_B.csv", "scenarios.s.cases[1]", "scenario 's', case 'B'");
  try {
    names.claim("runs/s_Astar.csv", "scenarios.s.cases[2]", "scenario 's', case 'Astar'");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "m.yaml: scenarios.s.cases[2]: scenario 's', case 'Astar' and scenario 's', case 'A*' map to the same "
              "output file runs/s_Astar.csv; rename one of them");
  }
  // Equal up to case: one file on a case-insensitive file system.
  try {
    names.claim("runs/s_b.csv", "scenarios.s.cases[3]", "scenario 's', case 'b'");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(runs/s_B.csv on a case-insensitive file system)"), std::string::npos)
        << e.what();
  }
}

TEST(UniqueFileNames, TheNamesOfTheIssueCollide) {
  // Robot names "a b", "a.b", "a/b"; cases "A*" and "Astar".
  for (const auto& group : std::vector<std::vector<std::string>>{{"a b", "a.b", "a/b"}, {"A*", "Astar"}}) {
    std::set<std::string> parts;
    for (const auto& n : group) parts.insert(part(n));
    EXPECT_EQ(parts.size(), 1u) << group.front();
  }
}

}  // namespace
}  // namespace hamr
