#include "trackgym/replay/table_config.h"

#include <cmath>
#include <string>

#include "trackgym/common/config_error.h"

namespace trackgym::replay {

void TableConfig::Validate() const {
  ConfigCheck(max_steps >= 1, "max_steps", std::to_string(max_steps), "must be >= 1");
  ConfigCheck(max_megabytes >= 1, "max_megabytes", std::to_string(max_megabytes), "must be >= 1");
  ConfigCheck(sampler == "prioritized" || sampler == "uniform", "sampler", sampler,
              "must be prioritized or uniform");
  ConfigCheck(priority_exponent >= 0 && priority_exponent <= 1, "priority_exponent",
              std::to_string(priority_exponent), "must be in [0, 1]");
  ConfigCheck(importance_exponent >= 0 && importance_exponent <= 1, "importance_exponent",
              std::to_string(importance_exponent), "must be in [0, 1]");
  ConfigCheck(importance_anneal_samples >= 1, "importance_anneal_samples",
              std::to_string(importance_anneal_samples), "must be >= 1");
  ConfigCheck(std::isfinite(samples_per_insert) && samples_per_insert > 0, "samples_per_insert",
              std::to_string(samples_per_insert), "must be a finite number > 0");
  ConfigCheck(min_size_to_sample >= 1, "min_size_to_sample", std::to_string(min_size_to_sample), "must be >= 1");
  ConfigCheck(error_buffer >= 1, "error_buffer", std::to_string(error_buffer),
              "must be >= 1 (or sampling and inserting could both wait)");
  ConfigCheck(std::isfinite(max_priority) && max_priority >= 1, "max_priority", std::to_string(max_priority),
              "must be a finite number >= 1");
}

}  // namespace trackgym::replay
