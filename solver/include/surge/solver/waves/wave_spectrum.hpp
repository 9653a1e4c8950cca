// The sea state of an irregular wavemaker (execution/special/wavepaddles/piston_spectrum):
// a target spectrum and its discretisation into N sinusoids.
//
// Spectra of significant height Hs = Hm0 = 4 sqrt(m0) and peak frequency fp = 1/Tp:
//   Pierson-Moskowitz (Bretschneider's form in Hs and Tp; Goda 2000, Random Seas and Design
//   of Maritime Structures, eq. 2.10)
//     S_PM(f) = 5/16 Hs^2 fp^4 f^-5 exp(-5/4 (fp/f)^4),       whose m0 is exactly Hs^2/16;
//   JONSWAP (Hasselmann et al. 1973) with peak enhancement gamma
//     S_J(f) = C(gamma) S_PM(f) gamma^exp(-(f/fp - 1)^2 / (2 sigma^2)),
//     sigma = 0.07 (f <= fp), 0.09 (f > fp),
//   with C(gamma) computed so that m0 = Hs^2/16 as well (Goda's fit of C, 0.0624 / (0.230 +
//   0.0336 gamma - ...) ..., is written for H1/3 and gives m0 about 9 % higher).
// Discretisation: N equal bands over [fp/2, 3 fp] (outside it lies under 1 % of the
// energy of either spectrum); component i has its frequency at the band's centre (regular)
// or at a random place in it (random), amplitude a_i = sqrt(2 S(f_i) df) and a random phase;
// the amplitudes are then scaled so that the discretised sea has Hm0 = 4 sqrt(sum a_i^2 / 2)
// = Hs exactly. The random numbers come from std::mt19937(seed), the same on every platform.
#pragma once

#include <string>
#include <vector>

namespace surge::solver {

enum class SpectrumShape { Jonswap, PiersonMoskowitz };
enum class SpectrumGrid { Regular, Random };

struct SeaState {
    SpectrumShape shape = SpectrumShape::Jonswap;
    double hs = 0;        // m
    double tp = 0;        // s
    double gamma = 3.3;   // JONSWAP only
};

struct WaveComponent {
    double frequency = 0;   // Hz
    double amplitude = 0;   // m
    double phase = 0;       // rad
};

// S(f) in m^2/Hz.
class Spectrum {
public:
    // Throws std::invalid_argument for Hs or Tp <= 0, or gamma < 1.
    explicit Spectrum(const SeaState& sea);
    double density(double f) const;
    const SeaState& sea() const { return sea_; }

private:
    SeaState sea_;
    double scale_ = 1;   // C(gamma); 1 for Pierson-Moskowitz
};

// The N components (N >= 1) of the sea; see above. Throws std::invalid_argument for N < 1.
std::vector<WaveComponent> discretise(const SeaState& sea, int n, SpectrumGrid grid, unsigned seed);

}  // namespace surge::solver
