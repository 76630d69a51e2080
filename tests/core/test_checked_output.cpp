// The checked file writer (core/checked_output.hpp) and the message text
// helpers (core/message_text.hpp): a failed write leaves the old file or
// nothing, symbolic links are refused, echoed text is one short line.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"

namespace catchopt {
namespace {

namespace fs = std::filesystem;

class CheckedOutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("catchopt-checked-output-" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override {
    setSymlinkOutputAllowed(false);
    fs::remove_all(folder_);
  }
  std::string path(const std::string& name) const { return (folder_ / name).string(); }
  static std::string contents(const std::string& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::size_t filesInFolder() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(folder_), fs::directory_iterator()));
  }
  fs::path folder_;
};

TEST_F(CheckedOutputTest, WritesAndReplacesLeavingNoTemporaryFile) {
  writeFileAtomically(path("a.csv"), "first\n");
  EXPECT_EQ(contents(path("a.csv")), "first\n");
  CheckedOutputFile file(path("a.csv"));
  file.stream() << "second " << 2 << "\n";
  EXPECT_EQ(contents(path("a.csv")), "first\n") << "nothing is written before commit()";
  file.commit();
  EXPECT_EQ(contents(path("a.csv")), "second 2\n");
  EXPECT_EQ(filesInFolder(), 1u);
}

TEST_F(CheckedOutputTest, AFullDeviceIsAnInputErrorNamingIt) {
  try {
    writeFileAtomically("/dev/full", "some bytes\n");
    FAIL() << "a write to /dev/full succeeded";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("/dev/full: cannot write"), std::string::npos) << error.what();
  }
}

TEST_F(CheckedOutputTest, AWriteFailingHalfwayKeepsTheOldFileAndLeavesNoTemporary) {
  writeFileAtomically(path("kept.csv"), "old contents\n");
  // A file-size limit makes write() fail with EFBIG part-way, as a full disk does with ENOSPC.
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previous_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    writeFileAtomically(path("kept.csv"), std::string(100000, 'x'));
  } catch (const InputError& error) {
    threw = std::string(error.what()).find("cannot write") != std::string::npos;
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous_handler);
  EXPECT_TRUE(threw);
  EXPECT_EQ(contents(path("kept.csv")), "old contents\n");
  EXPECT_EQ(filesInFolder(), 1u) << "the temporary file is removed";
}

TEST_F(CheckedOutputTest, AMissingFolderLeavesNothing) {
  EXPECT_THROW(writeFileAtomically(path("no/such/folder.csv"), "x"), InputError);
  EXPECT_EQ(filesInFolder(), 0u);
}

TEST_F(CheckedOutputTest, AFolderIsNotAFile) {
  fs::create_directories(path("sub"));
  EXPECT_THROW(writeFileAtomically(path("sub"), "x"), InputError);
  EXPECT_TRUE(fs::is_directory(path("sub")));
}

TEST_F(CheckedOutputTest, SymbolicLinksAreRefusedUnlessAllowed) {
  writeFileAtomically(path("victim.csv"), "victim\n");
  fs::create_symlink(path("victim.csv"), path("link.csv"));
  EXPECT_THROW(writeFileAtomically(path("link.csv"), "planted\n"), InputError);
  EXPECT_EQ(contents(path("victim.csv")), "victim\n");
  fs::create_directories(path("victim_folder"));
  fs::create_symlink(path("victim_folder"), path("link_folder"));
  EXPECT_THROW(makeOutputFolder(path("link_folder")), InputError);

  setSymlinkOutputAllowed(true);
  writeFileAtomically(path("link.csv"), "allowed\n");
  EXPECT_EQ(contents(path("victim.csv")), "allowed\n") << "an allowed link is followed";
  EXPECT_NO_THROW(makeOutputFolder(path("link_folder")));
}

TEST_F(CheckedOutputTest, OutputFolderIsCreatedOrRefused) {
  makeOutputFolder(path("a/b/c"));
  EXPECT_TRUE(fs::is_directory(path("a/b/c")));
  writeFileAtomically(path("plain"), "x");
  EXPECT_THROW(makeOutputFolder(path("plain")), InputError);
  EXPECT_THROW(makeOutputFolder("/proc/catchopt-no-such/out"), InputError);
}

TEST(MessageText, EscapesControlCharactersAndCutsLongText) {
  EXPECT_EQ(escapedText("a\nb\tc\x07"), "a\\nb\\tc\\x07");
  EXPECT_EQ(quotedText("key"), "'key'");
  const std::string long_text(1 << 20, '9');
  const std::string shown = quotedText(long_text);
  EXPECT_LT(shown.size(), 100u);
  EXPECT_NE(shown.find("(1048576 bytes)"), std::string::npos) << shown;
  const std::string message = oneLineMessage("line one\nline two\r\n" + long_text);
  EXPECT_EQ(message.find('\n'), std::string::npos);
  EXPECT_LE(message.size(), kMessageLimit + 40);
}

}  // namespace
}  // namespace catchopt
