// The progress line itself (cli/progress_line.h): done/total with an ETA where the stage's total is known,
// the count alone (no total, no ETA) where it is kUnknownTotal, and a stage's last redraw always shown.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "progress_line.h"

namespace {

std::string last_redraw(const std::string& text) {
  const size_t at = text.rfind('\r');
  return at == std::string::npos ? text : text.substr(at + 1);
}

TEST(ProgressLine, AKnownTotalShowsDoneOfTotalAndAnEta) {
  std::ostringstream os;
  seahop::ProgressLine line(os, true);
  line.update("rays", 1, 4);
  const std::string shown = last_redraw(os.str());
  EXPECT_EQ(shown.rfind("rays 1/4  elapsed ", 0), 0u) << shown;
  EXPECT_NE(shown.find("ETA "), std::string::npos) << shown;
  EXPECT_EQ(shown.find("ETA ?"), std::string::npos) << shown;  // one done: a rate to draw it from
}

TEST(ProgressLine, AnUnknownTotalShowsTheCountAndNoEta) {
  std::ostringstream os;
  seahop::ProgressLine line(os, true);
  line.update("fit", 3, seahop::kUnknownTotal);
  std::string shown = last_redraw(os.str());
  EXPECT_EQ(shown.rfind("fit 3  elapsed ", 0), 0u) << shown;
  EXPECT_EQ(shown.find("ETA"), std::string::npos) << shown;
  EXPECT_EQ(shown.find('/'), std::string::npos) << shown;
  // Once the total is known (the solver has converged) the same stage shows it, its last redraw at once.
  line.update("fit", 7, 7);
  shown = last_redraw(os.str());
  EXPECT_EQ(shown.rfind("fit 7/7  elapsed ", 0), 0u) << shown;
}

TEST(ProgressLine, DisabledDrawsNothing) {
  std::ostringstream os;
  {
    seahop::ProgressLine line(os, false);
    line.update("fit", 3, seahop::kUnknownTotal);
    line.update("rays", 1, 4);
  }
  EXPECT_EQ(os.str(), "");
}

}  // namespace
