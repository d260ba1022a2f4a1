#pragma once
// Where tests write: a folder of this build tree (PFDRIVE_TEST_OUT, build/tests/out), never a fixed name
// in the shared /tmp, where another user's or another checkout's run of the same test may have left a
// folder this one cannot clear.
#include <filesystem>
#include <string>

namespace pfdrive::test {

inline const std::filesystem::path kTestOut = PFDRIVE_TEST_OUT;

// A path `name` in the tests' folder, with nothing there.
inline std::filesystem::path freshPath(const std::string& name) {
  std::filesystem::create_directories(kTestOut);
  const auto path = kTestOut / name;
  std::filesystem::remove_all(path);
  return path;
}

// A fresh, empty directory `name` for one test's outputs.
inline std::filesystem::path freshDir(const std::string& name) {
  const auto dir = freshPath(name);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace pfdrive::test
