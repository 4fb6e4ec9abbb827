#pragma once
// What a fuzz input may do: succeed, or be refused with an error the program reports as one line (main's
// handlers: every error of sphflume's own is a std::runtime_error). Anything else is a finding: a
// std::logic_error (out_of_range from an index, invalid_argument from a conversion), bad_alloc from a size
// taken from the input, or a crash or sanitizer report, which libFuzzer catches by itself.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <typeinfo>

namespace sphflume::fuzz {

template <class F>
void expect_clear_error(F&& f) {
  try {
    f();
  } catch (const std::runtime_error&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected %s: %s\n", typeid(e).name(), e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "unexpected exception that is not a std::exception\n");
    std::abort();
  }
}

}  // namespace sphflume::fuzz
