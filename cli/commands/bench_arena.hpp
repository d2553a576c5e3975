#pragma once
// mindgraph bench's arena figures (docs/arena.md, "Speed"): the composed arena M1 (one need,
// 8 rays; architectures/arena/m1_one_need.yaml) trained through the `episodic` protocol,
// against one hand-fused loop of the same mathematics (the arena world's step, the sensors'
// percepts, the tile coding, R1(D), the linear Q kernels), with the results checked equal
// bit for bit.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace mindgraph::cli {

nlohmann::ordered_json bench_arena(const std::string& file, std::int64_t episodes,
                                   std::int64_t max_steps, int repetitions, std::uint64_t seed);
void print_arena(const nlohmann::ordered_json& j);

}  // namespace mindgraph::cli
