// The output estimate a run prints before its first step (output_estimate.hpp): the parts
// still due times the bytes of one, and the warning above 1 GiB or the free disk space.
// That the bytes per part match real part files is checked on a real run in
// tests/scripts (scripts.small_run.output_estimate).
#include "surge/solver/run/output_estimate.hpp"

#include <gtest/gtest.h>

using namespace surge::solver;

TEST(OutputEstimate, PartsDueTimesBytesPerPart) {
    // The founding flume (18,844 particles) to its TimeMax 6 s at TimeOut 0.01: part_0000
    // to part_0600.
    const OutputEstimate e = estimate_output(18844, 0, 6.0, 0.01, true);
    EXPECT_EQ(e.parts, 601);
    EXPECT_DOUBLE_EQ(e.h5_bytes, 18844 * 51.0 + 10240);   // 971,284: the real part file's size
    EXPECT_DOUBLE_EQ(e.vtu_bytes, 18844 * 50.0 + 2048);
    EXPECT_DOUBLE_EQ(e.total(), 601 * (e.h5_bytes + e.vtu_bytes));
    // A restart due to write part_0301 next has 300 left; --no-vtk writes h5 only.
    EXPECT_EQ(estimate_output(18844, 301, 6.0, 0.01, true).parts, 300);
    EXPECT_EQ(estimate_output(18844, 0, 6.0, 0.01, false).vtu_bytes, 0.0);
    // 1.74 / 0.02 = 87 up to rounding: parts 0..87.
    EXPECT_EQ(estimate_output(13388, 0, 1.74, 0.02, true).parts, 88);
    EXPECT_EQ(estimate_output(100, 12, 0.1, 0.01, true).parts, 0);   // nothing left
    const std::string d = describe_output(e, "case/out");
    EXPECT_EQ(d, "output: 601 part files x 1.92 MB (h5 0.97 MB + vtu 0.94 MB) = 1151 MB expected in case/out");
}

TEST(OutputEstimate, WarnsAboveOneGibOrTheFreeSpace) {
    const OutputEstimate big = estimate_output(18844, 0, 6.0, 0.01, true);   // 601 x 1,915,532 bytes = 1.15 GB
    const auto w = output_warning(big, 1ull << 40);
    ASSERT_TRUE(w.has_value());
    EXPECT_NE(w->find("about 1151 MB of part files, more than 1074 MB"), std::string::npos) << *w;
    EXPECT_NE(w->find("--tout"), std::string::npos) << *w;
    EXPECT_NE(w->find("--no-vtk"), std::string::npos) << *w;
    const OutputEstimate small = estimate_output(18844, 0, 2.5, 0.02, false);   // 126 x 0.98 MB
    EXPECT_FALSE(output_warning(small, 1ull << 40).has_value());
    const auto full = output_warning(small, 50'000'000);
    ASSERT_TRUE(full.has_value());
    EXPECT_NE(full->find("more than the 50 MB free on its disk"), std::string::npos) << *full;
    EXPECT_EQ(full->find("--no-vtk"), std::string::npos) << "no VTK to leave out: " << *full;
}
