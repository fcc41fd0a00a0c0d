// ColumnTable: the column types the single-file exports write (data/column_table.h), and that
// a table written to every destination gets the same rows.

#include "data/column_table.h"

#include <gtest/gtest.h>

#include <cmath>

namespace balance::data {
namespace {
namespace BALANCE_UNITY_ID {

TEST(ColumnTable, EachColumnTakesTheTypeOfItsCells) {
  ColumnTable t("t", {"id", "trial", "x", "name", "empty"});
  t.integer(std::int64_t{1});
  t.integer(std::int64_t{7});
  t.integer(std::int64_t{3});  // integers then a number: numbers
  t.text("a");
  t.missing();
  t.endRow();
  t.integer(std::int64_t{2});
  t.missing();  // an integer column with a missing cell: numbers, NaN (as pandas reads CSV)
  t.number(2.5);
  t.missing();  // a missing text: ""
  t.missing();
  t.endRow();
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.kind(0), ColumnTable::Kind::Integer);
  EXPECT_EQ(t.integerAt(1, 0), 2);
  EXPECT_EQ(t.kind(1), ColumnTable::Kind::Number);
  EXPECT_EQ(t.numberAt(0, 1), 7.0);
  EXPECT_TRUE(std::isnan(t.numberAt(1, 1)));
  EXPECT_EQ(t.kind(2), ColumnTable::Kind::Number);
  EXPECT_EQ(t.numberAt(0, 2), 3.0);
  EXPECT_EQ(t.numberAt(1, 2), 2.5);
  EXPECT_EQ(t.kind(3), ColumnTable::Kind::Text);
  EXPECT_EQ(t.textAt(1, 3), "");
  EXPECT_EQ(t.kind(4), ColumnTable::Kind::Number) << "no cell: numbers (NaN)";
  EXPECT_EQ(t.find("name"), 3);
  EXPECT_EQ(t.find("nothing"), -1);
}

TEST(ColumnTable, AWrongRowOrMixedColumnIsALogicError) {
  ColumnTable t("t", {"a", "b"});
  t.number(1.0);
  EXPECT_THROW(t.endRow(), std::logic_error);
  ColumnTable u("u", {"a"});
  u.number(1.0);
  EXPECT_THROW(u.number(2.0), std::logic_error) << "more cells than columns";
  ColumnTable m("m", {"a"});
  m.text("x");
  m.endRow();
  m.number(1.0);
  m.endRow();
  EXPECT_THROW(m.kind(0), std::logic_error);
}

TEST(ColumnTables, KeepTablesInOrderAndReferencesValid) {
  ColumnTables d;
  TableSink& a = d.open("a", {"x"});
  TableSink& b = d.open("b", {"y"});  // opening another keeps `a` valid (a deque)
  a.number(1.0);
  a.endRow();
  b.integer(std::int64_t{2});
  b.endRow();
  d.close("a");
  d.close("b");
  ASSERT_EQ(d.tables().size(), 2u);
  EXPECT_EQ(d.tables()[0].name(), "a");
  EXPECT_EQ(d.at("b").integerAt(0, 0), 2);
  EXPECT_THROW(d.at("c"), std::out_of_range);
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::data
