#pragma once
// The smallest scene the loader takes (a 1 m tank, 0.5 m of still water, dx = 0.02, 1 s): the base that the
// loader, key-table and fingerprint tests change one key at a time.
namespace sphflume::testing {

inline constexpr const char* kMinimalScene = R"(name = "t"
[tank]
length = 1.0
height = 0.8
[fluid]
level = 0.5
[particles]
dx = 0.02
[time]
end = 1.0
)";

}  // namespace sphflume::testing
