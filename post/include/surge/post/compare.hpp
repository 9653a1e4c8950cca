// `surge post compare SIM.csv EXP.csv`: how well a simulated record matches a measured one.
//
// The founding study compares gauge records by their peaks (Error_peak = (sim - exp) / exp
// at the maxima) after shifting time so that the maxima coincide (its Fig. 2 puts both at
// t = 0). We report that, and over the time both records cover: the RMSE and Pearson's
// correlation of sim against exp interpolated linearly at sim's sample times.
//
// Records often sit on different levels: an in-run gauge gives the surface level z, an
// experiment usually η above still water. `--zero` subtracts a baseline from each record
// (zero_series); whatever is chosen, the report warns when the two records' still levels
// (their mean before the wave, still_level) differ by more than 20 % of the experimental
// peak, since a peak error of that size is then mostly the offset.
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
    double subtracted = 0;   // the baseline zero_series took off v
};

// time_col / value_col empty: the first / second column. InputError when a column is
// missing, times do not increase (FILE:LINE), or no row has a value.
TimeSeries time_series(const CsvTable& table, const std::string& time_col,
                       const std::string& value_col);

enum class Align { Peak, None };

// What --zero subtracts from a record: nothing, its first value, or its still level.
enum class Zero { None, First, MeanBeforePeak };
// "none", "first", "mean-before-peak"; InputError naming --zero otherwise.
Zero parse_zero(const std::string& name);
const char* zero_name(Zero z);

// The record's level before the wave: the mean of its samples before the first one that
// rises above v0 + 10 % of (peak - v0), v0 its first value. At least the first sample is
// in it; a record whose peak is its first value gives the mean of all its samples.
double still_level(const TimeSeries& s);

// Subtracts the chosen baseline from every value (and records it in s.subtracted).
void zero_series(TimeSeries& s, Zero z);

// A relative difference of the records' still levels above this (in units of the
// experimental peak) is reported as a warning.
constexpr double kBaselineWarnFraction = 0.2;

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
    double sim_level = 0, exp_level = 0;   // still_level of each record as compared
    std::vector<std::string> warnings;     // one line each (different baselines)
};

// InputError when the records do not overlap in time (after alignment) at two samples or
// more, or when the experimental peak is zero (the relative error is undefined).
CompareReport compare_series(const TimeSeries& sim, const TimeSeries& exp, Align align);

void write_compare_json(std::ostream& os, const TimeSeries& sim, const TimeSeries& exp,
                        Align align, Zero zero, const CompareReport& r);
std::string compare_summary(const CompareReport& r);

}  // namespace surge::post
