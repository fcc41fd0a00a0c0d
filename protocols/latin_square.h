#pragma once
// Counterbalancing of condition order across subjects: a balanced Latin square (Williams
// 1949, Aust. J. Sci. Res. A2, 149-168). Every condition appears once in every position of a
// row, and every condition is immediately followed by every other condition equally often
// over the rows (first-order carry-over balance).
//
// For n conditions the first row is 0, 1, n-1, 2, n-2, 3, ...; row r adds r to every entry
// mod n. For even n these n rows are balanced. For odd n no n-row square is; the n rows are
// followed by their mirror images (2n rows), in which each ordered pair follows twice.
// Subject k (0-based) gets row k mod rows, so a study needs a multiple of rows(n) subjects
// for full balance.

#include <vector>

namespace balance::protocols {

// Number of rows of the balanced square for n conditions: n for even n, 2n for odd n.
int latinSquareRows(int n);

// Row r (any r >= 0, taken mod latinSquareRows(n)): a permutation of 0..n-1.
std::vector<int> latinSquareRow(int n, int r);

}  // namespace balance::protocols
