// PVD collections: round trip, escaping and bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "fem_disk/io/mesh_test_support.h"
#include "jawsim/fem_disk/io/pvd_io.h"

namespace jawsim::fem {
namespace {

using test::expectInputError;
using test::ScratchDirectory;

TEST(PvdIo, RoundTripKeepsTimesAndFilesInOrder) {
  ScratchDirectory dir;
  const std::vector<PvdFrame> frames = {{0.0, "disk_left/frame_0000.vtu"},
                                        {0.1 + 0.2, "disk_left/frame_0001.vtu"},
                                        {1.0 / 3.0, "odd & \"named\" <frame>.vtu"}};
  writePvd(dir.file("disk_left.pvd"), frames);
  const std::string text = test::readFile(dir.file("disk_left.pvd"));
  EXPECT_NE(text.find("type=\"Collection\""), std::string::npos);
  EXPECT_NE(text.find("odd &amp; &quot;named&quot; &lt;frame&gt;.vtu"), std::string::npos);
  const std::vector<PvdFrame> back = readPvd(dir.file("disk_left.pvd"));
  ASSERT_EQ(back.size(), frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(back[k].time_s, frames[k].time_s);
    EXPECT_EQ(back[k].file, frames[k].file);
  }
}

TEST(PvdIo, BadFramesAreRefusedAndNoFileIsLeft) {
  ScratchDirectory dir;
  const std::string path = dir.file("x.pvd");
  expectInputError(
      [&] {
        writePvd(path, {{0, "a.vtu"}, {NAN, "b.vtu"}});
      },
      {path + ": frame 1", "not finite"});
  expectInputError([&] { writePvd(path, {{0, ""}}); }, {path + ": frame 0", "empty"});
  EXPECT_TRUE(dir.listing().empty());
}

TEST(PvdIo, ReaderNamesBadEntries) {
  ScratchDirectory dir;
  const std::string path = dir.file("x.pvd");
  test::writeFile(path,
                  "<VTKFile type=\"Collection\">\n<Collection>\n<DataSet timestep=\"soon\" "
                  "file=\"a.vtu\"/>\n</Collection>\n</VTKFile>\n");
  expectInputError([&] { readPvd(path); }, {path + ":3", "'soon'"});
  test::writeFile(path, "<VTKFile type=\"UnstructuredGrid\"/>");
  expectInputError([&] { readPvd(path); }, {path + ":1", "not a VTK Collection"});
}

}  // namespace
}  // namespace jawsim::fem
