#include "cli/progress.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace kiosk::cli {
namespace {

std::string drawn(bool active) {
  char* buf = nullptr;
  std::size_t size = 0;
  std::FILE* f = open_memstream(&buf, &size);
  {
    Progress p("mgc", f, active);
    p.step("distances");
    for (long i = 1; i <= 10; ++i) p.update(i, 10);
  }
  std::fclose(f);
  std::string text(buf, size);
  std::free(buf);
  return text;
}

TEST(Progress, QuietWhenNotATerminal) { EXPECT_EQ(drawn(false), ""); }

TEST(Progress, OneLineRedrawnInPlaceEndingWithTheLastStep) {
  const std::string text = drawn(true);
  EXPECT_NE(text.find("\rmgc: distances"), std::string::npos);
  EXPECT_NE(text.find("\rmgc: 10/10 (100 %)"), std::string::npos);  // the last step always drawn
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.find('\n'), text.size() - 1);  // a single line
}

TEST(Progress, StderrInATestIsNoTerminal) {
  // ctest runs with stderr to a pipe: the programs' progress stays off there.
  EXPECT_EQ(Progress("x").active(), is_terminal(stderr));
}

}  // namespace
}  // namespace kiosk::cli
