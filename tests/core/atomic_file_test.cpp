// Atomic writes: a complete new file or the old one, never a half-written one.
#include "quatviz/atomic_file.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <csignal>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "quatviz/constants.hpp"

namespace quatviz {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("quatviz-atomic-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::size_t entries() const { return std::distance(fs::directory_iterator(dir_), fs::directory_iterator()); }
  fs::path dir_;
};

TEST_F(AtomicFile, WritesAndReplacesWholeFiles) {
  const fs::path file = dir_ / "out.csv";
  writeFileAtomically(file, std::string("first\n"));
  EXPECT_EQ(read(file), "first\n");
  writeFileAtomically(file, std::string("second, longer\n"));
  EXPECT_EQ(read(file), "second, longer\n");
  EXPECT_EQ(entries(), 1u) << "no temporary file left behind";
}

TEST_F(AtomicFile, AFailingWriterLeavesTheOldFileAndNoTemporary) {
  const fs::path file = dir_ / "scene.json";
  writeFileAtomically(file, std::string("old content"));
  EXPECT_THROW(writeFileAtomically(file,
                                   [](std::ostream& out) {
                                     out << std::string(100000, 'x');
                                     throw InvalidInput("injected failure halfway");
                                   }),
               InvalidInput);
  EXPECT_EQ(read(file), "old content");
  EXPECT_EQ(entries(), 1u);
  // A stream that goes bad midway is caught too: a failure of the machine, not of the input.
  EXPECT_THROW(writeFileAtomically(file, [](std::ostream& out) { out.setstate(std::ios::badbit); }), IoError);
  EXPECT_EQ(read(file), "old content");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, MissingDirectoriesAndDirectoriesAreRefused) {
  try {
    writeFileAtomically(dir_ / "missing" / "out.csv", std::string("x"));
    FAIL() << "accepted a missing directory";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("no directory"), std::string::npos) << e.what();
  }
  EXPECT_THROW(writeFileAtomically(dir_, std::string("x")), InvalidInput);
  EXPECT_THROW(writeFileAtomically("", std::string("x")), InvalidInput);
  EXPECT_EQ(entries(), 0u);
}

TEST_F(AtomicFile, OnlyRegularFilesAreWrittenNeverDevicesFifosOrSockets) {
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const auto& [target, kind] : {std::pair<fs::path, std::string>{fifo, "FIFO"}, {"/dev/null", "character device"}}) {
    try {
      writeFileAtomically(target, std::string("x"));
      FAIL() << target;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(kind), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(fs::is_fifo(fifo)) << "the FIFO is still a FIFO";
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  // Through a symlink to a device: refused as the device.
  fs::create_symlink("/dev/null", dir_ / "to-null");
  EXPECT_THROW(writeFileAtomically(dir_ / "to-null", std::string("x")), InvalidInput);
  EXPECT_TRUE(fs::is_symlink(dir_ / "to-null"));
}

TEST_F(AtomicFile, ASymlinkIsFollowedAndItsTargetReplaced) {
  fs::create_directories(dir_ / "real");
  const fs::path target = dir_ / "real" / "figure.svg";
  writeFileAtomically(target, std::string("old"));
  fs::create_symlink(fs::path("real") / "figure.svg", dir_ / "link.svg");
  writeFileAtomically(dir_ / "link.svg", std::string("new"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.svg")) << "the link is kept";
  EXPECT_EQ(read(target), "new");
  // A link to a file not there yet makes it.
  fs::create_symlink(fs::path("real") / "later.svg", dir_ / "dangling.svg");
  writeFileAtomically(dir_ / "dangling.svg", std::string("made"));
  EXPECT_EQ(read(dir_ / "real" / "later.svg"), "made");
  EXPECT_TRUE(fs::is_symlink(dir_ / "dangling.svg"));
}

TEST_F(AtomicFile, AReplacedFileKeepsItsModeAndANewOneHonoursTheUmask) {
  const fs::path kept = dir_ / "private.csv";
  writeFileAtomically(kept, std::string("a"));
  fs::permissions(kept, fs::perms::owner_read | fs::perms::owner_write);
  writeFileAtomically(kept, std::string("b"));
  EXPECT_EQ(fs::status(kept).permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
  const mode_t old = ::umask(077);
  writeFileAtomically(dir_ / "new.csv", std::string("c"));
  ::umask(022);
  writeFileAtomically(dir_ / "shared.csv", std::string("d"));
  ::umask(old);
  EXPECT_EQ(fs::status(dir_ / "new.csv").permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(fs::status(dir_ / "shared.csv").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
  // The owner is kept where the user may give the file away (root).
  if (::geteuid() == 0) {
    const fs::path other = dir_ / "theirs.csv";
    writeFileAtomically(other, std::string("e"));
    ASSERT_EQ(::chown(other.c_str(), 65534, 65534), 0);
    writeFileAtomically(other, std::string("f"));
    struct stat st {};
    ASSERT_EQ(::stat(other.c_str(), &st), 0);
    EXPECT_EQ(st.st_uid, 65534u);
    EXPECT_EQ(st.st_gid, 65534u);
  }
}

TEST_F(AtomicFile, StaleTemporariesOfAnEarlierRunAreRemoved) {
  const fs::path stale = dir_ / ".out.csv.tmp.AbC123", fresh = dir_ / ".out.csv.tmp.XyZ789";
  std::ofstream(stale) << "left by a killed run";
  std::ofstream(fresh) << "another run writing now";
  fs::last_write_time(stale, fs::file_time_type::clock::now() - std::chrono::hours(2));
  writeFileAtomically(dir_ / "out.csv", std::string("x"));
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(fresh)) << "a temporary an hour old or less may be another run's";
}

TEST_F(AtomicFile, AProcessStoppedMidWriteLeavesNoTemporary) {
  // Every signal whose default is to end the process (SIGXFSZ: a file-size limit reached).
  for (int signal : {SIGTERM, SIGINT, SIGHUP, SIGQUIT, SIGXFSZ, SIGALRM, SIGUSR1, SIGUSR2}) {
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Halfway through a write, say so and wait to be stopped.
    writeFileAtomically(dir_ / "big.png", [&](std::ostream& out) {
      out << std::string(1 << 20, 'x') << std::flush;
      (void)!::write(ready[1], "r", 1);
      ::pause();
    });
    ::_exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  EXPECT_EQ(entries(), 1u) << "the temporary is there while the write goes on";
  ::kill(child, signal);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << strsignal(signal);
  EXPECT_EQ(entries(), 0u) << "stopped by " << strsignal(signal) << ": no temporary, and no file";
  ::close(ready[0]);
  ::close(ready[1]);
  }
}

TEST_F(AtomicFile, NamesOfEveryAllowedLengthAreWritten) {
  // The temporary beside the file adds 12 bytes: a name of 244 to 255 bytes still gets one.
  for (std::size_t length : {243u, 244u, 250u, 255u}) {
    const fs::path file = dir_ / std::string(length, 'n');
    writeFileAtomically(file, std::string("x"));
    EXPECT_TRUE(fs::exists(file)) << length;
    checkWritable(file);
    fs::remove(file);
  }
  EXPECT_EQ(entries(), 0u);
  EXPECT_THROW(writeFileAtomically(dir_ / std::string(256, 'n'), std::string("x")), InvalidInput);
}

}  // namespace
}  // namespace quatviz
