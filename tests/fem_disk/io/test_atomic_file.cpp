// AtomicFileWriter: the target appears only on commit, never half-written.
#include <gtest/gtest.h>

#include <filesystem>

#include "fem_disk/io/mesh_test_support.h"
#include "jawsim/fem_disk/io/atomic_file.h"

namespace jawsim::fem {
namespace {

namespace fs = std::filesystem;
using test::expectInputError;
using test::ScratchDirectory;

TEST(AtomicFileWriter, TargetAppearsOnlyAfterCommit) {
  ScratchDirectory dir;
  const std::string target = dir.file("result.txt");
  AtomicFileWriter writer(target);
  writer.stream() << "hello\n";
  writer.stream().flush();
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(fs::exists(writer.temporaryPath()));
  EXPECT_EQ(writer.temporaryPath().rfind(target + ".tmp-", 0), 0u);
  writer.commit();
  EXPECT_TRUE(fs::exists(target));
  EXPECT_FALSE(fs::exists(writer.temporaryPath()));
  EXPECT_EQ(test::readFile(target), "hello\n");
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"result.txt"});
}

TEST(AtomicFileWriter, UncommittedWriterLeavesNoFile) {
  ScratchDirectory dir;
  const std::string target = dir.file("result.txt");
  {
    AtomicFileWriter writer(target);
    writer.stream() << "half a file";
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(dir.listing().empty()) << "the temporary file was left behind";
}

TEST(AtomicFileWriter, WriterDestroyedByAnExceptionKeepsThePreviousFile) {
  ScratchDirectory dir;
  const std::string target = dir.file("result.txt");
  test::writeFile(target, "old content");
  try {
    AtomicFileWriter writer(target);
    writer.stream() << "new content, half";
    throw std::runtime_error("simulated crash in the middle of writing");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(test::readFile(target), "old content");
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"result.txt"});
}

TEST(AtomicFileWriter, CommitReplacesAnExistingFile) {
  ScratchDirectory dir;
  const std::string target = dir.file("result.txt");
  test::writeFile(target, "old content");
  AtomicFileWriter writer(target);
  writer.stream() << "new";
  writer.commit();
  EXPECT_EQ(test::readFile(target), "new");
}

TEST(AtomicFileWriter, UnwritableDirectoryIsReportedByCommitNamingThePath) {
  ScratchDirectory dir;
  const std::string target = dir.file("missing-directory/result.txt");
  AtomicFileWriter writer(target);
  writer.stream() << "data";
  expectInputError([&] { writer.commit(); }, {target, "cannot create", "Fix:"});
  EXPECT_FALSE(fs::exists(target));
}

TEST(AtomicFileWriter, FailingWriteIsReportedAndLeavesNoFile) {
  ScratchDirectory dir;
  const std::string target = dir.file("result.txt");
  {
    AtomicFileWriter writer(target);
    writer.stream() << "data";
    writer.stream().setstate(std::ios::badbit);  // what a full disk does to the stream
    expectInputError([&] { writer.commit(); }, {target, "writing the file failed"});
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(dir.listing().empty());
}

TEST(AtomicFileWriter, RenameOntoADirectoryFailsCleanly) {
  ScratchDirectory dir;
  const std::string target = dir.file("a-directory");
  fs::create_directory(target);
  fs::create_directory(target + "/inside");  // a non-empty directory cannot be replaced
  {
    AtomicFileWriter writer(target);
    writer.stream() << "data";
    expectInputError([&] { writer.commit(); }, {target, "cannot rename"});
  }
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"a-directory"});
}

TEST(AtomicFileWriter, TwoWritersOfOnePathInOneProcessDoNotCollide) {
  ScratchDirectory dir;
  const std::string target = dir.file("result.txt");
  AtomicFileWriter first(target);
  AtomicFileWriter second(target);
  EXPECT_NE(first.temporaryPath(), second.temporaryPath());
  first.stream() << "first";
  second.stream() << "second";
  first.commit();
  EXPECT_EQ(test::readFile(target), "first");
  second.commit();  // its temporary was neither truncated nor renamed away by the first
  EXPECT_EQ(test::readFile(target), "second");
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"result.txt"});
}

TEST(AtomicFileWriter, FinishChecksWithoutRenamingAndCommitThenRenames) {
  ScratchDirectory dir;
  const std::string target = dir.file("result.txt");
  AtomicFileWriter writer(target);
  writer.stream() << "data";
  writer.finish();
  writer.finish();  // a second call does nothing
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(test::readFile(writer.temporaryPath()), "data");
  writer.commit();
  EXPECT_EQ(test::readFile(target), "data");
  EXPECT_THROW(writer.finish(), std::logic_error);
}

TEST(AtomicFileWriter, FinishReportsAFailedWrite) {
  ScratchDirectory dir;
  const std::string target = dir.file("result.txt");
  {
    AtomicFileWriter writer(target);
    writer.stream() << "data";
    writer.stream().setstate(std::ios::badbit);
    expectInputError([&] { writer.finish(); }, {target, "writing the file failed"});
  }
  EXPECT_TRUE(dir.listing().empty());
}

TEST(AtomicFileWriter, CommittingTwiceIsABug) {
  ScratchDirectory dir;
  AtomicFileWriter writer(dir.file("x"));
  writer.commit();
  EXPECT_THROW(writer.commit(), std::logic_error);
}

}  // namespace
}  // namespace jawsim::fem
