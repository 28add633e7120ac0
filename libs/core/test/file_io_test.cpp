#include "manava/core/file_io.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "manava/core/error.h"
#include "manava/core/file_checks.h"

namespace manava {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("manava-file-io-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string inputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FileIo, ReadRefusesDirectoriesAndDevicesSayingWhatTheyAre) {
  const fs::path d = freshDir("read");
  EXPECT_NE(inputErrorOf([&] { readTextFile(d); }).find("got a directory"), std::string::npos);
  if (fs::exists("/dev/zero")) {
    // Reading /dev/zero would never end.
    EXPECT_NE(inputErrorOf([] { readTextFile("/dev/zero"); }).find("got a character device"), std::string::npos);
  }
  EXPECT_NE(inputErrorOf([&] { readTextFile(d / "absent.yaml"); }).find("got no such file"), std::string::npos);
  fs::remove_all(d);
}

TEST(FileIo, AtomicWriteReplacesRegularFilesWhole) {
  const fs::path d = freshDir("write");
  writeFileAtomic(d / "a.txt", "first");
  writeFileAtomic(d / "a.txt", "second");
  std::ifstream in(d / "a.txt");
  std::string s((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(s, "second");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++entries;
  EXPECT_EQ(entries, 1u) << "no temporary file is left behind";
  fs::remove_all(d);
}

TEST(FileIo, WritingAPipeWritesIntoItAndNeverReplacesIt) {
  // A pipe stands for /dev/null here: a rename onto it would turn it into a regular file.
  const fs::path d = freshDir("fifo");
  const fs::path fifo = d / "out.svg";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] {
    std::ifstream in(fifo);
    got.assign((std::istreambuf_iterator<char>(in)), {});
  });
  writeFileAtomic(fifo, "<svg/>");
  reader.join();
  EXPECT_EQ(got, "<svg/>");
  struct stat st {};
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the pipe was replaced";
  fs::remove_all(d);
}

TEST(FileIo, AFailedWriteThrows) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  EXPECT_THROW(writeFileAtomic("/dev/full", std::string(1 << 16, 'x')), std::runtime_error);
  struct stat st {};
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(FileIo, OutputTargetsAreCheckedBeforeTheWork) {
  const fs::path d = freshDir("targets");
  std::ofstream(d / "file.txt") << "x";
  checkOutputFile(d / "new.svg", "--svg");
  checkOutputDir(d / "new-dir", "--out");
  checkOutputDir(d, "--out");
  EXPECT_NE(inputErrorOf([&] { checkOutputFile(d, "--svg"); }).find("key '--svg': expected a file to write"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([&] { checkOutputFile(d / "missing" / "x.svg", "--svg"); }).find("does not exist"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([&] { checkOutputDir(d / "file.txt", "--out"); }).find("got '"), std::string::npos);
  EXPECT_NE(inputErrorOf([&] { checkOutputDir(d / "file.txt" / "sub", "--export"); }).find("key '--export'"),
            std::string::npos);
  if (fs::is_directory("/proc/self")) {
    EXPECT_NE(inputErrorOf([] { checkOutputDir("/proc", "--export"); }).find("refuses new files"), std::string::npos);
  }
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++entries;
  EXPECT_EQ(entries, 1u) << "the checks create nothing";
  fs::remove_all(d);
}

}  // namespace
}  // namespace manava
