// `surge post compare SIM.csv EXP.csv`: how well a simulated record matches a measured one.
//
// The founding study compares gauge records by their peaks (Error_peak = (sim - exp) / exp
// at the maxima) after shifting time so that the maxima coincide (its Fig. 2 puts both at
// t = 0). We report that, and over the time both records cover: the RMSE and Pearson's
// correlation of sim against exp interpolated linearly at sim's sample times.
#pragma once

#include "surge/post/csv_table.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace surge::post {

// One column against time; rows without a value (empty cells) are left out.
struct TimeSeries {
    std::string file, time_column, value_column;
    std::vector<double> t, v;
};

// time_col / value_col empty: the first / second column. InputError when a column is
// missing, times do not increase (FILE:LINE), or no row has a value.
TimeSeries time_series(const CsvTable& table, const std::string& time_col,
                       const std::string& value_col);

enum class Align { Peak, None };

struct CompareReport {
    double sim_peak = 0, sim_peak_time = 0;   // largest sample and its time (sim's clock)
    double exp_peak = 0, exp_peak_time = 0;
    double peak_error = 0;       // sim_peak - exp_peak, the user's units
    double peak_error_pct = 0;   // 100 (sim_peak - exp_peak) / |exp_peak|
    double time_shift = 0;       // added to sim times before comparing (peak alignment)
    double overlap_start = 0, overlap_end = 0;   // exp's clock
    std::size_t points = 0;      // sim samples inside the overlap
    double rmse = 0;
    double correlation = 0;      // NaN when either series is constant over the overlap
};

// InputError when the records do not overlap in time (after alignment) at two samples or
// more, or when the experimental peak is zero (the relative error is undefined).
CompareReport compare_series(const TimeSeries& sim, const TimeSeries& exp, Align align);

void write_compare_json(std::ostream& os, const TimeSeries& sim, const TimeSeries& exp,
                        Align align, const CompareReport& r);
std::string compare_summary(const CompareReport& r);

}  // namespace surge::post
