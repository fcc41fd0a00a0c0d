// The balanced Latin square (Williams design): checked by counting, for every size from 1
// to 9, that each row is a permutation, that each condition takes each position equally
// often and that each condition follows each other condition equally often.

#include "protocols/latin_square.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <vector>

namespace balance::protocols {
namespace {
namespace BALANCE_UNITY_ID {

TEST(LatinSquare, RowsPerSize) {
  EXPECT_EQ(latinSquareRows(1), 1);
  EXPECT_EQ(latinSquareRows(4), 4);
  EXPECT_EQ(latinSquareRows(5), 10);
}

TEST(LatinSquare, FirstRowOfTheWilliamsDesign) {
  EXPECT_EQ(latinSquareRow(4, 0), (std::vector<int>{0, 1, 3, 2}));
  EXPECT_EQ(latinSquareRow(4, 1), (std::vector<int>{1, 2, 0, 3}));
  EXPECT_EQ(latinSquareRow(5, 0), (std::vector<int>{0, 1, 4, 2, 3}));
  EXPECT_EQ(latinSquareRow(5, 5), (std::vector<int>{3, 2, 4, 1, 0}));  // mirror of row 0
  EXPECT_EQ(latinSquareRow(4, 4), latinSquareRow(4, 0));               // rows repeat
}

TEST(LatinSquare, BalancedForPositionsAndCarryOver) {
  for (int n = 1; n <= 9; ++n) {
    const int rows = latinSquareRows(n);
    std::vector<std::vector<int>> position(n, std::vector<int>(n, 0));
    std::vector<std::vector<int>> follows(n, std::vector<int>(n, 0));
    for (int r = 0; r < rows; ++r) {
      const auto row = latinSquareRow(n, r);
      std::vector<int> sorted = row;
      std::sort(sorted.begin(), sorted.end());
      std::vector<int> identity(n);
      std::iota(identity.begin(), identity.end(), 0);
      ASSERT_EQ(sorted, identity) << "n " << n << " row " << r;
      for (int j = 0; j < n; ++j) ++position[row[j]][j];
      for (int j = 0; j + 1 < n; ++j) ++follows[row[j]][row[j + 1]];
    }
    const int per_position = rows / n;  // 1 for even n, 2 for odd n
    const int per_pair = rows / n;
    for (int c = 0; c < n; ++c) {
      for (int j = 0; j < n; ++j) EXPECT_EQ(position[c][j], per_position) << "n " << n;
      for (int d = 0; d < n; ++d) {
        if (c != d) {
          EXPECT_EQ(follows[c][d], per_pair) << "n " << n << " " << c << "->" << d;
        }
      }
    }
  }
}

}  // namespace BALANCE_UNITY_ID
}  // namespace
}  // namespace balance::protocols
