// The lane tests' SIMD targets: each TEST_P(AtTarget, ...) runs once for every target the binary
// holds (the instantiation is in tests/render/test_lanes.cpp), skipped where the CPU lacks it.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lanes/simd.h"

namespace paprsek::test {

inline std::vector<std::string> targetNames() {
    std::vector<std::string> out;
    for (const SimdTarget& t : simdTargets()) out.push_back(t.name);
    return out;
}

// Selects a target for one test and gives the CPU's own choice back after it.
class AtTarget : public ::testing::TestWithParam<std::string> {
  protected:
    void SetUp() override {
        for (const SimdTarget& t : simdTargets())
            if (t.name == GetParam() && !t.supported)
                GTEST_SKIP() << "this CPU does not support " << t.name;
        selectSimd(GetParam());
        ASSERT_EQ(simdInUseName(), GetParam());
    }
    void TearDown() override { selectSimd("auto"); }
};

}  // namespace paprsek::test
