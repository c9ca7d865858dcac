#include "ksobi/common/record.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ksobi {
namespace {

struct Inner {
  double noise = 0.01;
  std::vector<std::string> names;
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("noise", s.noise);
    v("names", s.names);
  }
};

struct Outer {
  int trials = 1;
  uint64_t seed = 7;
  bool flag = false;
  double settle = 3.0, delay = std::nan("");
  std::string name = "a";
  Inner inner;
  template <class V, class S>
  static void Fields(V& v, S& s) {
    v("trials", s.trials);
    v("seed", s.seed);
    v("flag", s.flag);
    v("settle", s.settle, 1.0);  // records from before the field: 1 s
    v("delay", s.delay);
    v("name", s.name);
    v("inner", s.inner);
  }
};

TEST(Record, RoundTripsEveryFieldAndWritesNanAsNull) {
  Outer o;
  o.trials = 5;
  o.seed = 18446744073709551615ull;
  o.flag = true;
  o.settle = 0.25;
  o.name = "kick";
  o.inner.noise = 0.5;
  o.inner.names = {"x", "y"};
  const nlohmann::json j = ToRecord(o);
  EXPECT_TRUE(j.at("delay").is_null());
  EXPECT_EQ(j.at("inner").at("names").size(), 2u);
  Outer back;
  back.delay = 1.0;
  FromRecord(j, "config.json", &back);
  EXPECT_EQ(back.trials, 5);
  EXPECT_EQ(back.seed, o.seed);
  EXPECT_TRUE(back.flag);
  EXPECT_EQ(back.settle, 0.25);
  EXPECT_TRUE(std::isnan(back.delay));
  EXPECT_EQ(back.name, "kick");
  EXPECT_EQ(back.inner.noise, 0.5);
  EXPECT_EQ(back.inner.names, o.inner.names);
  EXPECT_EQ(ToRecord(back), j);
}

TEST(Record, AFieldMissingFromARecordTakesItsFormerValueOrKeepsTheDefault) {
  Outer o;
  FromRecord(nlohmann::json::parse(R"({"trials": 2})"), "old.json", &o);
  EXPECT_EQ(o.trials, 2);
  EXPECT_EQ(o.settle, 1.0);  // absent: what it meant before it was recorded
  EXPECT_EQ(o.seed, 7u);     // absent: the default
}

TEST(Record, AWrongTypeNamesTheSourceAndTheField) {
  Outer o;
  try {
    FromRecord(nlohmann::json::parse(R"({"inner": {"noise": "big"}})"), "run/config.json", &o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("run/config.json"), std::string::npos) << m;
    EXPECT_NE(m.find("inner.noise"), std::string::npos) << m;
    EXPECT_NE(m.find("a number"), std::string::npos) << m;
  }
  EXPECT_THROW(FromRecord(nlohmann::json::parse(R"({"trials": 2.5})"), "c", &o), InputError);
  EXPECT_THROW(FromRecord(nlohmann::json::parse(R"({"seed": -1})"), "c", &o), InputError);
  EXPECT_THROW(FromRecord(nlohmann::json::parse(R"({"trials": 3000000000})"), "c", &o), InputError);
  EXPECT_THROW(FromRecord(nlohmann::json::parse(R"([1])"), "c", &o), InputError);
}

}  // namespace
TEST(Record, NumbersByDottedKey) {
  Outer o;
  ASSERT_NE(RecordNumber(&o, "settle"), nullptr);
  *RecordNumber(&o, "inner.noise") = 5;
  EXPECT_EQ(o.inner.noise, 5);
  EXPECT_EQ(RecordNumber(&o, "trials"), nullptr);  // not a floating-point field
  EXPECT_EQ(RecordNumber(&o, "name"), nullptr);
  EXPECT_EQ(RecordNumber(&o, "inner"), nullptr);
  EXPECT_EQ(RecordNumber(&o, "nothing.noise"), nullptr);
}

TEST(Record, UnknownKeysAreFoundAtEveryLevel) {
  const nlohmann::json j =
      nlohmann::json::parse(R"({"settle": 1, "setle": 2, "inner": {"noise": 1, "b": 2}})");
  EXPECT_EQ(UnknownRecordKeys<Outer>(j), (std::vector<std::string>{"inner.b", "setle"}));
  EXPECT_TRUE(UnknownRecordKeys<Outer>(nlohmann::json::parse(R"({"inner": {}})")).empty());
}

}  // namespace ksobi
