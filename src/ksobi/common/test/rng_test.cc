#include "ksobi/common/rng.h"

#include <gtest/gtest.h>

#include "ksobi/common/error.h"
#include "ksobi/common/geometry.h"

namespace ksobi {
namespace {

TEST(Rng, SameSeedSameSequence) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a();
    EXPECT_EQ(x, b());
    differs |= (x != c());
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, StateRoundTrip) {
  Rng a(7);
  for (int i = 0; i < 10; ++i) a();
  Rng b(0);
  ASSERT_TRUE(b.FromString(a.ToString()));
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a(), b());
  EXPECT_FALSE(b.FromString("1 2 3"));
  EXPECT_FALSE(b.FromString("0 0 0 0"));
  EXPECT_FALSE(b.FromString("1 2 3 4 5"));
}

TEST(Rng, UniformAndNormalMoments) {
  Rng r(1);
  double sum = 0, sum2 = 0, nsum = 0, nsum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = r.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    const double z = r.Normal();
    nsum += z;
    nsum2 += z * z;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - 0.25, 1.0 / 12.0, 0.005);
  EXPECT_NEAR(nsum / n, 0.0, 0.01);
  EXPECT_NEAR(nsum2 / n, 1.0, 0.01);
}

TEST(Geometry, WrapAndConvert) {
  EXPECT_DOUBLE_EQ(WrapDeg(190.0), -170.0);
  EXPECT_DOUBLE_EQ(WrapDeg(-180.0), 180.0);
  EXPECT_NEAR(RadToDeg(DegToRad(33.0)), 33.0, 1e-12);
}

TEST(InputError, FormatsSourceAndLine) {
  EXPECT_STREQ(InputError("a.skl", 3, "unknown joint").what(), "a.skl:3: unknown joint");
  EXPECT_STREQ(InputError("cfg", 0, "bad").what(), "cfg: bad");
}

}  // namespace
}  // namespace ksobi

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "ksobi/common/file_io.h"

namespace ksobi {
namespace {

TEST(AtomicFile, ReplacesTheFileAndLeavesNoTemporary) {
  const std::string p = (std::filesystem::temp_directory_path() / "ksobi_atomic_test.txt").string();
  WriteFileAtomic(p, "first");
  WriteFileAtomic(p, "second\n");
  std::ifstream in(p);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(s, "second\n");
  // no temporary file is left beside it
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::temp_directory_path()))
    EXPECT_EQ(e.path().string().rfind(p + ".tmp", 0), std::string::npos) << e.path();
  EXPECT_THROW(WriteFileAtomic("/nonexistent-dir/x.txt", "x"), InputError);
  EXPECT_EQ(ReadFile(p), "second\n");
  std::remove(p.c_str());
}

TEST(ReadFile, NamesTheFileAndWhatItIs) {
  const std::string missing = "/nonexistent-dir/ksobi.json";
  try {
    ReadFile(missing, "the recording");
    FAIL() << "a missing file was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot open the recording");
  }
  const std::string dir = std::filesystem::temp_directory_path().string();
  try {
    ReadFile(dir);
    FAIL() << "a directory was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": is a directory");
  }
}

}  // namespace
}  // namespace ksobi
