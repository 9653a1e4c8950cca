// tests/gencase/cases/CasePistonSpectrum_Def.xml (an irregular-wave piston) in the default
// suite: gencase and 0.3 s of run. The piston's particles stand where the irregular paddle
// (waves/irregular_paddle.hpp) puts them at the part's time, to float precision of the part
// file, and the paddle has moved. The validation of the waves it makes is
// tests/validation/test_wavemaker_validation.cpp (examples/irregular_waves2d.xml).
#include "piston_check.hpp"
#include "solitary_wave_check.hpp"
#include "surge/post/parts.hpp"
#include "surge/solver/waves/piston_spectrum.hpp"

#include <gtest/gtest.h>

using namespace surge;

TEST(IrregularWavesCase, PistonFollowsTheTheoryInAShortRun) {
    test::TempDir d;
    const auto c = test::gencase_and_run_file(d.path(), test::source_dir() / "tests/gencase/cases/CasePistonSpectrum_Def.xml",
                                              "--tmax 0.3 --tout 0.3 --threads 1");
    const post::RunFolder run(c);
    ASSERT_EQ(run.part_files().size(), 2u);
    const post::Part first = run.read(0), last = run.read(1);
    const CaseModel& m = run.config();
    ASSERT_EQ(m.spectrum_pistons.size(), 1u);
    const solver::IrregularPaddle paddle = solver::irregular_paddle(m.spectrum_pistons[0], 9.81);
    const double x = paddle.displacement(last.time);
    ASSERT_GT(std::abs(x), 1e-4) << "the paddle has hardly moved by t = " << last.time;
    EXPECT_EQ(test::expect_pistons_moved(first, last, x), 4u * 25u);
}
