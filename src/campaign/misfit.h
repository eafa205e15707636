#pragma once
// how far one point of a calibration lies from its targets, weighed by what its own seeds say
// of each metric: z = (mean - target) / sd, sd the seeds' spread (n - 1), since a target is one
// run of the paper's and not a mean; the misfit is the mean of z^2 over the metrics. which
// points the seeds cannot tell from the best is read off draws of each point's misfit.
#include <cstdint>
#include <vector>

#include "campaign/statistics.h"

namespace talus::campaign {

// NaN when the seeds give no spread (fewer than two, or all equal).
double z_score(const Statistics& s, double target);

// the mean of z^2; NaN when any z is NaN or there is none.
double misfit(const std::vector<double>& z);

// `draws` misfits of a point with each metric's mean drawn from what its seeds allow: mean +
// sd / sqrt(n) t, t student's with n - 1 degrees of freedom, the metrics drawn independently
// and sd held at the seeds'. the same seed gives the same draws on every machine (a 64-bit
// mersenne twister and box-muller normals, not the library's distributions). all NaN when the
// misfit is.
std::vector<double> misfit_draws(const std::vector<Statistics>& stats,
                                 const std::vector<double>& targets, int draws, std::uint64_t seed);

// the share of paired draws in which a's misfit is no larger than b's.
double share_not_worse(const std::vector<double>& a, const std::vector<double>& b);

// a point is told apart from the best when fewer than this share of draws put it at or below
// the best: the one-sided 2.5 % of a 95 % interval of their difference.
constexpr double best_set_share = 0.025;

}  // namespace talus::campaign
