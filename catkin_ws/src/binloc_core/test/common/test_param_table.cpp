// The parameter table: bounds, kinds, nesting and relations, on a small struct of its own.
#include <gtest/gtest.h>

#include <cmath>

#include "binloc/common/param_table.h"

using namespace binloc;

namespace {
struct Inner {
  double gain = 1.0;
  double low = 0.0, high = 1.0;
};
struct Outer {
  double period = 0.1;
  int count = 3;
  std::size_t slots = 4;
  bool enabled = true;
  Inner inner;
};
const ParamTable<Inner>& innerTable() {
  static const ParamTable<Inner> t =
      ParamTable<Inner>("inner")
          .real("gain", &Inner::gain, atLeast(0.0), "1/s", "a gain")
          .real("low", &Inner::low, anyFinite(), "m", "lower end")
          .real("high", &Inner::high, anyFinite(), "m", "upper end")
          .check([](const Inner& i) { return i.low < i.high ? std::string() : "need low < high: raise high"; });
  return t;
}
const ParamTable<Outer>& outerTable() {
  static const ParamTable<Outer> t = ParamTable<Outer>("outer")
                                         .real("period", &Outer::period, openClosed(0.0, 1.0), "s", "a period")
                                         .integer("count", &Outer::count, closed(1, 10), "", "a count")
                                         .integer("slots", &Outer::slots, atLeast(1), "", "slots")
                                         .boolean("enabled", &Outer::enabled, "a flag")
                                         .nest("inner", &Outer::inner, innerTable());
  return t;
}
}  // namespace

TEST(ParamTable, BoundsSayWhatTheyAcceptWithTheUnit) {
  EXPECT_EQ(closed(0, 1).text("s"), "in [0, 1] s");
  EXPECT_EQ(openClosed(0, 10).text("s"), "in (0, 10] s");
  EXPECT_EQ(closedOpen(0, 0.5).text(""), "in [0, 0.5)");
  EXPECT_EQ(above(0).text("m/s"), "> 0 m/s");
  EXPECT_EQ(atLeast(2).text(""), ">= 2");
  EXPECT_EQ(below(0).text("rad"), "< 0 rad");
  EXPECT_EQ(anyFinite().text(""), "finite");
  EXPECT_TRUE(openClosed(0, 10).contains(10.0));
  EXPECT_FALSE(openClosed(0, 10).contains(0.0));
  EXPECT_FALSE(anyFinite().contains(std::nan("")));
  EXPECT_FALSE(anyFinite().contains(INFINITY));
}

TEST(ParamTable, NestedTablesAreNamedWithTheirPrefixAndKeepTheirRelations) {
  EXPECT_EQ(outerTable().names(),
            (std::vector<std::string>{"period", "count", "slots", "enabled", "inner.gain", "inner.low", "inner.high"}));
  Outer o;
  EXPECT_EQ(outerTable().validate(o), "");
  o.inner.low = 2.0;
  o.period = 0.0;
  EXPECT_EQ(outerTable().validate(o),
            "outer.period must be in (0, 1] s (got 0); outer: inner: need low < high: raise high");
  o = Outer();
  o.inner.gain = -1.0;
  EXPECT_EQ(outerTable().validate(o), "outer.inner.gain must be >= 0 1/s (got -1)");
}

TEST(ParamTable, SettingByNameChecksTheKindAndTheNameButLeavesBoundsToValidate) {
  Outer o;
  std::string error;
  EXPECT_TRUE(outerTable().set(o, "inner.gain", 2.5, &error)) << error;
  EXPECT_EQ(o.inner.gain, 2.5);
  EXPECT_TRUE(outerTable().set(o, "count", 20, &error));
  EXPECT_EQ(o.count, 20);
  EXPECT_NE(outerTable().validate(o).find("outer.count must be in [1, 10] (got 20)"), std::string::npos);
  EXPECT_FALSE(outerTable().set(o, "count", 2.5, &error));
  EXPECT_NE(error.find("outer.count must be an integer"), std::string::npos) << error;
  EXPECT_FALSE(outerTable().set(o, "slots", -1, &error)) << "a size_t cannot hold it";
  EXPECT_EQ(o.slots, 4u);
  EXPECT_FALSE(outerTable().set(o, "enabled", 0.5, &error));
  EXPECT_EQ(error, "outer.enabled must be 0 or 1 (got 0.5)");
  EXPECT_TRUE(outerTable().set(o, "enabled", 0, &error));
  EXPECT_FALSE(o.enabled);
  EXPECT_FALSE(outerTable().set(o, "gain", 1, &error));
  EXPECT_EQ(error,
            "unknown parameter 'gain' (known: period, count, slots, enabled, inner.gain, inner.low, inner.high)");
}
