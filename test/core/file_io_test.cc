// Capped reads, output discipline (rename over regular files only, write
// through devices and FIFOs, keep symlinks, refuse directories and inputs,
// all-or-nothing sets) and strict JSON parsing.
#include "core/file_io.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/strict_json.h"

namespace tebvs {
namespace {

namespace fs = std::filesystem;

// A fresh folder of this test's own under the test temp dir.
class FileIo : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string t = ::testing::TempDir() + "/tebvs_file_io_XXXXXX";
    ASSERT_NE(::mkdtemp(t.data()), nullptr);
    dir_ = t;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string P(const std::string& name) const { return dir_ + "/" + name; }
  static std::string Slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static void Put(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
  }
  // Names in the folder (the temporary files must be gone).
  size_t Entries() const {
    return static_cast<size_t>(
        std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  std::string dir_;
};

TEST_F(FileIo, ReadIsCappedAndRefusesDirectories) {
  Put(P("a.json"), std::string(1000, 'x'));
  StatusOr<std::string> whole = ReadFileLimited(P("a.json"), 1000);
  ASSERT_TRUE(whole.ok());
  EXPECT_EQ(whole->size(), 1000u);
  StatusOr<std::string> big = ReadFileLimited(P("a.json"), 999);
  ASSERT_FALSE(big.ok());
  EXPECT_EQ(big.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(big.status().message().find("larger than"), std::string::npos);
  StatusOr<std::string> d = ReadFileLimited(dir_, 1000);
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.status().message().find("is a directory"), std::string::npos);
  EXPECT_EQ(ReadFileLimited(P("missing"), 10).status().code(),
            StatusCode::kNotFound);
  // An endless device stops at the cap instead of filling memory.
  StatusOr<std::string> zero = ReadFileLimited("/dev/zero", 1 << 20);
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(zero.status().message().find("larger than"), std::string::npos);
}

TEST_F(FileIo, ReplacesARegularFileAndLeavesNoTemporaryFile) {
  Put(P("o.json"), "old");
  Put(P("o.json.tmp"), "the user's own file");
  ASSERT_TRUE(WriteFileAtomically(P("o.json"), "new").ok());
  EXPECT_EQ(Slurp(P("o.json")), "new");
  EXPECT_EQ(Slurp(P("o.json.tmp")), "the user's own file");
  EXPECT_EQ(Entries(), 2u);
  ASSERT_TRUE(WriteFileAtomically(P("fresh.json"), "x").ok());
  EXPECT_EQ(Slurp(P("fresh.json")), "x");
}

TEST_F(FileIo, KeepsASymlinkAndReplacesItsTarget) {
  Put(P("target"), "old");
  fs::create_symlink("target", P("link"));
  ASSERT_TRUE(WriteFileAtomically(P("link"), "new").ok());
  EXPECT_TRUE(fs::is_symlink(P("link")));
  EXPECT_EQ(Slurp(P("target")), "new");
  fs::create_symlink("nowhere", P("dangling"));
  Status s = WriteFileAtomically(P("dangling"), "x");
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_FALSE(fs::exists(P("nowhere")));
}

TEST_F(FileIo, WritesThroughFifosAndDevices) {
  ASSERT_EQ(::mkfifo(P("fifo").c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = Slurp(P("fifo")); });
  ASSERT_TRUE(WriteFileAtomically(P("fifo"), "through the pipe").ok());
  reader.join();
  EXPECT_EQ(got, "through the pipe");
  struct stat st;
  ASSERT_EQ(::stat(P("fifo").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  // A null device of our own (root only), never the system's.
  if (::mknod(P("null").c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) {
    ASSERT_TRUE(WriteFileAtomically(P("null"), "gone").ok());
    ASSERT_EQ(::stat(P("null").c_str(), &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode));
    StatusOr<OutputKind> k = CheckOutputPath(P("null"), {}, true);
    EXPECT_FALSE(k.ok());  // a sweep cannot read a device back
  }
}

TEST_F(FileIo, RefusesDirectoriesInputsAndMissingFolders) {
  StatusOr<OutputKind> d = CheckOutputPath(dir_, {});
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.status().message().find("is a directory"), std::string::npos);
  Put(P("in.json"), "{}");
  fs::create_directory(P("sub"));
  StatusOr<OutputKind> same =
      CheckOutputPath(P("sub/../in.json"), {P("in.json")});
  ASSERT_FALSE(same.ok());
  EXPECT_NE(same.status().message().find("is the input"), std::string::npos);
  EXPECT_FALSE(CheckOutputPath(P("no/such/folder/x"), {}).ok());
  StatusOr<OutputKind> fresh = CheckOutputPath(P("new.json"), {P("in.json")});
  ASSERT_TRUE(fresh.ok());
  EXPECT_EQ(*fresh, OutputKind::kNew);
  EXPECT_FALSE(WriteFileAtomically(dir_, "x").ok());
}

TEST_F(FileIo, ASetLandsWholeOrNotAtAll) {
  Put(P("a"), "old a");
  {
    OutputSet set;
    ASSERT_TRUE(set.Add(P("a"), "new a").ok());
    EXPECT_FALSE(set.Add(P("missing/b"), "b").ok());
    // Not committed: the temporary file of `a` goes, `a` stays as it was.
  }
  EXPECT_EQ(Slurp(P("a")), "old a");
  EXPECT_EQ(Entries(), 1u);
  OutputSet set;
  ASSERT_TRUE(set.Add(P("a"), "new a").ok());
  ASSERT_TRUE(set.Add(P("b"), "new b").ok());
  EXPECT_FALSE(set.Add(P("b"), "twice").ok());
  ASSERT_TRUE(set.Commit().ok());
  EXPECT_EQ(Slurp(P("a")), "new a");
  EXPECT_EQ(Slurp(P("b")), "new b");
  EXPECT_EQ(Entries(), 2u);
}

TEST_F(FileIo, OneFileUnderTwoNamesIsOneOutput) {
  EXPECT_TRUE(SameOutputFile(P("new.json"), dir_ + "/./new.json"));
  EXPECT_FALSE(SameOutputFile(P("new.json"), P("other.json")));
  Put(P("a"), "a");
  ASSERT_EQ(::link(P("a").c_str(), P("hard").c_str()), 0);
  EXPECT_TRUE(SameOutputFile(P("a"), P("hard")));
  OutputSet set;
  ASSERT_TRUE(set.Add(P("a"), "1").ok());
  EXPECT_FALSE(set.Add(P("hard"), "2").ok());
}

// A device that fails (a full one) fails before any regular file is renamed.
TEST_F(FileIo, DevicesAreWrittenBeforeAnyRename) {
  if (::mknod(P("full").c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0)
    GTEST_SKIP() << "mknod needs root";
  Put(P("o.json"), "old");
  OutputSet set;
  ASSERT_TRUE(set.Add(P("o.json"), "new").ok());
  ASSERT_TRUE(set.Add(P("full"), "x").ok());
  EXPECT_FALSE(set.Commit().ok());
  EXPECT_EQ(Slurp(P("o.json")), "old");
}

TEST(ClipForMessage, KeepsShortTextAndCutsLongText) {
  EXPECT_EQ(ClipForMessage("teb"), "teb");
  const std::string clipped = ClipForMessage(std::string(50000000, 'x'));
  EXPECT_LT(clipped.size(), 200u);
  EXPECT_NE(clipped.find("(49999920 more characters)"), std::string::npos);
}

TEST(StrictJson, RejectsNulDuplicateKeysAndDeepNesting) {
  nlohmann::json j;
  ASSERT_TRUE(ParseStrictJson(R"({"a": [1, {"b": 2}], "c": "x"})", &j).ok());
  EXPECT_EQ(j["a"][1]["b"], 2);
  Status nul = ParseStrictJson(std::string("{}\0garbage", 10), &j);
  ASSERT_FALSE(nul.ok());
  EXPECT_NE(nul.message().find("NUL byte at offset 2"), std::string::npos);
  Status dup = ParseStrictJson(R"({"a": [1, {"b": 2, "b": 3}]})", &j);
  ASSERT_FALSE(dup.ok());
  EXPECT_EQ(dup.message(), "/a/1/b: key \"b\" appears twice in one object");
  Status deep =
      ParseStrictJson(std::string(100000, '[') + std::string(100000, ']'), &j);
  ASSERT_FALSE(deep.ok());
  EXPECT_NE(deep.message().find("nested deeper than 64 levels"),
            std::string::npos);
  std::string ok64 = std::string(64, '[') + std::string(64, ']');
  EXPECT_TRUE(ParseStrictJson(ok64, &j).ok());
  EXPECT_FALSE(ParseStrictJson("{\"a\": 1} x", &j).ok());
  // nlohmann quotes the token it read: a 100 kB one is clipped, and so is a
  // 100 kB duplicate key.
  Status bad = ParseStrictJson("\"" + std::string(100000, 'x') + "\x01\"", &j);
  ASSERT_FALSE(bad.ok());
  EXPECT_LT(bad.message().size(), 400u);
  const std::string key(100000, 'k');
  Status dup_long =
      ParseStrictJson("{\"" + key + "\": 1, \"" + key + "\": 2}", &j);
  ASSERT_FALSE(dup_long.ok());
  EXPECT_LT(dup_long.message().size(), 400u);
  EXPECT_NE(dup_long.message().find("appears twice"), std::string::npos);
  nlohmann::ordered_json o;
  EXPECT_FALSE(ParseStrictJson(R"({"k": 1, "k": 1})", &o).ok());
}

}  // namespace
}  // namespace tebvs
