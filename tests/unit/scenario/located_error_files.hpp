#pragma once
// Every file of a folder of good inputs loads. Every file of a folder of bad inputs is rejected
// with a ConfigError naming that file, the hand-counted line (first comment line "# line N") and
// the key (second comment line
// "# key K"); files without the first comment are helpers (named by the bad ones) and skipped.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "components/common/config/config_error.hpp"

namespace leanguard::testing {

// `load` reads one file (and throws); returns how many bad files were checked.
template <typename Load>
int expect_located_errors(const std::string& folder, Load load) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    if (e.path().extension() != ".yaml") continue;
    std::ifstream in(e.path());
    std::string line_comment, key_comment;
    std::getline(in, line_comment);
    std::getline(in, key_comment);
    if (line_comment.rfind("# line ", 0) != 0) continue;
    ++count;
    const int line = std::stoi(line_comment.substr(7));
    const std::string key = key_comment.size() > 6 ? key_comment.substr(6) : "";
    const std::string path = e.path().string();
    try {
      load(path);
      ADD_FAILURE() << path << " was accepted";
    } catch (const config::ConfigError& error) {
      EXPECT_NE(error.file().find(std::string(e.path().stem())), std::string::npos)
          << path << ": " << error.what();
      EXPECT_EQ(error.line(), line) << path << ": " << error.what();
      EXPECT_EQ(error.key(), key) << path << ": " << error.what();
    }
  }
  return count;
}

// `load` reads one good file (a shipped one, and must not throw); returns how many of the
// folder's .yaml files were loaded, so that an empty or moved folder cannot pass as "all load".
template <typename Load>
int expect_all_load(const std::string& folder, Load load) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    if (e.path().extension() != ".yaml") continue;
    ++count;
    EXPECT_NO_THROW(load(e.path().string())) << e.path();
  }
  EXPECT_GT(count, 0) << "no .yaml file in " << folder;
  return count;
}

}  // namespace leanguard::testing
