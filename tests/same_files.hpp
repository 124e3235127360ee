#pragma once
// The files of two experiment directories, compared name by name and byte by byte.
#include <gtest/gtest.h>

#include <string>

#include "cli_process.hpp"

namespace cli {

inline void expectSameFiles(const std::string& a, const std::string& b) {
  const auto fa = filesOf(a), fb = filesOf(b);
  ASSERT_FALSE(fa.empty());
  ASSERT_EQ(fa.size(), fb.size());
  for (const auto& [name, bytes] : fa) {
    ASSERT_TRUE(fb.count(name)) << name << " missing";
    EXPECT_TRUE(bytes == fb.at(name)) << name << " differs";
  }
}

}  // namespace cli
