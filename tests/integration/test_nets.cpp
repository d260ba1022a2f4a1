// The committed nets are what netconvert makes from their plain-XML sources.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>

#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

// The net without netconvert's leading comment (it holds the date and the absolute input paths).
std::string netBody(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string text(std::istreambuf_iterator<char>(in), {});
  const auto start = text.find("<!--");
  const auto end = text.find("-->", start);
  if (start != std::string::npos && end != std::string::npos) text.erase(start, end + 3 - start);
  return text;
}

TEST(Nets, CommittedNetsMatchTheirSources) {
  const auto dir = freshDir("nets");
  const std::string cmd = (kSourceRoot / "sumo_nets/build_nets.sh").string() + " " + dir.string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSourceRoot / "sumo_nets")) {
    const std::string name = entry.path().filename().string();
    if (name.size() < 8 || name.substr(name.size() - 8) != ".net.xml") continue;
    ASSERT_TRUE(std::filesystem::exists(dir / name)) << name;
    EXPECT_EQ(netBody(entry.path()), netBody(dir / name)) << name << " differs from its sources: run "
                                                          << "`cmake --build build --target nets`";
    ++compared;
  }
  EXPECT_GE(compared, 2);
}

}  // namespace
}  // namespace pfdrive::test
