// Summary of a list of errors, as the TUM evaluation scripts print it.
#pragma once

#include <cstddef>
#include <vector>

namespace eslam {

struct ErrorStats {
  size_t count = 0;
  double rmse = 0;  // sqrt(mean(e^2))
  double mean = 0;
  double median = 0;  // mean of the two middle values for an even count (numpy.median)
  double std = 0;     // population standard deviation (numpy.std)
  double min = 0;
  double max = 0;
};

// All zero for an empty list.
ErrorStats summarize_errors(std::vector<double> errors);

}  // namespace eslam
