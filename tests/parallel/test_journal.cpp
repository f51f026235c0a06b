// The journal: whole lines read back on resume (the first of each task), a torn last line dropped and cut off
// before the next append, another run's journal refused, nothing overwritten without resume, and a path that
// is a directory named as such.
#include <sys/stat.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "seahop/base/errors.h"
#include "seahop/parallel/journal.h"

namespace seahop::parallel {
namespace {

struct Square {
  int index = -1;
  double value = 0;
};

struct SquareCodec {
  using Result = Square;
  static nlohmann::json to_json(const Square& s) { return {{"index", s.index}, {"value", s.value}}; }
  static Square from_json(const nlohmann::json& j) { return {j.at("index").get<int>(), j.at("value").get<double>()}; }
  static int index(const Square& s) { return s.index; }
};

std::string fresh_journal_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "seahop_journal_" + name;
  std::system(("rm -rf " + d + " && mkdir -p " + d).c_str());
  return d;
}

std::string slurp_journal(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

using J = Journal<SquareCodec>;
const nlohmann::json kHeader = {{"journal", "squares"}};

TEST(Journal, ResumeReadsWholeLinesDropsATornOneAndRefusesAnotherRun) {
  const std::string path = fresh_journal_dir("resume") + "/journal.jsonl";
  {
    J j(path, kHeader, "identity", "run-a", 4, false);
    EXPECT_TRUE(j.done().empty());
    j.append({2, 4.0});
    j.append({0, 0.0});
    j.append({2, 4.5});  // a late duplicate: the first line of a task counts
  }
  std::ofstream(path, std::ios::app) << "{\"index\":1,\"val";  // killed while writing
  EXPECT_THROW(J(path, kHeader, "identity", "run-a", 4, false), InputError);  // nothing overwritten
  {
    J j(path, kHeader, "identity", "run-a", 4, true);
    ASSERT_EQ(j.done().size(), 2u);
    EXPECT_EQ(j.done()[0].index, 2);
    EXPECT_EQ(j.done()[0].value, 4.0);
    EXPECT_EQ(j.done()[1].index, 0);
    EXPECT_EQ(j.file().done_indices(), (std::vector<int>{2, 0}));
    j.append({1, 1.0});
  }
  {
    J j(path, kHeader, "identity", "run-a", 4, true);
    EXPECT_EQ(j.done().size(), 3u);  // the torn line was cut before the new one was appended
  }
  const std::string text = slurp_journal(path);
  EXPECT_EQ(text.find("\"val\n"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(text.substr(0, text.find('\n'))), (nlohmann::json{{"journal", "squares"}, {"identity", "run-a"}}));
  EXPECT_THROW(J(path, kHeader, "identity", "run-b", 4, true), InputError);
  EXPECT_THROW(J(path, kHeader, "identity", "run-a", 2, true), InputError);  // index 2 out of range for 2 tasks
}

TEST(Journal, DamagedLinesNameTheFileAndLine) {
  const std::string path = fresh_journal_dir("damaged") + "/journal.jsonl";
  { J j(path, kHeader, "identity", "run", 3, false); }
  std::ofstream(path, std::ios::app) << "{\"index\":0}\n";  // not a result
  try {
    J j(path, kHeader, "identity", "run", 3, true);
    ADD_FAILURE() << "accepted a line that is not a result";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2: not a task result"), std::string::npos) << e.what();
  }
}

TEST(Journal, APathThatIsADirectoryIsNamed) {
  const std::string path = fresh_journal_dir("dir") + "/journal.jsonl";
  ::mkdir(path.c_str(), 0755);
  for (bool resume : {true, false}) {
    try {
      J j(path, kHeader, "identity", "run", 3, resume);
      ADD_FAILURE() << "opened a directory as a journal";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), path + ": expected the journal file here, found a directory");
    }
  }
}

}  // namespace
}  // namespace seahop::parallel
