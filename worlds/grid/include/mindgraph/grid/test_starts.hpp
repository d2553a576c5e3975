#pragma once
// The 50 fixed test starts of docs/model.md section 9, as (x, y), in the order the tests run.
#include <array>
#include <utility>

namespace mindgraph::grid {

constexpr std::array<std::pair<int, int>, 50> kTestStarts = {{
    {0, 0},  {4, 0},  {6, 0},   {19, 0},  {8, 1},   {12, 1},  {15, 1}, {3, 2},   {10, 2},
    {1, 3},  {6, 3},  {12, 3},  {16, 3},  {18, 4},  {2, 5},   {5, 5},  {7, 5},   {4, 6},
    {10, 6}, {13, 6}, {0, 7},   {15, 7},  {19, 7},  {7, 8},   {14, 8}, {5, 9},   {12, 9},
    {16, 9}, {2, 10}, {10, 10}, {19, 11}, {1, 12},  {13, 12}, {5, 13}, {8, 13},  {16, 13},
    {0, 14}, {3, 14}, {10, 15}, {1, 16},  {4, 16},  {17, 16}, {9, 17}, {13, 17}, {7, 18},
    {0, 19}, {3, 19}, {11, 19}, {16, 19}, {19, 19},
}};

}  // namespace mindgraph::grid
