#pragma once
// how far one point of a calibration lies from its targets: z = (mean - target) / sd for each
// metric, sd the spread of single runs from seed to seed (a target is one run of the paper's,
// not a mean), and the misfit the mean of z^2 over the metrics. the spread is the point's own
// seeds' or, steadier at few seeds, pooled over every point's seeds. which points the seeds
// cannot tell from the best is read off draws of each point's misfit.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "campaign/statistics.h"

namespace talus::campaign {

// a metric's seed-to-seed spread (sd of single runs) and the degrees of freedom behind it.
struct Spread {
  double sd = 0;  // NaN when there is none
  std::size_t dof = 0;
};

// the point's own seeds: sd with n - 1 degrees of freedom.
Spread own_spread(const Statistics& s);

// pooled over the points that have two seeds or more: sd^2 = sum (n_p - 1) sd_p^2 / sum (n_p - 1).
Spread pooled_spread(const std::vector<Statistics>& points);

// NaN without a spread (fewer than two seeds, or all equal).
double z_score(double mean, const Spread& spread, double target);

// the mean of z^2; NaN when any z is NaN or there is none.
double misfit(const std::vector<double>& z);

// `draws` misfits of a point with each metric's mean drawn from what its seeds allow: mean +
// sd / sqrt(n) t, t student's with the spread's degrees of freedom (at most 100: beyond, t is a
// normal within 1 %), the metrics drawn independently and sd held. the same seed gives the same
// draws on every machine (a 64-bit mersenne twister and box-muller normals, not the library's
// distributions). all NaN when the misfit is.
std::vector<double> misfit_draws(const std::vector<Statistics>& stats,
                                 const std::vector<Spread>& spreads,
                                 const std::vector<double>& targets, int draws, std::uint64_t seed);

// the share of paired draws in which a's misfit is no larger than b's.
double share_not_worse(const std::vector<double>& a, const std::vector<double>& b);

// a point is told apart from the best when fewer than this share of draws put it at or below
// the best: the one-sided 2.5 % of a 95 % interval of their difference.
constexpr double best_set_share = 0.025;

}  // namespace talus::campaign
