#pragma once
// The tank the paddle-section tests put their [paddle] tables in: 10 m long, flat, 0.5 m deep, dx = 0.02, 10 s
// (lines 1-10; a test's tables start on line 11).
namespace sphflume::testing {

inline constexpr const char* kPaddleTank = R"(name = "p"
[tank]
length = 10.0
height = 0.8
[fluid]
level = 0.5
[particles]
dx = 0.02
[time]
end = 10.0
)";

}  // namespace sphflume::testing
