#include "leggen/run/folder_lock.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "leggen/run/evolution_run.h"
#include "test_support.h"
#include "tiny_run.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;
using testing::FreshDir;
using testing::freshDir;
using ::testing::HasSubstr;

std::string hostName() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

TEST(FolderLockTest, ASecondWriterIsRefusedNamingTheHolder) {
  const std::string dir = freshDir("lock_second", FreshDir::Empty);
  {
    const FolderLock first(dir);
    EXPECT_TRUE(fs::exists(fs::path(dir) / kFolderLockNote));
    const std::string message = testing::inputErrorOf([&] { FolderLock second(dir); });
    EXPECT_THAT(message, HasSubstr(dir + ": in use by process " + std::to_string(getpid()) + " on " +
                                   hostName() + " since 20"));
    EXPECT_THAT(message, HasSubstr("one writer at a time"));
  }
  // Released: the note is gone and the folder can be held again.
  EXPECT_FALSE(fs::exists(fs::path(dir) / kFolderLockNote));
  const FolderLock again(dir);
}

TEST(FolderLockTest, TheNoteOfAHolderThatIsGoneDoesNotHoldTheFolder) {
  const std::string dir = freshDir("lock_stale", FreshDir::Empty);
  std::ofstream(fs::path(dir) / kFolderLockNote) << R"({"pid": 999999999, "host": "gone", "since": "x"})";
  const FolderLock lock(dir);  // the kernel's lock is free: the note is replaced
  const std::string note = testing::readFile(fs::path(dir) / kFolderLockNote);
  EXPECT_THAT(note, HasSubstr("\"pid\":" + std::to_string(getpid())));
}

// A holder killed with SIGKILL leaves its note behind but not its lock.
TEST(FolderLockTest, AnotherProcessHoldsTheFolderUntilItDies) {
  const std::string dir = freshDir("lock_other", FreshDir::Empty);
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      const FolderLock lock(dir);
      const char byte = 1;
      if (write(ready[1], &byte, 1) != 1) _exit(3);
      pause();
    } catch (...) {
    }
    _exit(2);
  }
  char byte = 0;
  ASSERT_EQ(read(ready[0], &byte, 1), 1);
  EXPECT_THAT(testing::inputErrorOf([&] { FolderLock mine(dir); }),
              HasSubstr("in use by process " + std::to_string(child) + " on "));
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_TRUE(fs::exists(fs::path(dir) / kFolderLockNote));
  const FolderLock mine(dir);
  close(ready[0]);
  close(ready[1]);
}

// Two runs on one folder: the second create, or an open while the first runs, is refused and
// writes nothing.
TEST(FolderLockTest, ARunHoldsItsFolder) {
  const std::string dir = freshDir("lock_run", FreshDir::Empty) + "/run";
  const RunConfig config = testing::tinyRunConfig("robots/tetra_l2j.json", 4, 1, 2);
  std::unique_ptr<EvolutionRun> first = EvolutionRun::create(dir, config);
  const std::uintmax_t before = fs::file_size(fs::path(dir) / run_files::kCheckpoint);
  EXPECT_THAT(testing::inputErrorOf([&] { EvolutionRun::create(dir, config); }),
              HasSubstr("in use by process"));
  EXPECT_THAT(testing::inputErrorOf([&] { EvolutionRun::open(dir); }), HasSubstr("in use by process"));
  EXPECT_EQ(fs::file_size(fs::path(dir) / run_files::kCheckpoint), before);
  first.reset();
  EXPECT_FALSE(fs::exists(fs::path(dir) / kFolderLockNote));
  EXPECT_THAT(testing::inputErrorOf([&] { EvolutionRun::create(dir, config); }),
              HasSubstr("already holds a run"));
  EXPECT_NE(EvolutionRun::open(dir), nullptr);
}

}  // namespace
}  // namespace leggen
