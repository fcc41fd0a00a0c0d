#include "protocols/latin_square.h"

#include <algorithm>

namespace balance::protocols {

int latinSquareRows(int n) {
  return n <= 1 ? 1 : (n % 2 == 0 ? n : 2 * n);
}

std::vector<int> latinSquareRow(int n, int r) {
  if (n <= 0) return {};
  const int rows = latinSquareRows(n);
  r %= rows;
  // First row: 0, 1, n-1, 2, n-2, ...: consecutive differences +1, -2, +3, -4, ... (mod n)
  // are all distinct, which is what makes the carry-over balanced.
  std::vector<int> first(n);
  int lo = 1, hi = n - 1;
  for (int j = 1; j < n; ++j) first[j] = (j % 2 == 1) ? lo++ : hi--;
  std::vector<int> row(n);
  const int shift = r % n;
  for (int j = 0; j < n; ++j) row[j] = (first[j] + shift) % n;
  if (r >= n) std::reverse(row.begin(), row.end());
  return row;
}

}  // namespace balance::protocols
