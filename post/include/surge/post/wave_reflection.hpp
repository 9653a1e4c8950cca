// Incident and reflected regular waves from gauges along a flume, written as a least-squares
// fit (Goda & Suzuki 1976 for two gauges, Mansard & Funke 1980 for three or more): over a
// window of steady state, the records of the gauges at x_j are fitted together by
//     eta_j(t) = m_j + a_I cos(w t - k x_j + p_I) + a_R cos(w t + k x_j + p_R)
//                + (second harmonic of gauge j: cos 2wt and sin 2wt, free per gauge),
// w = 2 pi / T. The second-harmonic terms take the bound and any free second harmonic, so
// that they do not bias the first-harmonic amplitudes; the reflection coefficient is
// K_r = a_R / a_I. The fit is singular when k (x_j - x_1) is a multiple of pi for every j:
// keep the gauges 0.05-0.45 L apart.
//
// The wavenumber of a steep wave differs from the linear one (amplitude dispersion: 2.9 %
// for kH/2 = 0.24 in kd = 1.2 with no mean mass flux, as in a closed flume; 6 % with no mean
// current), and a wrong k turns part of the incident wave into an
// apparent reflected one. With three or more gauges fit_wavenumber finds the k that fits the
// records best, as Mansard & Funke do.
#pragma once

#include <vector>

namespace surge::post {

struct WaveRecord {
    double x = 0;                 // gauge position along the flume, m
    std::vector<double> t, eta;   // eta: surface elevation (any datum: the fit takes the mean)
};

struct IncidentReflected {
    double k = 0;            // wavenumber used, rad/m
    double incident = 0;     // a_I, m (first harmonic, incident)
    double reflected = 0;    // a_R, m
    double coefficient = 0;  // K_r = a_R / a_I
    double rms_residual = 0; // m, over all samples in the window
    int samples = 0;
};

// Throws std::invalid_argument for fewer than 2 gauges, fewer than 20 samples of a gauge in
// [t0, t1], or gauges all within 0.05 pi (in k x) of a multiple of pi of the first.
IncidentReflected separate_incident_reflected(const std::vector<WaveRecord>& gauges, double period,
                                              double k, double t0, double t1);

// The k in [0.7, 1.3] k_guess whose separation leaves the smallest residual (needs 3
// gauges: with two the reflected wave can absorb any k).
IncidentReflected fit_wavenumber(const std::vector<WaveRecord>& gauges, double period,
                                 double k_guess, double t0, double t1);

// Mean zero up-crossing wave height (crest to trough of each wave between two up-crossings
// of the window's mean level) over [t0, t1]; 0 when the window holds no complete wave.
double mean_wave_height(const WaveRecord& g, double t0, double t1);

}  // namespace surge::post
