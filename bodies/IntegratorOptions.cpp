#include "bodies/IntegratorOptions.hpp"

#include <algorithm>
#include <cmath>

#include "bodies/NewtonCorrector.hpp"
#include "core/ClosestMatch.hpp"
#include "core/Error.hpp"

namespace oversea {

std::vector<std::string> corrector_names() {
  return {"newton", "relaxed-fixed-point"};
}

namespace {

bool positive_or_inf(Real x) {
  return !std::isnan(x) && x > 0;
}

}  // namespace

void IntegratorOptions::validate(const std::string& body) const {
  const std::string where = "body '" + body + "': ";
  const auto names = corrector_names();
  require_input(std::find(names.begin(), names.end(), corrector) != names.end(),
                where + "unknown corrector '" + corrector + "'" + did_you_mean(corrector, names));
  require_input(newton_derivatives.added_mass.allFinite() && newton_derivatives.damping.allFinite(),
                where + "Newton Jacobian estimate (added mass, damping) must be finite");
  fixed_point.validate();
  require_input(min_correctors >= 1,
                where + "min_correctors must be >= 1, got " + std::to_string(min_correctors));
  require_input(max_correctors >= min_correctors,
                where + "max_correctors (" + std::to_string(max_correctors) +
                    ") must be >= min_correctors (" + std::to_string(min_correctors) + ")");
  require_input(
      positive_or_inf(position_tolerance),
      where + "position tolerance must be > 0 [m], got " + std::to_string(position_tolerance));
  require_input(
      positive_or_inf(angle_tolerance),
      where + "angle tolerance must be > 0 [rad], got " + std::to_string(angle_tolerance));
  require_input(
      positive_or_inf(velocity_tolerance),
      where + "velocity tolerance must be > 0 [m/s], got " + std::to_string(velocity_tolerance));
  require_input(positive_or_inf(angular_rate_tolerance),
                where + "angular rate tolerance must be > 0 [rad/s], got " +
                    std::to_string(angular_rate_tolerance));
}

std::unique_ptr<CorrectorMethod> make_corrector(const IntegratorOptions& options) {
  if (options.corrector == "newton")
    return std::make_unique<NewtonCorrector>(options.newton_derivatives);
  if (options.corrector == "relaxed-fixed-point")
    return std::make_unique<RelaxedFixedPoint>(options.fixed_point);
  throw InputError("unknown corrector '" + options.corrector + "'" +
                   did_you_mean(options.corrector, corrector_names()));
}

}  // namespace oversea
